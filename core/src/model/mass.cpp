// Mass properties (paper 3, 6.1.2; docs/model.md "Mass").
//
// Every part contributes its mass m, first moment  integral(p dm) and second moment
// S = integral(p p^T dm) about the design origin; then
//   com = integral(p dm) / m,   I_origin = tr(S) 1 - S,   I_com = I_origin - m (|c|^2 1 - c c^T).
// Wing j (a plate of thickness tau, density rho over the outline, scale s, frame O, r, c, n):
//   p = O + s x r + s y c, dm = rho tau s^2 dA, with the exact polygon integrals of
//   1, x, y, x^2, y^2, xy (Green's theorem), plus tau^2/12 across the plate.
// Stick: a solid cylinder of radius R along +Y from 0 to l: integral(y^2) = m l^2/3,
//   integral(x^2) = integral(z^2) = m R^2/4.
#include "bamboo/mass.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace bamboo {
namespace {

struct Moments {
  double mass = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};

// integrals of 1, x, y, x^2, y^2, xy over a simple polygon of either orientation
struct PolygonIntegrals {
  double area = 0.0, x = 0.0, y = 0.0, xx = 0.0, yy = 0.0, xy = 0.0;
};

PolygonIntegrals polygon_integrals(const std::vector<Eigen::Vector2d>& poly) {
  PolygonIntegrals s;
  const std::size_t n = poly.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double x0 = poly[i].x(), y0 = poly[i].y();
    const double x1 = poly[(i + 1) % n].x(), y1 = poly[(i + 1) % n].y();
    const double cross = x0 * y1 - x1 * y0;
    s.area += cross / 2.0;
    s.x += (x0 + x1) * cross / 6.0;
    s.y += (y0 + y1) * cross / 6.0;
    s.xx += (x0 * x0 + x0 * x1 + x1 * x1) * cross / 12.0;
    s.yy += (y0 * y0 + y0 * y1 + y1 * y1) * cross / 12.0;
    s.xy += (x0 * y1 + 2.0 * x0 * y0 + 2.0 * x1 * y1 + x1 * y0) * cross / 24.0;
  }
  if (s.area < 0.0) {  // clockwise outline: same integrals, opposite sign
    s.area = -s.area;
    s.x = -s.x;
    s.y = -s.y;
    s.xx = -s.xx;
    s.yy = -s.yy;
    s.xy = -s.xy;
  }
  return s;
}

Moments wing_moments(const Design& design, const Wing& wing) {
  const WingFrame f = wing_frame(design, wing);
  const PolygonIntegrals p = polygon_integrals(wing.outline_m);
  const double s = wing.scale;
  const double tau = design.board.thickness_m;
  const double areal_density = design.board.density_kg_m3 * tau * s * s;  // per unit local area

  Moments m;
  m.mass = areal_density * p.area;
  // local displacement d = s (x r + y c) from the frame origin O
  const Eigen::Vector3d d_first = s * (p.x * f.radial + p.y * f.chordwise);
  const Eigen::Matrix3d d_second =
      s * s *
      (p.xx * f.radial * f.radial.transpose() + p.yy * f.chordwise * f.chordwise.transpose() +
       p.xy * (f.radial * f.chordwise.transpose() + f.chordwise * f.radial.transpose()));
  m.first = areal_density * (p.area * f.origin + d_first);
  m.second =
      areal_density * (p.area * f.origin * f.origin.transpose() + f.origin * d_first.transpose() +
                       d_first * f.origin.transpose() + d_second) +
      m.mass * tau * tau / 12.0 * f.normal * f.normal.transpose();
  return m;
}

Moments stick_moments(const Stick& stick) {
  const double radius = stick.diameter_m / 2.0;
  const double l = stick.length_m;
  Moments m;
  m.mass = stick.density_kg_m3 * kPi * radius * radius * l;
  m.first = Eigen::Vector3d(0.0, m.mass * l / 2.0, 0.0);
  m.second.diagonal() << m.mass * radius * radius / 4.0, m.mass * l * l / 3.0,
      m.mass * radius * radius / 4.0;
  return m;
}

}  // namespace

MassProperties mass_properties(const Design& design) {
  Moments total = stick_moments(design.stick);
  for (const Wing& wing : design.wings) {
    const Moments w = wing_moments(design, wing);
    total.mass += w.mass;
    total.first += w.first;
    total.second += w.second;
  }

  MassProperties props;
  props.mass_kg = total.mass;
  const Eigen::Vector3d c = total.first / total.mass;
  props.center_of_mass_m = c;
  const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d inertia_origin = total.second.trace() * identity - total.second;
  props.inertia_kg_m2 =
      inertia_origin - total.mass * (c.squaredNorm() * identity - c * c.transpose());
  props.inertia_kg_m2 = 0.5 * (props.inertia_kg_m2 + props.inertia_kg_m2.transpose());
  props.com_to_stick_axis_m = std::hypot(c.x(), c.z());

  // eigenvalues come ascending; the paper orders I_a >= I_b >= I_c
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(props.inertia_kg_m2);
  for (int k = 0; k < 3; ++k) {
    props.principal_moments_kg_m2[k] = solver.eigenvalues()[2 - k];
    Eigen::Vector3d axis = solver.eigenvectors().col(2 - k).normalized();
    // a deterministic sign: the largest component positive
    Eigen::Index largest = 0;
    axis.cwiseAbs().maxCoeff(&largest);
    if (axis[largest] < 0.0) axis = -axis;
    props.principal_axes.col(k) = axis;
  }
  return props;
}

int principal_axis_nearest_stick(const MassProperties& props) {
  int best = 0;
  for (int k = 1; k < 3; ++k) {
    if (std::abs(props.principal_axes(1, k)) > std::abs(props.principal_axes(1, best))) best = k;
  }
  return best;
}

double stick_angle_to_axis_rad(const MassProperties& props, int index) {
  const double cosine = std::min(1.0, std::abs(props.principal_axes(1, index)));
  return std::acos(cosine);
}

}  // namespace bamboo
