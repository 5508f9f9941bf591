// The rotor's wake: induced inflow through the swept disk (docs/model.md, "The rotor's wake").
//
// In the manner of Pitt & Peters' dynamic inflow: a uniform part v0 and a linear gradient g
// across the disk, so that at a point p (in the disk plane, from the stick axis) of a rotor of
// radius R the air moves along -stick at
//   w(p) = v0 + g . p / R.
// The uniform part is a state that relaxes to the value the rotor's thrust T asks for; the
// gradient is quasi-steady, in equilibrium with the thrust first moment m(g) it causes:
//   dv0/dt = (v0_ss - v0) / tau0,  tau0 = 4 R / (3 pi V_eff)        (apparent mass 8/3 rho R^3)
//   g = g_ss(m(g)),  g_ss = 2 m / (rho A R V_h)                      (Pitt-Peters' static gain)
//   v0_ss  = sign(T) v_h^2 / V_eff,  v_h^2 = |T| / (2 rho A)
// The gradient's own time constant, 32 R / (45 pi V_h), is 4-15 ms for a toy: its lag is left
// out (docs/model.md says why). m is linear in g to first order, m(g) = m(0) + J g, so
//   g = (I - K J)^-1 K m(0),  K = 2 / (rho A R V_h),
// and the loads follow to first order in g from the same pass over the elements.
// V_eff = sqrt(V_x^2 + V_ax^2) is the mass-flow speed through the disk, V_x the edgewise speed
// and V_ax the axial part, from the steady axial inflow curve (climb speed V_c along the thrust):
//   climb and hover (V_c >= 0):  V_ax = V_c/2 + sqrt(V_c^2/4 + v_h^2)   momentum theory
//   windmill brake (V_c <= -2 v_h): V_ax = -V_c/2 + sqrt(V_c^2/4 - v_h^2) momentum theory
//   in between (vortex ring and turbulent wake states): V_ax = v_h / f(V_c / v_h) with Leishman's
//   fit to measurements, f(x) = 1 - 1.125 x - 1.372 x^2 - 1.718 x^3 - 0.6566 x^4
// so v0_ss reproduces momentum theory in hover, climb and the windmill-brake state, and the
// measured inflow in between. V_h = V_eff + |v0_ss| V_ax / V_eff is Pitt-Peters' mass-flow
// parameter of the first harmonics (V_c + 2 v0 in axial flight).
// Once the rotor has stopped spinning and falls, tau0 is a few ms and v0 takes its tau0 -> 0
// limit (flight_wake below).
#pragma once

#include <Eigen/Core>

#include "bamboo/aero.h"
#include "bamboo/forces.h"

namespace bamboo {

/// The disk the wings sweep.
struct RotorDisk {
  double radius_m = 0.0;  // the farthest wing point from the stick axis
  double area_m2 = 0.0;   // pi R^2
};

/// The steady axial inflow curve: the axial mass-flow speed V_ax (>= 0) through a disk whose
/// thrust gives v_h (>= 0), climbing at climb_m_s along the thrust direction.
double axial_mass_flow_m_s(double climb_m_s, double v_hover_m_s);

/// What the wake relaxes to for the rotor's thrust and motion.
struct InflowTarget {
  double uniform_m_s = 0.0;        // v0_ss
  double mass_flow_m_s = 0.0;      // V_eff
  double harmonic_flow_m_s = 0.0;  // V_h
};

/// v0_ss, V_eff and V_h for thrust T (along +stick), climb speed V_c along +stick and edgewise
/// speed V_x >= 0 (all of the rotor's hub relative to still air far away).
InflowTarget inflow_target(const RotorDisk& disk, double thrust_N, double climb_m_s,
                           double edgewise_m_s);

/// The uniform state's time constant tau0.
double uniform_time_constant_s(const RotorDisk& disk, const InflowTarget& target);

/// K = 2 / (rho A R V_h), in m/s of gradient per N m of thrust first moment
/// m = sum_i T_i p_i (p_i in the disk plane): g_ss = K m.
double gradient_gain(const RotorDisk& disk, const InflowTarget& target);

/// The loads with the wake's uniform part v0 and its gradient in equilibrium with them, and
/// what v0 relaxes to: one pass over the elements (the gradient to first order).
struct WakeLoads {
  AeroLoads loads;
  BodyInflow inflow;    // v0 and the quasi-steady gradient, body frame
  InflowTarget target;  // for the thrust with that gradient
};
WakeLoads wake_loads(const ElementSet& elements, const RotorDisk& disk,
                     const CoefficientTable& coefficients, const Eigen::Vector3d& velocity_m_s,
                     const Eigen::Vector3d& omega_rad_s, double uniform_m_s);

/// The wake in flight: the loads in the air it moves and the rate of the uniform state u. While
/// tau0 >= kLaggingUniformTime_s, or the blade tips move faster than twice V_eff, the uniform
/// part is u and relaxes as above; once tau0 <= kQuasiSteadyUniformTime_s and the tips are no
/// faster than V_eff (a rotor that has stopped spinning and falls), it takes its tau0 -> 0
/// limit v* = v0_ss(T(v*)), one Newton step from u with the element loop's dT/dv0, and u
/// follows v* in kUniformTrackTime_s; in between, a smooth blend (docs/model.md, "The uniform
/// part once the spin has gone").
struct FlightWake {
  AeroLoads loads;
  double uniform_m_s = 0.0;        // the v0 the loads were evaluated at
  double uniform_rate_m_s2 = 0.0;  // du/dt
};
FlightWake flight_wake(const ElementSet& elements, const RotorDisk& disk,
                       const CoefficientTable& coefficients, const Eigen::Vector3d& velocity_m_s,
                       const Eigen::Vector3d& omega_rad_s, double uniform_state_m_s);

constexpr double kLaggingUniformTime_s = 0.020;
constexpr double kQuasiSteadyUniformTime_s = 0.010;
constexpr double kUniformTrackTime_s = 0.050;

/// The wake in equilibrium with the loads it causes, for a copter moving steadily with
/// centre-of-mass velocity v and angular velocity omega (body frame), in the body frame: what
/// `bamboo forces` reports, and the wake at launch and at a fit's first snapshot.
BodyInflow equilibrium_inflow(const ElementSet& elements, const RotorDisk& disk,
                              const CoefficientTable& coefficients,
                              const Eigen::Vector3d& velocity_m_s,
                              const Eigen::Vector3d& omega_rad_s);

}  // namespace bamboo
