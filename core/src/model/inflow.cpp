// The rotor's wake (docs/model.md, "The rotor's wake"; equations in bamboo/inflow.h).
//
// References: Pitt & Peters 1981, "Theoretical prediction of dynamic-inflow derivatives",
// Vertica 5:21-34 (the apparent masses 8/(3 pi) and 16/(45 pi)); Peters & HaQuang 1988,
// "Dynamic inflow for practical applications", J. Am. Helicopter Soc. 33(4):64-68 (the
// mass-flow parameters); Leishman 2006, Principles of Helicopter Aerodynamics, 2nd ed.,
// section 2.14 (the vortex-ring-state fit, k1..k4 = -1.125, -1.372, -1.718, -0.655; here with
// kappa = 1 so that it meets momentum theory at hover, and k4 = -0.6566 so that it meets the
// windmill-brake branch at V_c = -2 v_h).
#include "bamboo/inflow.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "bamboo/design.h"
#include "bamboo/forces.h"

namespace bamboo {
namespace {

// below this mass-flow speed the time constants stop growing: a still rotor's wake fades in
// about 0.4 R / 0.02 m/s, a couple of seconds for a toy
constexpr double kMinMassFlow_m_s = 0.02;

// Leishman's fit of the measured inflow ratio v0 / v_h against x = V_c / v_h in -2 <= x <= 0
double vortex_ring_inflow_ratio(double x) {
  constexpr double k1 = -1.125, k2 = -1.372, k3 = -1.718, k4 = -0.6566;
  return 1.0 + x * (k1 + x * (k2 + x * (k3 + x * k4)));
}

}  // namespace

double axial_mass_flow_m_s(double climb_m_s, double v_hover_m_s) {
  const double vc = climb_m_s, vh = v_hover_m_s;
  if (vc >= 0.0) return 0.5 * vc + std::sqrt(0.25 * vc * vc + vh * vh);
  if (vc <= -2.0 * vh) return -0.5 * vc + std::sqrt(std::max(0.25 * vc * vc - vh * vh, 0.0));
  return vh / vortex_ring_inflow_ratio(vc / vh);
}

InflowTarget inflow_target(const RotorDisk& disk, double thrust_N, double climb_m_s,
                           double edgewise_m_s) {
  InflowTarget target;
  if (!(disk.area_m2 > 0.0)) return target;
  // a reversed thrust blows the wake the other way: the same curve with climb measured along it
  const double sign = thrust_N < 0.0 ? -1.0 : 1.0;
  const double vh2 = std::abs(thrust_N) / (2.0 * kAirDensity_kg_m3 * disk.area_m2);
  const double axial = axial_mass_flow_m_s(sign * climb_m_s, std::sqrt(vh2));
  target.mass_flow_m_s = std::sqrt(edgewise_m_s * edgewise_m_s + axial * axial);
  if (target.mass_flow_m_s > 0.0) target.uniform_m_s = sign * vh2 / target.mass_flow_m_s;
  target.harmonic_flow_m_s =
      target.mass_flow_m_s > 0.0
          ? target.mass_flow_m_s + std::abs(target.uniform_m_s) * axial / target.mass_flow_m_s
          : 0.0;
  return target;
}

double uniform_time_constant_s(const RotorDisk& disk, const InflowTarget& target) {
  return 4.0 * disk.radius_m / (3.0 * kPi * std::max(target.mass_flow_m_s, kMinMassFlow_m_s));
}

double gradient_gain(const RotorDisk& disk, const InflowTarget& target) {
  if (!(disk.area_m2 > 0.0)) return 0.0;
  const double flow = std::max(target.harmonic_flow_m_s, kMinMassFlow_m_s);
  return 2.0 / (kAirDensity_kg_m3 * disk.area_m2 * disk.radius_m * flow);
}

namespace {

// the speed across the stick (std::hypot guards against overflow at a cost no speed here needs)
double edgewise_speed_m_s(const Eigen::Vector3d& velocity_m_s) {
  return std::sqrt(velocity_m_s.x() * velocity_m_s.x() + velocity_m_s.z() * velocity_m_s.z());
}

// g solving (I - KJ) g = K m(0), where KJ and K m(0) act in the disk plane only (X and Z; the
// Y row and column of KJ are zero): a 2 x 2 system by Cramer's rule, or no gradient rather than
// NaN where it is singular
Eigen::Vector3d gradient_solution(const Eigen::Matrix3d& kj, const Eigen::Vector3d& km) {
  const double a = 1.0 - kj(0, 0), b = -kj(0, 2), c = -kj(2, 0), d = 1.0 - kj(2, 2);
  const double det = a * d - b * c;
  const Eigen::Vector3d g((d * km.x() - b * km.z()) / det, 0.0, (a * km.z() - c * km.x()) / det);
  return g.allFinite() ? g : Eigen::Vector3d::Zero();
}

WakeLoads wake_loads_and_response(const ElementSet& elements, const RotorDisk& disk,
                                  const CoefficientTable& coefficients,
                                  const Eigen::Vector3d& velocity_m_s,
                                  const Eigen::Vector3d& omega_rad_s, double uniform_m_s,
                                  GradientResponse* response) {
  WakeLoads out;
  out.inflow.uniform_m_s = uniform_m_s;
  out.inflow.radius_m = disk.radius_m > 0.0 ? disk.radius_m : 1.0;
  const double climb = velocity_m_s.y();
  const double edgewise = edgewise_speed_m_s(velocity_m_s);
  const AeroLoads flat = aerodynamic_loads(elements, coefficients, velocity_m_s, omega_rad_s,
                                           out.inflow, nullptr, response);
  out.loads = flat;
  if (disk.area_m2 > 0.0) {
    // g = K (m(0) + J g): K from the thrust without the gradient (the change is second order)
    const InflowTarget flat_target = inflow_target(disk, flat.force_N.y(), climb, edgewise);
    const double k = gradient_gain(disk, flat_target);
    Eigen::Vector3d g =
        gradient_solution(k * response->thrust_moment_per_gradient, k * flat.thrust_moment_N_m);
    out.inflow.gradient_m_s = g;
    out.loads.force_N += response->force_per_gradient * g;
    out.loads.torque_N_m += response->torque_per_gradient * g;
    out.loads.thrust_moment_N_m += response->thrust_moment_per_gradient * g;
  }
  out.target = inflow_target(disk, out.loads.force_N.y(), climb, edgewise);
  return out;
}

// 0 at `from`, 1 at `to` (either way round), smooth between and constant beyond
double smoothstep(double from, double to, double x) {
  const double s = std::clamp((x - from) / (to - from), 0.0, 1.0);
  return s * s * (3.0 - 2.0 * s);
}

// the share of the quasi-steady uniform part: 0 while the rotor spins (its tips faster than
// twice the flow through the disk) or tau0 lags, 1 once the tips are no faster than that flow
// and tau0 is far below the body's time scales
double quasi_steady_share(double tau0_s, double tip_speed_m_s, double mass_flow_m_s) {
  const double flow = std::max(mass_flow_m_s, kMinMassFlow_m_s);
  return smoothstep(kLaggingUniformTime_s, kQuasiSteadyUniformTime_s, tau0_s) *
         smoothstep(2.0 * flow, flow, tip_speed_m_s);
}

}  // namespace

WakeLoads wake_loads(const ElementSet& elements, const RotorDisk& disk,
                     const CoefficientTable& coefficients, const Eigen::Vector3d& velocity_m_s,
                     const Eigen::Vector3d& omega_rad_s, double uniform_m_s) {
  GradientResponse response;
  return wake_loads_and_response(elements, disk, coefficients, velocity_m_s, omega_rad_s,
                                 uniform_m_s, &response);
}

FlightWake flight_wake(const ElementSet& elements, const RotorDisk& disk,
                       const CoefficientTable& coefficients, const Eigen::Vector3d& velocity_m_s,
                       const Eigen::Vector3d& omega_rad_s, double uniform_state_m_s) {
  const double u = uniform_state_m_s;
  GradientResponse response;
  const WakeLoads at_state = wake_loads_and_response(elements, disk, coefficients, velocity_m_s,
                                                     omega_rad_s, u, &response);
  FlightWake out;
  out.loads = at_state.loads;
  out.uniform_m_s = u;
  const double tau0 = uniform_time_constant_s(disk, at_state.target);
  const double lagging_rate = (at_state.target.uniform_m_s - u) / tau0;
  const double tip_speed = std::abs(omega_rad_s.y()) * disk.radius_m;
  const double share = quasi_steady_share(tau0, tip_speed, at_state.target.mass_flow_m_s);
  if (share == 0.0) {
    out.uniform_rate_m_s2 = lagging_rate;
    return out;
  }
  // v* = v0_ss(T(v*)) to first order from u: dT/dv0 from the element loop, dv0_ss/dT by a
  // central difference of the (cheap) inflow curve. The slope's factor 1 - dv0_ss/dT dT/dv0 is
  // >= 1 for a rotor whose thrust falls as its inflow grows; kept >= 1 (a plain fixed-point
  // step) for one whose thrust grows with it, where Newton's step could overshoot
  const double climb = velocity_m_s.y();
  const double edgewise = edgewise_speed_m_s(velocity_m_s);
  const double thrust = at_state.loads.force_N.y();
  const double thrust_step_N = 1e-4 * std::abs(thrust) + 1e-9;
  const double dss_per_thrust =
      (inflow_target(disk, thrust + thrust_step_N, climb, edgewise).uniform_m_s -
       inflow_target(disk, thrust - thrust_step_N, climb, edgewise).uniform_m_s) /
      (2.0 * thrust_step_N);
  const double slope = std::max(1.0, 1.0 - dss_per_thrust * response.force_per_uniform.y());
  const double settled = u + (at_state.target.uniform_m_s - u) / slope;
  const double v0 = u + share * (settled - u);
  // the loads at v0 to first order (the gradient as at u: the change is second order)
  out.loads.force_N += response.force_per_uniform * (v0 - u);
  out.loads.torque_N_m += response.torque_per_uniform * (v0 - u);
  out.loads.thrust_moment_N_m += response.thrust_moment_per_uniform * (v0 - u);
  out.uniform_m_s = v0;
  out.uniform_rate_m_s2 =
      (1.0 - share) * lagging_rate + share * (settled - u) / kUniformTrackTime_s;
  return out;
}

BodyInflow equilibrium_inflow(const ElementSet& elements, const RotorDisk& disk,
                              const CoefficientTable& coefficients,
                              const Eigen::Vector3d& velocity_m_s,
                              const Eigen::Vector3d& omega_rad_s) {
  constexpr double kTol_m_s = 1e-10;
  BodyInflow inflow;
  inflow.radius_m = disk.radius_m > 0.0 ? disk.radius_m : 1.0;
  if (!(disk.area_m2 > 0.0)) return inflow;
  // v0_ss(T(v0)) - v0, the gradient in equilibrium at each v0
  const auto excess = [&](double v0) {
    const WakeLoads w = wake_loads(elements, disk, coefficients, velocity_m_s, omega_rad_s, v0);
    inflow = w.inflow;
    return w.target.uniform_m_s - v0;
  };
  // more inflow means less thrust, so the excess falls with v0: bracket the root by doubling
  // steps from still air, then regula falsi with the Illinois halving
  double a = 0.0, fa = excess(a);
  double step = std::max(0.5, std::abs(fa));
  double b = a, fb = fa;
  for (int k = 0; k < 60 && fa * fb > 0.0; ++k, step *= 2.0) {
    a = b;
    fa = fb;
    b = a + std::copysign(step, fa);
    fb = excess(b);
  }
  for (int k = 0; k < 100 && std::abs(b - a) > kTol_m_s && fa * fb < 0.0; ++k) {
    const double c = b - fb * (b - a) / (fb - fa);
    const double fc = excess(c);
    if (fc * fb < 0.0) {
      a = b;
      fa = fb;
    } else {
      fa *= 0.5;  // Illinois: the end kept twice in a row counts half
    }
    b = c;
    fb = fc;
    if (std::abs(fc) < kTol_m_s) break;
  }
  excess(b);  // the gradient at the root
  return inflow;
}

}  // namespace bamboo
