// Rigid-body flight (paper 4.4, eqs. 5-6; paper 3 "Flight Trajectory Visualization").
//
// State: centre-of-mass position x and velocity v, orientation q (body -> world) and the
// world-frame angular momentum L about the centre of mass. With R = R(q), body inertia I:
//   omega = R I^-1 R^T L
//   dx/dt = v
//   dv/dt = R F_body / m - g Y                 (eq. 5)
//   dq/dt = 1/2 (0, omega) q
//   dL/dt = R tau_body                         (eq. 6)
// F_body, tau_body are the aerodynamic loads for the body-frame velocities R^T v and
// I^-1 R^T L. Time stepping is RK4 for x, v, L and its Lie-group form (Munthe-Kaas, RKMK4)
// for q: each stage rotates the step's start by q = exp(theta) q_n with
//   d theta/dt = dexp^-1_theta(omega) = omega - 1/2 theta x omega + 1/12 theta x (theta x omega),
// so a steady spin, the copter's dominant motion, is integrated exactly however long the step.
// The step adapts: with k5 the rate at the step's end (the next step's k1, so it is free),
//   y3 = y_n + h (k1/6 + k2/3 + k3/3 + k5/6)
// is third order, and |y4 - y3| = h/6 |k4 - k5| estimates the local error; for q, k5 is the
// end's angular velocity carried into the step's chart, dexp^-1_Theta(omega_n+1), as the
// stages' rates are. A smooth flight takes the largest step; a tumbling body (its wobble as
// fast as its spin) takes short ones. The trajectory is sampled between steps by the cubic
// Hermite through both ends of a step (k1 and k5 are the end slopes; q through theta), so
// the sample spacing never shortens a step.
// The flight ends when the lowest point of the copter reaches the ground, at the time limit,
// or when the spin about the stick has decayed below a share of the launch spin, where the
// model's premise of dominant rotation no longer holds (paper 8). It has failed once the stick
// tilts past 30 degrees; the simulation goes on after that.
#include "bamboo/flight.h"

#include <algorithm>
#include <cmath>

namespace bamboo {
namespace {

struct State {
  Eigen::Vector3d x, v;
  Eigen::Quaterniond q;
  Eigen::Vector3d L;
};

// a stage's offset from the step's start; theta is the rotation vector in the world frame
struct Offset {
  Eigen::Vector3d dx, dv, theta, dL;
};

Eigen::Quaterniond rotation_exp(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

Eigen::Vector3d dexp_inverse(const Eigen::Vector3d& theta, const Eigen::Vector3d& omega) {
  const Eigen::Vector3d t_w = theta.cross(omega);
  return omega - 0.5 * t_w + theta.cross(t_w) / 12.0;
}

class Dynamics {
 public:
  Dynamics(const FlightModel& model, const CoefficientTable& table, const SimulationSettings& s)
      : model_(model), table_(table), settings_(s) {}

  // the time derivative at base + offset, with the rotation part in the Lie algebra
  Offset rate(const State& base, const Offset& o) const {
    const Eigen::Quaterniond q = rotation_exp(o.theta) * base.q;
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Eigen::Vector3d v = base.v + o.dv;
    const Eigen::Vector3d L = base.L + o.dL;
    const Eigen::Vector3d omega_body = model_.inertia_inverse_kg_m2 * (R.transpose() * L);
    Offset r;
    r.dx = v;
    r.dv = Eigen::Vector3d::Zero();
    r.dL = Eigen::Vector3d::Zero();
    if (settings_.aerodynamics) {
      const AeroLoads loads = aerodynamic_loads(model_.elements, table_, R.transpose() * v, omega_body);
      r.dv = R * loads.force_N / model_.mass.mass_kg;
      r.dL = R * loads.torque_N_m;
    }
    if (settings_.gravity) r.dv.y() -= kGravity_m_s2;
    r.theta = dexp_inverse(o.theta, R * omega_body);
    return r;
  }

  static Offset zero() {
    return {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
            Eigen::Vector3d::Zero()};
  }

  // one RK4 step from s with k1 = rate(s) given; `k4` receives the last stage's rate and
  // `theta` the step's rotation vector
  State step(const State& s, const Offset& k1, double h, Offset* k4_out, Eigen::Vector3d* theta) const {
    const auto scaled = [](const Offset& k, double f) {
      return Offset{f * k.dx, f * k.dv, f * k.theta, f * k.dL};
    };
    const Offset k2 = rate(s, scaled(k1, h / 2));
    const Offset k3 = rate(s, scaled(k2, h / 2));
    const Offset k4 = rate(s, scaled(k3, h));
    State next;
    next.x = s.x + h / 6 * (k1.dx + 2 * k2.dx + 2 * k3.dx + k4.dx);
    next.v = s.v + h / 6 * (k1.dv + 2 * k2.dv + 2 * k3.dv + k4.dv);
    next.L = s.L + h / 6 * (k1.dL + 2 * k2.dL + 2 * k3.dL + k4.dL);
    *theta = h / 6 * (k1.theta + 2 * k2.theta + 2 * k3.theta + k4.theta);
    next.q = (rotation_exp(*theta) * s.q).normalized();
    *k4_out = k4;
    return next;
  }

 private:
  const FlightModel& model_;
  const CoefficientTable& table_;
  const SimulationSettings& settings_;
};

// h/6 |k4 - k5| in units where 1 is a metre, a metre per second, a radian or |L| at launch;
// k5_theta is the end's rotation rate in the step's chart
double local_error(const Offset& k4, const Offset& k5, const Eigen::Vector3d& k5_theta, double h,
                   double momentum_scale) {
  const double e = std::max({(k4.dx - k5.dx).norm(), (k4.dv - k5.dv).norm(),
                             (k4.theta - k5_theta).norm(), (k4.dL - k5.dL).norm() / momentum_scale});
  return h / 6 * e;
}

// the cubic Hermite at u in [0, 1] through a (slope da) and b (slope db) over a step of h
template <typename T>
T hermite(const T& a, const T& da, const T& b, const T& db, double h, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * a + ((u3 - 2 * u2 + u) * h) * da + (-2 * u3 + 3 * u2) * b +
         ((u3 - u2) * h) * db;
}

// one accepted step, for sampling inside it
struct StepSpan {
  double t0, h;
  const State* start;
  const State* end;
  const Offset* k1;  // rate at the start
  const Offset* k5;  // rate at the end
  Eigen::Vector3d theta, k5_theta;  // rotation over the step, end rate in the step's chart

  State at(double t) const {
    const double u = std::clamp((t - t0) / h, 0.0, 1.0);
    State s;
    s.x = hermite(start->x, k1->dx, end->x, k5->dx, h, u);
    s.v = hermite(start->v, k1->dv, end->v, k5->dv, h, u);
    s.L = hermite(start->L, k1->dL, end->L, k5->dL, h, u);
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    s.q = (rotation_exp(hermite(zero, k1->theta, theta, k5_theta, h, u)) * start->q).normalized();
    return s;
  }

  // the highest point of the height's Hermite cubic over the step: its ends or a stationary
  // point inside, so the peak does not depend on where the steps and samples fall
  double peak_height_m() const {
    const double a = start->x.y(), b = end->x.y(), da = h * k1->dx.y(), db = h * k5->dx.y();
    // d/du of the cubic: 3 c3 u^2 + 2 c2 u + da with c3 = 2a + da - 2b + db, c2 = 3(b - a) - 2da - db
    const double c3 = 2 * a + da - 2 * b + db, c2 = 3 * (b - a) - 2 * da - db;
    double peak = std::max(a, b);
    const auto consider = [&](double u) {
      if (u > 0.0 && u < 1.0) peak = std::max(peak, ((c3 * u + c2) * u + da) * u + a);
    };
    if (std::abs(c3) < 1e-300) {
      if (c2 != 0.0) consider(-da / (2 * c2));
    } else {
      const double disc = c2 * c2 - 3 * c3 * da;
      if (disc >= 0.0) {
        const double r = std::sqrt(disc);
        consider((-c2 + r) / (3 * c3));
        consider((-c2 - r) / (3 * c3));
      }
    }
    return peak;
  }
};

FlightSample sample_of(const FlightModel& model, const State& s, double t) {
  FlightSample out;
  out.t_s = t;
  out.position_m = s.x;
  out.velocity_m_s = s.v;
  out.orientation = s.q;
  const Eigen::Matrix3d R = out.orientation.toRotationMatrix();
  out.angular_momentum = s.L;
  out.omega_rad_s = R * (model.inertia_inverse_kg_m2 * (R.transpose() * s.L));
  const Eigen::Vector3d stick = R.col(1);
  out.spin_rad_s = out.omega_rad_s.dot(stick);
  out.tilt_rad = std::acos(std::clamp(stick.y(), -1.0, 1.0));
  out.kinetic_energy_J =
      0.5 * model.mass.mass_kg * s.v.squaredNorm() + 0.5 * out.omega_rad_s.dot(s.L);
  return out;
}

double lowest_point_m(const FlightModel& model, const State& s) {
  const Eigen::Matrix3d R = s.q.toRotationMatrix();
  double lowest = s.x.y();
  for (const Eigen::Vector3d& p : model.hull_points_m) lowest = std::min(lowest, s.x.y() + R.row(1).dot(p));
  return lowest;
}

bool finite(const State& s) {
  return s.x.allFinite() && s.v.allFinite() && s.q.coeffs().allFinite() && s.L.allFinite();
}

// the time in [t0, t0 + h] where a quantity that went from a to b crosses the threshold
double crossing_time(double t0, double h, double a, double b, double threshold) {
  const double span = b - a;
  const double share = span != 0.0 ? std::clamp((threshold - a) / span, 0.0, 1.0) : 1.0;
  return t0 + share * h;
}

// the time in [t0, t0 + h] where a height going from a (rate da) to b (rate db) reaches 0,
// on the cubic Hermite through both ends: exact for a fall under gravity alone
double touchdown_time(double t0, double h, double a, double da, double b, double db) {
  double lo = 0.0, hi = 1.0;  // the height is > 0 at lo and <= 0 at hi
  for (int k = 0; k < 60 && hi - lo > 1e-12; ++k) {
    const double mid = 0.5 * (lo + hi);
    (hermite(a, da, b, db, h, mid) > 0.0 ? lo : hi) = mid;
  }
  return t0 + hi * h;
}

}  // namespace

FlightModel make_flight_model(const Design& design, int elements_per_wing) {
  FlightModel model;
  model.mass = mass_properties(design);
  model.inertia_inverse_kg_m2 = model.mass.inertia_kg_m2.inverse();
  const Eigen::Vector3d& com = model.mass.center_of_mass_m;
  model.elements = make_element_set(wing_elements(design, elements_per_wing), com);
  model.hull_points_m.push_back(-com);
  model.hull_points_m.push_back(Eigen::Vector3d(0.0, design.stick.length_m, 0.0) - com);
  for (const Wing& wing : design.wings) {
    const WingFrame frame = wing_frame(design, wing);
    for (const Eigen::Vector2d& p : wing.outline_m) model.hull_points_m.push_back(wing_point(frame, wing, p) - com);
  }
  return model;
}

Launch paper_launch(double spin_rad_s, double tilt_rad, double height_m) {
  Launch launch;
  launch.position_m = Eigen::Vector3d(0.0, height_m, 0.0);
  launch.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitZ()));
  launch.omega_rad_s = spin_rad_s * (launch.orientation * Eigen::Vector3d::UnitY());
  return launch;
}

Flight simulate(const FlightModel& model, const CoefficientTable& coefficients,
                const Launch& launch, const SimulationSettings& settings) {
  constexpr double kMinStep_s = 1e-6;  // below this the step is taken whatever its error
  // past these the state has left the model (a coefficient file with negative drag can
  // accelerate the copter without bound): end as "diverged" instead of stepping for ever
  constexpr double kMaxSpeed_m_s = 340.0;  // the speed of sound
  constexpr int kMaxSteps = 200000;        // ~1 s of computing at worst
  const Dynamics dynamics(model, coefficients, settings);
  const double max_step = std::max(kMinStep_s, settings.dt_s);
  const double interval = std::max(kMinStep_s, settings.sample_interval_s);

  State s;
  s.x = launch.position_m;
  s.v = launch.velocity_m_s;
  s.q = launch.orientation.normalized();
  const Eigen::Matrix3d R0 = s.q.toRotationMatrix();
  s.L = R0 * model.mass.inertia_kg_m2 * R0.transpose() * launch.omega_rad_s;
  const double momentum_scale = std::max(s.L.norm(), 1e-300);

  Flight flight;
  flight.samples.reserve(static_cast<std::size_t>(settings.duration_s / interval) + 2);
  FlightSample current = sample_of(model, s, 0.0);
  flight.samples.push_back(current);
  flight.max_height_m = s.x.y();
  const double launch_spin = std::abs(current.spin_rad_s);
  double lowest = lowest_point_m(model, s);
  flight.end_reason = "time limit";

  // the samples at multiples of the interval inside (t0, t_end) of a step, then the end
  long sample_index = 1;
  const auto sample_until = [&](const StepSpan& span, double t_end) {
    for (; sample_index * interval < t_end - 1e-12; ++sample_index) {
      const double ts = sample_index * interval;
      flight.samples.push_back(sample_of(model, span.at(ts), ts));
    }
  };

  double t = 0.0, h = max_step;
  Offset k1 = dynamics.rate(s, Dynamics::zero());
  while (t < settings.duration_s - 1e-12) {
    const double step = std::min(h, settings.duration_s - t);  // never past the time limit
    Offset k4;
    Eigen::Vector3d theta;
    const State next = dynamics.step(s, k1, step, &k4, &theta);
    if (!finite(next)) {
      if (step > kMinStep_s) {
        h = step / 4;
        continue;
      }
      flight.end_reason = "diverged";
      break;
    }
    const Offset k5 = dynamics.rate(next, Dynamics::zero());
    const Eigen::Vector3d k5_theta = dexp_inverse(theta, k5.theta);
    const double error = local_error(k4, k5, k5_theta, step, momentum_scale);
    if (error > settings.tolerance && step > kMinStep_s) {
      h = std::max(kMinStep_s, step * std::max(0.2, 0.9 * std::pow(settings.tolerance / error, 0.25)));
      ++flight.rejected_steps;
      continue;  // rejected: retry from s with the same k1
    }
    // grow the step after an easy one; a last step cut short by the time limit ends the loop
    h = std::min(max_step, step * std::min(2.0, 0.9 * std::pow(settings.tolerance / std::max(error, 1e-300), 0.25)));

    ++flight.steps;
    if (next.v.norm() > kMaxSpeed_m_s || flight.steps > kMaxSteps) {
      flight.end_reason = "diverged";
      break;
    }
    const StepSpan span{t, step, &s, &next, &k1, &k5, theta, k5_theta};
    const double t0 = t;
    t = step == settings.duration_s - t ? settings.duration_s : t + step;
    const FlightSample previous = current;
    current = sample_of(model, next, t);
    flight.max_height_m = std::max(flight.max_height_m, span.peak_height_m());
    if (!flight.failed && current.tilt_rad > kFailureTilt_rad) {
      flight.failed = true;
      flight.failure_time_s =
          crossing_time(t0, step, previous.tilt_rad, current.tilt_rad, kFailureTilt_rad);
    }
    const double next_lowest = lowest_point_m(model, next);
    const bool landed = settings.stop_at_ground && next_lowest <= 0.0;
    const bool decayed = std::abs(current.spin_rad_s) < settings.min_spin_fraction * launch_spin;
    if (landed) {
      flight.landed = true;
      flight.end_reason = "landed";
      // the lowest point falls at about the centre of mass's vertical speed
      flight.flight_time_s = touchdown_time(t0, step, lowest, previous.velocity_m_s.y(), next_lowest,
                                            next.v.y());
      sample_until(span, flight.flight_time_s);
      flight.samples.push_back(sample_of(model, span.at(flight.flight_time_s), flight.flight_time_s));
      return flight;
    }
    sample_until(span, t);
    if (decayed || t == settings.duration_s || sample_index * interval <= t + 1e-12) {
      flight.samples.push_back(current);
      if (sample_index * interval <= t + 1e-12) ++sample_index;
    }
    if (decayed) {
      flight.end_reason = "spin decayed";
      flight.flight_time_s = t;
      return flight;
    }
    s = next;
    k1 = k5;
    lowest = next_lowest;
  }
  flight.flight_time_s = t;
  return flight;
}

}  // namespace bamboo
