// Rigid-body flight to the ground (paper 4.4, eqs. 5-6; paper 3 "Flight Trajectory
// Visualization"; the state and its derivative: model/flight_dynamics.h).
//
// The loop has three parts:
//  - step control: RK4 steps adapt to a local error tolerance. With k5 the rate at the step's
//    end (the next step's k1, so it is free), y3 = y_n + h (k1/6 + k2/3 + k3/3 + k5/6) is third
//    order, and |y4 - y3| = h/6 |k4 - k5| estimates the local error; for q, k5 is the end's
//    angular velocity carried into the step's chart, dexp^-1_Theta(omega_n+1). A smooth flight
//    takes the largest step; a tumbling body (its wobble as fast as its spin) takes short ones.
//  - events: the stick tilting past 30 degrees while the model holds (failed, the red X; the
//    flight goes on), the model's validity limit (spin below a share of the launch spin or
//    reversed, or a fall faster than the blade tips move: the quasi-steady premise of dominant
//    rotation fails, paper 8; the flight goes on), and the touchdown of the copter's lowest point,
//    which ends it;
//  - sampling: the trajectory is sampled between steps by the cubic Hermite through both ends
//    of a step, so the sample spacing never shortens a step.
// The wake starts in equilibrium with the launch state (the copter was spun up before release),
// or as the launch gives it.
#include "bamboo/flight.h"

#include <algorithm>
#include <cmath>

#include "model/flight_dynamics.h"

namespace bamboo {
namespace {

using flight_detail::Dynamics;
using flight_detail::Offset;
using flight_detail::State;
using flight_detail::StepSpan;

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
  out.inflow_m_s = s.u;
  return out;
}

double lowest_point_m(const FlightModel& model, const State& s) {
  const Eigen::Matrix3d R = s.q.toRotationMatrix();
  double lowest = s.x.y();
  for (const Eigen::Vector3d& p : model.hull_points_m)
    lowest = std::min(lowest, s.x.y() + R.row(1).dot(p));
  return lowest;
}

bool finite(const State& s) {
  return s.x.allFinite() && s.v.allFinite() && s.q.coeffs().allFinite() && s.L.allFinite() &&
         std::isfinite(s.u);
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
    (flight_detail::hermite(a, da, b, db, h, mid) > 0.0 ? lo : hi) = mid;
  }
  return t0 + hi * h;
}

// the starting state: the launch, with the wake in equilibrium for it
State initial_state(const FlightModel& model, const CoefficientTable& table, const Launch& launch,
                    const SimulationSettings& settings) {
  State s;
  s.x = launch.position_m;
  s.v = launch.velocity_m_s;
  s.q = launch.orientation.normalized();
  const Eigen::Matrix3d R = s.q.toRotationMatrix();
  s.L = R * model.mass.inertia_kg_m2 * R.transpose() * launch.omega_rad_s;
  if (launch.wake) {
    s.u = launch.wake->uniform_m_s;
  } else if (settings.aerodynamics && settings.inflow) {
    s.u = equilibrium_inflow(model.elements, model.disk, table, R.transpose() * s.v,
                             R.transpose() * launch.omega_rad_s)
              .uniform_m_s;
  }
  return s;
}

// Step control: from s, the longest step up to the current size that meets the tolerance.
class StepControl {
 public:
  StepControl(const Dynamics& dynamics, const SimulationSettings& settings, double momentum_scale)
      : dynamics_(dynamics),
        settings_(settings),
        momentum_scale_(momentum_scale),
        max_step_(std::max(kMinStep_s, settings.dt_s)),
        h_(max_step_) {}

  struct Accepted {
    State next;
    Offset k5;
    Eigen::Vector3d theta, k5_theta;
    double h = 0.0;
  };

  // false when no step is finite even at the smallest size
  bool advance(const State& s, const Offset& k1, double t, Accepted* out, int* rejected) {
    for (;;) {
      const double step = std::min(h_, settings_.duration_s - t);  // never past the time limit
      Offset k4;
      Eigen::Vector3d theta;
      const State next = dynamics_.step(s, k1, step, &k4, &theta);
      if (!finite(next)) {
        if (step <= kMinStep_s) return false;
        h_ = step / 4;
        continue;
      }
      const Offset k5 = dynamics_.rate(next, Offset{});
      const Eigen::Vector3d k5_theta = flight_detail::dexp_inverse(theta, k5.theta);
      const double error = flight_detail::local_error(k4, k5, k5_theta, step, momentum_scale_);
      if (error > settings_.tolerance && step > kMinStep_s) {
        h_ = std::max(kMinStep_s,
                      step * std::max(0.2, 0.9 * std::pow(settings_.tolerance / error, 0.25)));
        ++*rejected;
        continue;  // retry from s with the same k1
      }
      // grow the step after an easy one
      h_ = std::min(
          max_step_,
          step *
              std::min(2.0, 0.9 * std::pow(settings_.tolerance / std::max(error, 1e-300), 0.25)));
      *out = Accepted{next, k5, theta, k5_theta, step};
      return true;
    }
  }

  static constexpr double kMinStep_s = 1e-6;  // below this the step is taken whatever its error

 private:
  const Dynamics& dynamics_;
  const SimulationSettings& settings_;
  double momentum_scale_;
  double max_step_;
  double h_;
};

// Events inside an accepted step: failure, the model's validity limit, touchdown.
class FlightEvents {
 public:
  FlightEvents(const FlightModel& model, const SimulationSettings& settings,
               const FlightSample& launch, const State& start, Flight* flight)
      : model_(model),
        settings_(settings),
        launch_spin_(launch.spin_rad_s),
        lowest_(lowest_point_m(model, start)),
        flight_(flight) {}

  // after the step `span` from `previous` to `current`; returns the touchdown time or -1
  double observe(const StepSpan& span, const FlightSample& previous, const FlightSample& current) {
    if (flight_->model_limit == ModelLimit::None) check_validity(span, previous, current);
    // a tilt past 30 degrees is a failure while the copter spins (the model holds); once the
    // spin is gone every copter tumbles, which says nothing about the design
    if (!flight_->failed && current.tilt_rad > kFailureTilt_rad) {
      const double t =
          crossing_time(span.t0, span.h, previous.tilt_rad, current.tilt_rad, kFailureTilt_rad);
      if (flight_->model_limit == ModelLimit::None || t <= flight_->model_valid_until_s) {
        flight_->failed = true;
        flight_->failure_time_s = t;
      }
    }
    const double lowest = lowest_point_m(model_, *span.end);
    double touchdown = -1.0;
    if (settings_.stop_at_ground && lowest <= 0.0) {
      // the lowest point falls at about the centre of mass's vertical speed
      touchdown = touchdown_time(span.t0, span.h, lowest_, previous.velocity_m_s.y(), lowest,
                                 current.velocity_m_s.y());
    }
    lowest_ = lowest;
    return touchdown;
  }

 private:
  // the spin's share of the launch spin along the launch's sense, and how much faster the
  // centre of mass falls than the blade tips move (both > 0 while the model holds)
  double spin_margin(const FlightSample& s) const {
    return launch_spin_ != 0.0 ? s.spin_rad_s / launch_spin_ - settings_.valid_spin_fraction : 1.0;
  }
  double descent_margin(const FlightSample& s) const {
    return std::abs(s.spin_rad_s) * model_.disk.radius_m + s.velocity_m_s.y();
  }

  void check_validity(const StepSpan& span, const FlightSample& previous,
                      const FlightSample& current) {
    const double spin_before = spin_margin(previous), spin_after = spin_margin(current);
    const double fall_before = descent_margin(previous), fall_after = descent_margin(current);
    double t_spin = -1.0, t_fall = -1.0;
    if (spin_after < 0.0) t_spin = crossing_time(span.t0, span.h, spin_before, spin_after, 0.0);
    if (fall_after < 0.0) t_fall = crossing_time(span.t0, span.h, fall_before, fall_after, 0.0);
    if (t_spin < 0.0 && t_fall < 0.0) return;
    const bool spin_first = t_spin >= 0.0 && (t_fall < 0.0 || t_spin <= t_fall);
    flight_->model_limit = spin_first ? ModelLimit::SpinDecayed : ModelLimit::FastDescent;
    flight_->model_valid_until_s = spin_first ? t_spin : t_fall;
  }

  const FlightModel& model_;
  const SimulationSettings& settings_;
  double launch_spin_;
  double lowest_;
  Flight* flight_;
};

// Sampling: the samples at multiples of the interval, read off each step's Hermite.
class Sampler {
 public:
  Sampler(const FlightModel& model, double interval, Flight* flight)
      : model_(model), interval_(std::max(StepControl::kMinStep_s, interval)), flight_(flight) {}

  // the samples inside (t0, t_end) of the step
  void until(const StepSpan& span, double t_end) {
    for (; index_ * interval_ < t_end - 1e-12; ++index_) {
      const double ts = index_ * interval_;
      flight_->samples.push_back(sample_of(model_, span.at(ts), ts));
    }
  }

  // the step's end too when it is the last or falls on a sample time
  void end_of_step(const FlightSample& end, bool last) {
    const bool on_time = index_ * interval_ <= end.t_s + 1e-12;
    if (last || on_time) flight_->samples.push_back(end);
    if (on_time) ++index_;
  }

 private:
  const FlightModel& model_;
  double interval_;
  long index_ = 1;
  Flight* flight_;
};

}  // namespace

const char* name(EndReason reason) {
  switch (reason) {
    case EndReason::Landed:
      return "landed";
    case EndReason::Diverged:
      return "diverged";
    case EndReason::TimeLimit:
      break;
  }
  return "time limit";
}

const char* name(ModelLimit limit) {
  switch (limit) {
    case ModelLimit::SpinDecayed:
      return "spin decayed";
    case ModelLimit::FastDescent:
      return "fast descent";
    case ModelLimit::None:
      break;
  }
  return "none";
}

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
    for (const Eigen::Vector2d& p : wing.outline_m) {
      const Eigen::Vector3d point = wing_point(frame, wing, p);
      model.hull_points_m.push_back(point - com);
      model.disk.radius_m = std::max(model.disk.radius_m, std::hypot(point.x(), point.z()));
    }
  }
  model.disk.area_m2 = kPi * model.disk.radius_m * model.disk.radius_m;
  return model;
}

Launch paper_launch(double spin_rad_s, double tilt_rad, double height_m) {
  Launch launch;
  launch.position_m = Eigen::Vector3d(0.0, height_m, 0.0);
  launch.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitZ()));
  launch.omega_rad_s = spin_rad_s * (launch.orientation * Eigen::Vector3d::UnitY());
  return launch;
}

Launch hand_launch(const LaunchSettings& settings) {
  return paper_launch(settings.spin_rad_s, settings.tilt_rad, settings.height_m);
}

Launch launch_of(const Design& design) {
  return hand_launch(design.launch.value_or(LaunchSettings{}));
}

Flight simulate(const FlightModel& model, const CoefficientTable& coefficients,
                const Launch& launch, const SimulationSettings& settings) {
  // past these the state has left the model (a coefficient file with negative drag can
  // accelerate the copter without bound): end as "diverged" instead of stepping for ever
  constexpr double kMaxSpeed_m_s = 340.0;  // the speed of sound
  constexpr int kMaxSteps = 200000;        // ~1 s of computing at worst
  const Dynamics dynamics(model, coefficients, settings);

  State s = initial_state(model, coefficients, launch, settings);
  // |L| at launch, or that of a 1 rad/s spin for a copter launched without spin
  const double momentum_scale = std::max(s.L.norm(), model.mass.inertia_kg_m2.trace() / 3.0);

  Flight flight;
  flight.samples.reserve(
      static_cast<std::size_t>(settings.duration_s / std::max(settings.sample_interval_s, 1e-6)) +
      2);
  FlightSample current = sample_of(model, s, 0.0);
  flight.samples.push_back(current);
  flight.max_height_m = s.x.y();
  FlightEvents events(model, settings, current, s, &flight);
  Sampler sampler(model, settings.sample_interval_s, &flight);
  StepControl control(dynamics, settings, momentum_scale);

  double t = 0.0;
  Offset k1 = dynamics.rate(s, Offset{});
  while (t < settings.duration_s - 1e-12) {
    StepControl::Accepted step;
    if (!control.advance(s, k1, t, &step, &flight.rejected_steps) ||
        step.next.v.norm() > kMaxSpeed_m_s || ++flight.steps > kMaxSteps) {
      flight.end_reason = EndReason::Diverged;
      break;
    }
    const StepSpan span{t, step.h, &s, &step.next, &k1, &step.k5, step.theta, step.k5_theta};
    t = step.h == settings.duration_s - t ? settings.duration_s : t + step.h;
    const FlightSample previous = current;
    current = sample_of(model, step.next, t);
    flight.max_height_m = std::max(flight.max_height_m, span.peak_height_m());
    const double touchdown = events.observe(span, previous, current);
    if (touchdown >= 0.0) {
      flight.landed = true;
      flight.end_reason = EndReason::Landed;
      sampler.until(span, touchdown);
      flight.samples.push_back(sample_of(model, span.at(touchdown), touchdown));
      t = touchdown;
      break;
    }
    sampler.until(span, t);
    sampler.end_of_step(current, t == settings.duration_s);
    s = step.next;
    k1 = step.k5;
  }
  flight.flight_time_s = t;
  if (flight.model_limit == ModelLimit::None) flight.model_valid_until_s = t;
  flight.model_valid_until_s = std::min(flight.model_valid_until_s, t);
  return flight;
}

}  // namespace bamboo
