// The rotor's wake (bamboo/inflow.h): momentum theory, the descent states, blade-element-
// momentum theory at hover, the wake's relaxation, and whole copters falling from 20 m.
#include "bamboo/inflow.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "bamboo/flight.h"
#include "test_designs.h"

namespace bamboo {
namespace {

RotorDisk disk_of_radius(double r) { return {r, kPi * r * r}; }

double hover_inflow(const RotorDisk& disk, double thrust_N) {
  return std::sqrt(thrust_N / (2.0 * kAirDensity_kg_m3 * disk.area_m2));
}

TEST(InflowTest, MomentumTheoryInHoverClimbAndWindmillBrake) {
  constexpr double kTol_m_s = 1e-12;  // closed forms, rounding only
  const RotorDisk disk = disk_of_radius(0.1);
  const double thrust = 0.1, vh = hover_inflow(disk, thrust);
  EXPECT_NEAR(inflow_target(disk, thrust, 0.0, 0.0).uniform_m_s, vh, kTol_m_s);
  for (const double climb : {0.3, 1.0, 4.0}) {
    const double v = -climb / 2 + std::sqrt(climb * climb / 4 + vh * vh);
    EXPECT_NEAR(inflow_target(disk, thrust, climb, 0.0).uniform_m_s, v, kTol_m_s) << climb;
  }
  for (const double descent : {2.0 * vh, 2.5 * vh, 6.0 * vh}) {
    const double v = descent / 2 - std::sqrt(descent * descent / 4 - vh * vh);
    EXPECT_NEAR(inflow_target(disk, thrust, -descent, 0.0).uniform_m_s, v, kTol_m_s) << descent;
  }
  // a reversed thrust is the same rotor seen upside down
  EXPECT_NEAR(inflow_target(disk, -thrust, -1.0, 0.0).uniform_m_s,
              -inflow_target(disk, thrust, 1.0, 0.0).uniform_m_s, kTol_m_s);
  // edgewise flight far faster than v_h: Glauert's v0 = T / (2 rho A V)
  const double fast = 50.0 * vh;
  EXPECT_NEAR(inflow_target(disk, thrust, 0.0, fast).uniform_m_s * fast / (vh * vh), 1.0, 1e-3);
}

TEST(InflowTest, VortexRingFitMeetsMomentumTheoryAtItsEnds) {
  constexpr double kJumpTol = 1e-3;  // of v_h: the fit's ends are set to meet both branches
  const double vh = 1.0;
  EXPECT_NEAR(axial_mass_flow_m_s(-1e-9, vh), axial_mass_flow_m_s(0.0, vh), kJumpTol);
  EXPECT_NEAR(axial_mass_flow_m_s(-2.0 + 1e-9, vh), axial_mass_flow_m_s(-2.0, vh), kJumpTol);
  // inside, the measured inflow is up to about twice v_h (Leishman 2006, fig. 2.28), and the
  // flow through the disk (V_c + v0) changes sign near V_c = -1.8 v_h (ideal autorotation)
  double peak = 0.0, autorotation = 0.0;
  for (double x = -2.0; x <= 0.0; x += 1e-4) {
    const double v0 = vh * vh / axial_mass_flow_m_s(x, vh);
    peak = std::max(peak, v0);
    if (autorotation == 0.0 && x + v0 >= 0.0) autorotation = x;
  }
  EXPECT_GT(peak, 1.8);
  EXPECT_LT(peak, 2.3);
  EXPECT_NEAR(autorotation, -1.77, 0.05);
}

// Blade-element-momentum theory for untwisted rectangular blades in hover with uniform inflow
// and no tip loss: C_T = (sigma a / 2) (theta / 3 - lambda / 2), lambda = sqrt(C_T / 2)
// (Leishman 2006, eq. 3.60), i.e. 2 lambda^2 + (sigma a / 4) lambda - sigma a theta / 6 = 0.
// The model here: c_l = (a/2) sin(2 alpha), no drag, the wake in equilibrium.
TEST(InflowTest, HoverMatchesBladeElementMomentumTheory) {
  constexpr double kThrustTol = 0.02;  // relative: the closed form's small angles (measured 3e-4)
  constexpr double kInflowTol = 1e-8;  // m/s: the equilibrium solve's own tolerance
  const double a = 5.7, theta = deg_to_rad(6.0), radius = 0.1, chord = 0.02, omega = 150.0;
  AeroModel linear;
  linear.plate = RevolvingPlateModel{a / 2, 0.0, 0.0};
  const CoefficientTable table(linear);
  for (const int blades : {2, 3, 4}) {
    const Design d = test::rotor(blades, radius, chord, theta);
    const SteadyLoads r =
        steady_loads(d, table, Eigen::Vector3d::Zero(), {0.0, omega, 0.0}, 40, true);
    const double area = kPi * radius * radius, tip = omega * radius;
    const double sa = blades * chord / (kPi * radius) * a;
    const double lambda = (-sa / 4 + std::sqrt(sa * sa / 16 + 8 * sa * theta / 6)) / 4;
    const double expected = 2 * lambda * lambda * kAirDensity_kg_m3 * area * tip * tip;
    EXPECT_NEAR(r.loads.force_N.y() / expected, 1.0, kThrustTol) << blades << " blades";
    // and the wake it used is momentum theory's for that thrust over the swept disk
    const RotorDisk disk = make_flight_model(d).disk;
    EXPECT_NEAR(r.wake.uniform_m_s, hover_inflow(disk, r.loads.force_N.y()), kInflowTol);
  }
}

// A tilted, drifting four-blade copter, where the gradient matters: loads and their response.
struct TiltedState {
  Eigen::Vector3d velocity_m_s{0.8, -0.5, 0.3};
  Eigen::Vector3d omega_rad_s{4.0, 150.0, -6.0};
  double uniform_m_s = 0.6;
};

// The element loop's own derivatives with respect to the gradient against central differences.
TEST(InflowTest, GradientResponseMatchesFiniteDifferences) {
  constexpr double kStep_m_s = 1e-5;
  constexpr double kTol =
      1e-4;  // of each column's size: a difference may cross a table cell's edge
  const CoefficientTable table(default_aero_model());
  for (const char* stem : {"four-blade", "freeform-asymmetric"}) {
    const FlightModel model = make_flight_model(test::example(stem));
    const TiltedState x;
    BodyInflow inflow;
    inflow.uniform_m_s = x.uniform_m_s;
    inflow.radius_m = model.disk.radius_m;
    GradientResponse response;
    aerodynamic_loads(model.elements, table, x.velocity_m_s, x.omega_rad_s, inflow, nullptr,
                      &response);
    for (const int axis : {0, 2}) {
      BodyInflow up = inflow, down = inflow;
      up.gradient_m_s[axis] = kStep_m_s;
      down.gradient_m_s[axis] = -kStep_m_s;
      const AeroLoads a =
          aerodynamic_loads(model.elements, table, x.velocity_m_s, x.omega_rad_s, up);
      const AeroLoads b =
          aerodynamic_loads(model.elements, table, x.velocity_m_s, x.omega_rad_s, down);
      const auto check = [&](const Eigen::Vector3d& diff, const Eigen::Matrix3d& m,
                             const char* what) {
        const Eigen::Vector3d numeric = diff / (2 * kStep_m_s);
        EXPECT_LT((numeric - m.col(axis)).norm(), kTol * numeric.norm())
            << stem << " " << what << " along " << axis;
      };
      check(a.force_N - b.force_N, response.force_per_gradient, "force");
      check(a.torque_N_m - b.torque_N_m, response.torque_per_gradient, "torque");
      check(a.thrust_moment_N_m - b.thrust_moment_N_m, response.thrust_moment_per_gradient,
            "thrust moment");
    }
    BodyInflow up = inflow, down = inflow;
    up.uniform_m_s += kStep_m_s;
    down.uniform_m_s -= kStep_m_s;
    const AeroLoads a = aerodynamic_loads(model.elements, table, x.velocity_m_s, x.omega_rad_s, up);
    const AeroLoads b =
        aerodynamic_loads(model.elements, table, x.velocity_m_s, x.omega_rad_s, down);
    const auto check = [&](const Eigen::Vector3d& diff, const Eigen::Vector3d& v,
                           const char* what) {
      const Eigen::Vector3d numeric = diff / (2 * kStep_m_s);
      EXPECT_LT((numeric - v).norm(), kTol * numeric.norm()) << stem << " " << what << " per v0";
    };
    check(a.force_N - b.force_N, response.force_per_uniform, "force");
    check(a.torque_N_m - b.torque_N_m, response.torque_per_uniform, "torque");
    check(a.thrust_moment_N_m - b.thrust_moment_N_m, response.thrust_moment_per_uniform,
          "thrust moment");
  }
}

// The quasi-steady gradient from one pass is in equilibrium with the loads it causes: the exact
// loads at that gradient match the first-order ones, and give back the same gradient.
TEST(InflowTest, QuasiSteadyGradientIsInEquilibrium) {
  // of |F| and |tau|: the first-order loads differ by second-order terms in g (measured 1.8e-4
  // and 5.4e-4 at the worst of the two); of |g|: the gain K uses the thrust without the gradient
  constexpr double kLoadTol = 2e-3;
  constexpr double kGradientTol = 1e-2;
  const CoefficientTable table(default_aero_model());
  for (const char* stem : {"four-blade", "freeform-asymmetric"}) {
    const FlightModel model = make_flight_model(test::example(stem));
    const TiltedState x;
    const WakeLoads w =
        wake_loads(model.elements, model.disk, table, x.velocity_m_s, x.omega_rad_s, x.uniform_m_s);
    ASSERT_GT(w.inflow.gradient_m_s.norm(), 1e-3) << stem << ": the state should need a gradient";
    const AeroLoads exact =
        aerodynamic_loads(model.elements, table, x.velocity_m_s, x.omega_rad_s, w.inflow);
    EXPECT_LT((exact.force_N - w.loads.force_N).norm(), kLoadTol * exact.force_N.norm()) << stem;
    EXPECT_LT((exact.torque_N_m - w.loads.torque_N_m).norm(), kLoadTol * exact.torque_N_m.norm())
        << stem;
    const Eigen::Vector3d again = gradient_gain(model.disk, w.target) * exact.thrust_moment_N_m;
    EXPECT_LT((again - w.inflow.gradient_m_s).norm(), kGradientTol * w.inflow.gradient_m_s.norm())
        << stem;
  }
}

// A stopped rotor falling fast (tau0 far below 10 ms): its uniform inflow is quasi-steady, one
// Newton step from a state off the root lands on momentum theory's windmill-brake value for the
// thrust it makes, v0 = V/2 - sqrt(V^2/4 - v_h^2), and the state follows it.
TEST(InflowTest, FallingStoppedRotorHasTheWindmillBrakeInflow) {
  // m/s: one Newton step from 0.05 m/s off leaves a second-order error (measured 1.5e-4)
  constexpr double kInflowTol = 1e-3;
  const CoefficientTable table(default_aero_model());
  const Design d = test::rotor(2, 0.1, 0.025, deg_to_rad(8.0));
  const FlightModel model = make_flight_model(d);
  const Eigen::Vector3d omega = Eigen::Vector3d::Zero();
  for (const double descent : {5.0, 8.0}) {
    const Eigen::Vector3d v(0.0, -descent, 0.0);
    const double root = equilibrium_inflow(model.elements, model.disk, table, v, omega).uniform_m_s;
    for (const double offset : {-0.05, 0.05}) {
      const FlightWake w = flight_wake(model.elements, model.disk, table, v, omega, root + offset);
      BodyInflow at;
      at.uniform_m_s = w.uniform_m_s;
      at.radius_m = model.disk.radius_m;
      const double thrust = aerodynamic_loads(model.elements, table, v, omega, at).force_N.y();
      const double vh2 = thrust / (2.0 * kAirDensity_kg_m3 * model.disk.area_m2);
      ASSERT_GT(descent * descent / 4, vh2);  // the windmill-brake state
      const double windmill = descent / 2 - std::sqrt(descent * descent / 4 - vh2);
      EXPECT_NEAR(w.uniform_m_s, windmill, kInflowTol) << descent << " m/s, " << offset;
      EXPECT_NEAR(w.uniform_m_s, root, kInflowTol) << descent << " m/s, " << offset;
      EXPECT_NEAR(w.uniform_rate_m_s2, (w.uniform_m_s - (root + offset)) / kUniformTrackTime_s,
                  1e-9)
          << "the state follows the quasi-steady value";
    }
  }
}

// The switch between the lagging and the quasi-steady uniform part is continuous: across the
// descent speeds where tau0 passes 20 ms and 10 ms (a stopped rotor), and across the spins where
// the tips pass twice and once the flow through the disk, v0 and the loads move smoothly; a
// spinning rotor's state is the plain relaxation.
TEST(InflowTest, QuasiSteadySwitchIsContinuous) {
  // of the sweep's whole change, in one step of 1e-3 of the sweep: a jump would put most of the
  // change in one step; the smoothsteps' steepest slope puts about 3.5e-3 there
  constexpr double kStepShare = 2e-2;
  const CoefficientTable table(default_aero_model());
  const Design d = test::rotor(2, 0.1, 0.025, deg_to_rad(8.0));
  const FlightModel model = make_flight_model(d);
  const double u = 0.3;
  const auto sweep = [&](const char* what, const auto& at) {
    constexpr int kSteps = 1000;
    double lo = 1e300, hi = -1e300, worst = 0.0, previous = at(0.0);
    for (int k = 1; k <= kSteps; ++k) {
      const double x = at(double(k) / kSteps);
      worst = std::max(worst, std::abs(x - previous));
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      previous = x;
    }
    ASSERT_GT(hi - lo, 1e-3) << what << ": the sweep should cross the switch";
    EXPECT_LT(worst, kStepShare * (hi - lo)) << what;
  };
  // descent from 2 to 7 m/s, stopped: tau0 from about 21 to 6 ms
  const auto falling = [&](double s) {
    return flight_wake(model.elements, model.disk, table, {0.0, -2.0 - 5.0 * s, 0.0},
                       Eigen::Vector3d::Zero(), u);
  };
  sweep("v0 against descent", [&](double s) { return falling(s).uniform_m_s; });
  sweep("thrust against descent", [&](double s) { return falling(s).loads.force_N.y(); });
  // at 7 m/s, spin from 0 to 150 rad/s: the tips from 0 to 15 m/s
  const auto spinning = [&](double s) {
    return flight_wake(model.elements, model.disk, table, {0.0, -7.0, 0.0}, {0.0, 150.0 * s, 0.0},
                       u);
  };
  sweep("v0 against spin", [&](double s) { return spinning(s).uniform_m_s; });
  EXPECT_EQ(spinning(1.0).uniform_m_s, u) << "a spinning rotor's v0 is its state";
  EXPECT_NE(spinning(0.0).uniform_m_s, u) << "a stopped one's is quasi-steady";
  // hovering at 160 rad/s: the plain relaxation, exactly
  const Eigen::Vector3d hover_spin(0.0, 160.0, 0.0);
  const FlightWake w =
      flight_wake(model.elements, model.disk, table, Eigen::Vector3d::Zero(), hover_spin, u);
  const WakeLoads plain =
      wake_loads(model.elements, model.disk, table, Eigen::Vector3d::Zero(), hover_spin, u);
  EXPECT_EQ(w.uniform_m_s, u);
  EXPECT_EQ(w.loads.force_N, plain.loads.force_N);
  EXPECT_EQ(w.uniform_rate_m_s2,
            (plain.target.uniform_m_s - u) / uniform_time_constant_s(model.disk, plain.target));
}

// A copter far too heavy to move (a 1.6 kg stick) spins in hover; its wake, started from
// still air, settles on momentum theory's v_h for the thrust it makes.
TEST(InflowTest, WakeSettlesOnMomentumTheoryInHover) {
  constexpr double kInflowTol = 0.05;  // relative, the bound (measured: see the note)
  Design d = test::rotor(2, 0.1, 0.025, deg_to_rad(8.0));
  d.stick = Stick{1.0, 0.02, 5000.0};
  d.wing_height_m = 0.5;
  const FlightModel model = make_flight_model(d);
  const CoefficientTable table(default_aero_model());
  SimulationSettings s;
  s.gravity = false;
  s.duration_s = 0.5;  // about 10 time constants at hover
  Launch launch = paper_launch(160.0, 0.0, 5.0);
  launch.wake = Launch::Wake{};
  const Flight f = simulate(model, table, launch, s);
  const FlightSample& end = f.samples.back();
  const SteadyLoads r =
      steady_loads(d, table, Eigen::Vector3d::Zero(), {0.0, end.spin_rad_s, 0.0}, 10, false);
  const double thrust =
      steady_loads(d, table, Eigen::Vector3d::Zero(), {0.0, end.spin_rad_s, 0.0}, 10, true)
          .loads.force_N.y();
  EXPECT_GT(r.loads.force_N.y(), thrust);  // the wake takes thrust away
  EXPECT_NEAR(end.inflow_m_s / hover_inflow(model.disk, thrust), 1.0, kInflowTol);
  EXPECT_LT(std::abs(end.velocity_m_s.y()), 0.05 * end.inflow_m_s);  // it really hovered
}

// The rotor in steady descent (speed V, spinning where the air's torque on it is zero, or
// stopped): its thrust stays below that of a solid disk, 1.3 (1/2) rho V^2 A.
TEST(InflowTest, SteadyDescentThrustStaysNearASolidDisk) {
  constexpr double kDiskDrag = 1.3;  // a disk's c_d is about 1.2 (Hoerner 1965, 3-17)
  const CoefficientTable table(default_aero_model());
  for (const double pitch_deg : {-10.0, -5.0, 0.0, 5.0, 10.0}) {
    const Design d = test::rotor(2, 0.1, 0.025, deg_to_rad(pitch_deg));
    const double area = kPi * 0.1 * 0.1;
    for (double descent = 0.5; descent <= 8.0; descent += 0.5) {
      const auto torque = [&](double spin) {
        return steady_loads(d, table, {0.0, -descent, 0.0}, {0.0, spin, 0.0}, 10, true)
            .loads.torque_N_m.y();
      };
      // the autorotation spin: the air drives the rotor below it and brakes it above
      double spin = 0.0;
      if (torque(1.0) > 0.0) {
        double lo = 1.0, hi = 2.0;
        while (torque(hi) > 0.0 && hi < 4000.0) hi *= 2.0;
        for (int k = 0; k < 50; ++k) (torque(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
        spin = 0.5 * (lo + hi);
      }
      const double thrust = steady_loads(d, table, {0.0, -descent, 0.0}, {0.0, spin, 0.0}, 10, true)
                                .loads.force_N.y();
      EXPECT_LE(thrust, kDiskDrag * 0.5 * kAirDensity_kg_m3 * descent * descent * area)
          << pitch_deg << " deg at " << descent << " m/s, spin " << spin;
    }
  }
}

// Dropped spinning from 20 m, blades pitched either way: over the last 5 m of its fall (steady:
// autorotating, or tumbling once the spin is gone) it sinks no slower than 0.8 of a solid
// disk's terminal speed, sqrt(2 W / (1.3 rho A)).
TEST(InflowTest, DroppedFromTwentyMetresFallsNoSlowerThanADisk) {
  constexpr double kShareOfDisk = 0.8;
  constexpr double kLastStretch_m = 5.0;
  const CoefficientTable table(default_aero_model());
  for (const double pitch_deg : {-8.0, 8.0}) {
    const Design d = test::rotor(2, 0.1, 0.025, deg_to_rad(pitch_deg));
    const FlightModel model = make_flight_model(d);
    SimulationSettings s;
    s.duration_s = 60.0;
    const Flight f = simulate(model, table, paper_launch(160.0, deg_to_rad(5.0), 20.0), s);
    ASSERT_TRUE(f.landed) << pitch_deg;
    const double weight = model.mass.mass_kg * kGravity_m_s2;
    const double disk_speed =
        std::sqrt(2 * weight / (1.3 * kAirDensity_kg_m3 * model.disk.area_m2));
    const FlightSample& end = f.samples.back();
    const auto above = std::find_if(
        f.samples.rbegin(), f.samples.rend(),
        [&](const FlightSample& x) { return x.height_m() >= end.height_m() + kLastStretch_m; });
    ASSERT_NE(above, f.samples.rend()) << pitch_deg;
    const double descent = (above->height_m() - end.height_m()) / (end.t_s - above->t_s);
    EXPECT_GE(descent, kShareOfDisk * disk_speed) << pitch_deg << " deg";
  }
}

}  // namespace
}  // namespace bamboo
