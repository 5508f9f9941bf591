// The flight's time derivative and one RK4 step (equations in model/flight_dynamics.h).
#include "model/flight_dynamics.h"

#include <algorithm>
#include <cmath>

namespace bamboo::flight_detail {

Offset scaled(const Offset& k, double f) {
  return Offset{f * k.dx, f * k.dv, f * k.theta, f * k.dL, f * k.du};
}

Eigen::Quaterniond rotation_exp(const Eigen::Vector3d& theta) {
  const double angle = theta.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, theta / angle));
}

Eigen::Vector3d dexp_inverse(const Eigen::Vector3d& theta, const Eigen::Vector3d& omega) {
  const Eigen::Vector3d t_w = theta.cross(omega);
  return omega - 0.5 * t_w + theta.cross(t_w) / 12.0;
}

Offset Dynamics::rate(const State& base, const Offset& o) const {
  const Eigen::Quaterniond q = rotation_exp(o.theta) * base.q;
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Vector3d v = base.v + o.dv;
  const Eigen::Vector3d L = base.L + o.dL;
  const Eigen::Vector3d v_body = R.transpose() * v;
  const Eigen::Vector3d omega_body = model_.inertia_inverse_kg_m2 * (R.transpose() * L);
  Offset r;
  r.dx = v;
  if (settings_.aerodynamics && settings_.inflow) {
    // the wake's gradient in equilibrium; its uniform part lags what the thrust asks, or is in
    // equilibrium with it once its lag is far shorter than the body's time scales
    const FlightWake wake =
        flight_wake(model_.elements, model_.disk, table_, v_body, omega_body, base.u + o.du);
    r.dv = R * wake.loads.force_N / model_.mass.mass_kg;
    r.dL = R * wake.loads.torque_N_m;
    r.du = wake.uniform_rate_m_s2;
  } else if (settings_.aerodynamics) {
    const AeroLoads loads = aerodynamic_loads(model_.elements, table_, v_body, omega_body);
    r.dv = R * loads.force_N / model_.mass.mass_kg;
    r.dL = R * loads.torque_N_m;
  }
  if (settings_.gravity) r.dv.y() -= kGravity_m_s2;
  r.theta = dexp_inverse(o.theta, R * omega_body);
  return r;
}

State Dynamics::step(const State& s, const Offset& k1, double h, Offset* k4_out,
                     Eigen::Vector3d* theta) const {
  const Offset k2 = rate(s, scaled(k1, h / 2));
  const Offset k3 = rate(s, scaled(k2, h / 2));
  const Offset k4 = rate(s, scaled(k3, h));
  const auto combine = [&](const auto& a, const auto& b, const auto& c, const auto& d) {
    return h / 6 * (a + 2 * b + 2 * c + d);
  };
  State next;
  next.x = s.x + combine(k1.dx, k2.dx, k3.dx, k4.dx);
  next.v = s.v + combine(k1.dv, k2.dv, k3.dv, k4.dv);
  next.L = s.L + combine(k1.dL, k2.dL, k3.dL, k4.dL);
  next.u = s.u + combine(k1.du, k2.du, k3.du, k4.du);
  *theta = combine(k1.theta, k2.theta, k3.theta, k4.theta);
  next.q = (rotation_exp(*theta) * s.q).normalized();
  *k4_out = k4;
  return next;
}

double local_error(const Offset& k4, const Offset& k5, const Eigen::Vector3d& k5_theta, double h,
                   double momentum_scale) {
  const double e =
      std::max({(k4.dx - k5.dx).norm(), (k4.dv - k5.dv).norm(), (k4.theta - k5_theta).norm(),
                (k4.dL - k5.dL).norm() / momentum_scale, std::abs(k4.du - k5.du)});
  return h / 6 * e;
}

State StepSpan::at(double t) const {
  const double u = std::clamp((t - t0) / h, 0.0, 1.0);
  State s;
  s.x = hermite(start->x, k1->dx, end->x, k5->dx, h, u);
  s.v = hermite(start->v, k1->dv, end->v, k5->dv, h, u);
  s.L = hermite(start->L, k1->dL, end->L, k5->dL, h, u);
  s.u = hermite(start->u, k1->du, end->u, k5->du, h, u);
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
  s.q = (rotation_exp(hermite(zero, k1->theta, theta, k5_theta, h, u)) * start->q).normalized();
  return s;
}

double StepSpan::peak_height_m() const {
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

}  // namespace bamboo::flight_detail
