// Rigid-body flight (paper eqs. 5-6): closed forms, conservation laws, Euler's equations,
// convergence and mirror symmetry.
#include "bamboo/flight.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "test_designs.h"

namespace bamboo {
namespace {

const CoefficientTable& default_table() {
  static const CoefficientTable table(default_aero_model());
  return table;
}

TEST(FlightTest, FreeFallWithoutAerodynamics) {
  constexpr double kHeightTol_m = 1e-9;  // RK4 integrates a quadratic exactly
  const FlightModel model = make_flight_model(test::rotor(2));
  SimulationSettings s;
  s.aerodynamics = false;
  s.duration_s = 0.5;
  const Flight f = simulate(model, default_table(), paper_launch(160.0, 0.0, 1.5), s);
  for (const FlightSample& x : f.samples) {
    EXPECT_NEAR(x.height_m(), 1.5 - 0.5 * kGravity_m_s2 * x.t_s * x.t_s, kHeightTol_m) << x.t_s;
  }
}

TEST(FlightTest, LandsWhenTheLowestPointTouchesTheGround) {
  constexpr double kTimeTol_s = 1e-6;
  const Design d = test::rotor(2);
  const FlightModel model = make_flight_model(d);
  SimulationSettings s;
  s.aerodynamics = false;
  const double drop = 1.5 - model.mass.center_of_mass_m.y();  // the stick's foot hits first
  const Flight f = simulate(model, default_table(), paper_launch(160.0, 0.0, 1.5), s);
  EXPECT_TRUE(f.landed);
  EXPECT_EQ(f.end_reason, EndReason::Landed);
  EXPECT_NEAR(f.flight_time_s, std::sqrt(2 * drop / kGravity_m_s2), kTimeTol_s);
}

// A body with a given inertia and no wings: Euler's equations alone.
FlightModel bare_body(const Eigen::Vector3d& moments) {
  FlightModel m;
  m.mass.mass_kg = 0.003;
  m.mass.inertia_kg_m2 = moments.asDiagonal();
  m.inertia_inverse_kg_m2 = m.mass.inertia_kg_m2.inverse();
  return m;
}

// A step that resolves the fastest nutation here (160 rad/s for spin about the largest axis);
// at the default 2 ms the energy of the tumbling body drifts by 3e-3 over 10 s.
constexpr double kConservationStep_s = 0.0005;
constexpr double kEnergyTol = 1e-5;  // relative, over 10 s (measured: 2e-6 tumbling, 1e-10 stable)

double torque_free_drift(const FlightModel& model, const Eigen::Vector3d& omega_body,
                         double* energy_drift) {
  SimulationSettings s;
  s.dt_s = kConservationStep_s;
  s.aerodynamics = false;
  s.gravity = false;
  s.duration_s = 10.0;
  Launch launch;
  launch.omega_rad_s = omega_body;
  const Flight f = simulate(model, default_table(), launch, s);
  const FlightSample& first = f.samples.front();
  double max_axis_angle = 0.0, max_energy = 0.0;
  for (std::size_t k = 0; k < f.samples.size(); ++k) {
    const FlightSample& x = f.samples[k];
    EXPECT_LT((x.angular_momentum - first.angular_momentum).norm(),
              1e-12 * first.angular_momentum.norm())
        << "step " << k;
    const double de = (x.kinetic_energy_J - first.kinetic_energy_J) / first.kinetic_energy_J;
    EXPECT_LT(de, kEnergyTol) << "energy grew at sample " << k;
    max_energy = std::max(max_energy, std::abs(de));
    // angle between the spin axis (body Y in the world) and the fixed angular momentum
    const Eigen::Vector3d axis = x.orientation * Eigen::Vector3d::UnitY();
    max_axis_angle =
        std::max(max_axis_angle,
                 std::acos(std::clamp(axis.dot(first.angular_momentum.normalized()), -1.0, 1.0)));
  }
  *energy_drift = max_energy;
  return max_axis_angle;
}

// Spin about the largest or smallest principal axis is stable, about the intermediate one it
// tumbles (the tennis-racket theorem). A 1% perturbation of the spin axis.
TEST(FlightTest, TorqueFreeSpinConservesAndObeysEuler) {
  constexpr double kStableAngle_rad = 0.05;  // stays within ~3 degrees
  constexpr double kTumbleAngle_rad = 1.0;   // leaves by more than ~57 degrees
  const Eigen::Vector3d omega(1.6, 160.0, 0.8);
  double drift = 0.0;
  EXPECT_LT(torque_free_drift(bare_body({2e-6, 1e-6, 3e-6}), omega, &drift), kStableAngle_rad)
      << "Y smallest";
  EXPECT_LT(drift, kEnergyTol);
  EXPECT_LT(torque_free_drift(bare_body({2e-6, 5e-6, 3e-6}), omega, &drift), kStableAngle_rad)
      << "Y largest";
  EXPECT_LT(drift, kEnergyTol);
  EXPECT_GT(torque_free_drift(bare_body({1e-6, 2e-6, 3e-6}), omega, &drift), kTumbleAngle_rad)
      << "Y intermediate";
  EXPECT_LT(drift, kEnergyTol);
}

// The time step gives a converged answer: max height within 5 mm of a run at 1/8 the step
// (and a 8^4 times tighter error tolerance, RK4's order), and the error shrinks with the step.
// Checked on every example design, the tumbling one included. That one is unstable about its
// intermediate axis: a difference in its spin grows tenfold every 20 ms (measured) until it
// flips at 0.14 s, and its peak comes after the flip, so its peak is set by how exactly it
// was launched, not only by the step: a launch wobble of a millionth of the spin (0.009
// degrees a second, far below any hand's) moves it by 37 mm (measured 12 mm for a ten-millionth).
// Its step's error is held to that: within the spread of the wobbled launches' peaks (measured
// 23.9 mm at the default step, 4.7 mm at half of it). The other designs' peaks change by less
// than 0.01 mm between the default step and an eighth of it.
TEST(FlightTest, ConvergesInTimeStep) {
  constexpr double kHeightTol_m = 0.005;  // converged peak height, m
  constexpr double kWobbleShare = 1e-6;   // the tumbling design's launch wobble, share of the spin
  for (const char* name : {"classic-two-blade", "three-blade", "four-blade", "freeform-asymmetric",
                           "off-axis", "intermediate-axis", "zero-angle"}) {
    const FlightModel model = make_flight_model(test::example(name));
    std::vector<double> peaks;
    SimulationSettings s;
    for (int k = 0; k <= 3; ++k) {
      s = SimulationSettings{};
      s.dt_s /= 1 << k;
      s.tolerance /= std::pow(2.0, 4 * k);
      peaks.push_back(simulate(model, default_table(), paper_launch(), s).max_height_m);
    }
    double tol = kHeightTol_m;
    if (std::string(name) == "intermediate-axis") {
      double spread = 0.0;  // at the finest step, launched with a wobble about world X or Z
      for (const int axis : {0, 2}) {
        for (const double sign : {-1.0, 1.0}) {
          Launch wobbled = paper_launch();
          wobbled.omega_rad_s[axis] += sign * kWobbleShare * wobbled.omega_rad_s.norm();
          spread = std::max(
              spread,
              std::abs(simulate(model, default_table(), wobbled, s).max_height_m - peaks[3]));
        }
      }
      tol = spread;
    }
    EXPECT_LT(std::abs(peaks[0] - peaks[3]), tol) << name;
    EXPECT_LT(std::abs(peaks[1] - peaks[3]), tol) << name;
    EXPECT_LE(std::abs(peaks[1] - peaks[3]), std::abs(peaks[0] - peaks[3]) + 1e-6) << name;
  }
}

TEST(FlightTest, ConvergesInElementCount) {
  constexpr double kHeightTol_m = 0.02;  // 10 elements against 80
  const Design d = test::example("classic-two-blade");
  SimulationSettings s;
  std::vector<double> peaks;
  for (int n : {10, 20, 40, 80}) {
    peaks.push_back(
        simulate(make_flight_model(d, n), default_table(), paper_launch(), s).max_height_m);
  }
  EXPECT_LT(std::abs(peaks[0] - peaks[3]), kHeightTol_m);
  EXPECT_LT(std::abs(peaks[2] - peaks[3]), std::abs(peaks[0] - peaks[3]));
}

// Reflecting the design in the XY plane (Phi -> -Phi, Theta -> -Theta, y -> -y) and spinning
// it the other way gives the mirror-image flight.
TEST(FlightTest, MirroredDesignSpunTheOtherWayFliesTheSame) {
  constexpr double kHeightTol_m = 1e-6;
  Design d = test::rotor(3, 0.07, 0.025, deg_to_rad(18.0));
  d.wings[1].outline_m[2].x() += 0.01;  // not symmetric in itself
  d.wings[2].mounting_direction_rad += 0.2;
  Design mirrored = d;
  for (Wing& w : mirrored.wings) {
    w.mounting_direction_rad = -w.mounting_direction_rad;
    w.mounting_angle_rad = -w.mounting_angle_rad;
    for (Eigen::Vector2d& p : w.outline_m) p.y() = -p.y();
  }
  SimulationSettings s;
  s.duration_s = 3.0;
  const Flight a = simulate(make_flight_model(d), default_table(), paper_launch(160.0), s);
  const Flight b = simulate(make_flight_model(mirrored), default_table(), paper_launch(-160.0), s);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    EXPECT_NEAR(a.samples[k].height_m(), b.samples[k].height_m(), kHeightTol_m) << "sample " << k;
    EXPECT_NEAR(a.samples[k].position_m.z(), -b.samples[k].position_m.z(), kHeightTol_m)
        << "sample " << k;
  }
  EXPECT_EQ(a.failed, b.failed);
}

// A coefficient file may hold negative drag; the flight must end, not run away for ever.
TEST(FlightTest, RunawayFlightEndsAsDiverged) {
  AeroModel model;
  model.kind = AeroModel::Kind::Rbf;
  model.rbf.centers = {{deg_to_rad(20.0), 1e4, -50.0, 5.0}};
  const CoefficientTable table(model);
  const Flight f = simulate(make_flight_model(test::rotor(2)), table, paper_launch());
  EXPECT_EQ(f.end_reason, EndReason::Diverged);
  EXPECT_LE(f.steps, 200001);
}

TEST(FlightTest, TiltPast30DegreesIsAFailureButTheFlightGoesOn) {
  const FlightModel model = bare_body({1e-6, 2e-6, 3e-6});  // spins about the intermediate axis
  SimulationSettings s;
  s.aerodynamics = false;
  s.gravity = false;
  s.duration_s = 5.0;
  Launch launch;
  launch.omega_rad_s = {1.6, 160.0, 0.8};
  const Flight f = simulate(model, default_table(), launch, s);
  ASSERT_TRUE(f.failed);
  EXPECT_GT(f.failure_time_s, 0.0);
  EXPECT_NEAR(f.flight_time_s, 5.0, 1e-9);
  EXPECT_GT(f.samples.back().t_s, f.failure_time_s);
}

}  // namespace
}  // namespace bamboo
