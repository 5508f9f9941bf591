// The flight's state and its time derivative (paper 4.4, eqs. 5-6; the wake: bamboo/inflow.h).
//
// State: centre-of-mass position x and velocity v, orientation q (body -> world), the
// world-frame angular momentum L about the centre of mass, and the wake's uniform inflow u.
// With R = R(q), body inertia I:
//   omega = R I^-1 R^T L
//   dx/dt = v
//   dv/dt = R F_body / m - g Y                 (eq. 5)
//   dq/dt = 1/2 (0, omega) q
//   dL/dt = R tau_body                         (eq. 6)
//   du/dt = (u_ss - u) / tau0                  (the wake's relaxation; quasi-steady once the
//                                              spin has gone: bamboo/inflow.h, flight_wake)
// F_body, tau_body are the aerodynamic loads for the body-frame velocities R^T v and
// I^-1 R^T L in the air the wake moves (its gradient quasi-steady). RK4 integrates x, v, L, u
// as vectors and q in its
// Lie-group form (RKMK4): each stage rotates the step's start, q = exp(theta) q_n, with
//   d theta/dt = dexp^-1_theta(omega) = omega - 1/2 theta x omega + 1/12 theta x (theta x omega),
// so a steady spin, the copter's dominant motion, is integrated exactly however long the step.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "bamboo/flight.h"

namespace bamboo::flight_detail {

struct State {
  Eigen::Vector3d x, v;
  Eigen::Quaterniond q;
  Eigen::Vector3d L;
  double u = 0.0;  // the wake's uniform inflow, m/s
};

// a stage's offset from the step's start (or a rate); theta is a world-frame rotation vector
struct Offset {
  Eigen::Vector3d dx = Eigen::Vector3d::Zero(), dv = Eigen::Vector3d::Zero();
  Eigen::Vector3d theta = Eigen::Vector3d::Zero(), dL = Eigen::Vector3d::Zero();
  double du = 0.0;
};

Offset scaled(const Offset& k, double factor);

Eigen::Quaterniond rotation_exp(const Eigen::Vector3d& theta);
Eigen::Vector3d dexp_inverse(const Eigen::Vector3d& theta, const Eigen::Vector3d& omega);

class Dynamics {
 public:
  Dynamics(const FlightModel& model, const CoefficientTable& table, const SimulationSettings& s)
      : model_(model), table_(table), settings_(s) {}

  /// The time derivative at base + o, the rotation part in the Lie algebra.
  Offset rate(const State& base, const Offset& o) const;

  /// One RK4 step of h from s, with k1 = rate(s) given; `k4` receives the last stage's rate
  /// and `theta` the step's rotation vector.
  State step(const State& s, const Offset& k1, double h, Offset* k4, Eigen::Vector3d* theta) const;

 private:
  const FlightModel& model_;
  const CoefficientTable& table_;
  const SimulationSettings& settings_;
};

/// h/6 |k4 - k5| in units where 1 is a metre, a metre per second, a radian or |L| at launch
/// (the embedded third-order estimate; k5_theta is the end's rate in the step's chart).
double local_error(const Offset& k4, const Offset& k5, const Eigen::Vector3d& k5_theta, double h,
                   double momentum_scale);

/// The cubic Hermite at u in [0, 1] through a (slope da) and b (slope db) over a step of h.
template <typename T>
T hermite(const T& a, const T& da, const T& b, const T& db, double h, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * a + ((u3 - 2 * u2 + u) * h) * da + (-2 * u3 + 3 * u2) * b +
         ((u3 - u2) * h) * db;
}

/// One accepted step, for sampling and events inside it: the cubic Hermite through both ends
/// (k1, k5 the end slopes; q through the rotation vector).
struct StepSpan {
  double t0, h;
  const State* start;
  const State* end;
  const Offset* k1;                 // rate at the start
  const Offset* k5;                 // rate at the end
  Eigen::Vector3d theta, k5_theta;  // rotation over the step, end rate in the step's chart

  State at(double t) const;
  /// The highest point of the height's cubic over the step (its ends or a stationary point).
  double peak_height_m() const;
};

}  // namespace bamboo::flight_detail
