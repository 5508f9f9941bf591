// Annular wing elements (paper 4.3).
//
// A wing of scaled outline P (wing-local, metres) is cut by circles of radius
// rho_k = k rho_max / N about the stick axis (the wing-local origin), rho_max the farthest
// vertex. Element k is P intersected with the annulus rho_{k-1} <= |p| < rho_k; its area and
// centroid are exact:  A_k = A(P n D(rho_k)) - A(P n D(rho_{k-1})), likewise the first moments.
// P n D(R) is summed edge by edge (Green's theorem): the triangle (0, a, b) clipped to the
// disk is a straight triangle where the edge is inside and a circular sector where outside:
//   triangle: area = (a x b)/2,       first moment = area (a + b)/3
//   sector:   area = R^2 dtheta/2,    first moment = R^3/3 (sin t2 - sin t1, cos t1 - cos t2)
// The chord is the mean chord A_k / (rho_k - rho_{k-1}); the centre of pressure sits a
// quarter chord ahead of the centroid along the circle's tangent (paper 4.1, [AJ10]), towards
// whichever edge leads: cp_forward for spin about +Y, cp_backward for the opposite flow.
#include "bamboo/elements.h"

#include <algorithm>
#include <cmath>

namespace bamboo {
namespace {

using Vec2 = Eigen::Vector2d;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

void add_triangle(const Vec2& a, const Vec2& b, DiskClip& clip) {
  const double area = 0.5 * cross(a, b);
  clip.area += area;
  clip.first_moment += area * (a + b) / 3.0;
}

void add_sector(const Vec2& a, const Vec2& b, double radius, DiskClip& clip) {
  const double t1 = std::atan2(a.y(), a.x());
  const double dt = std::atan2(cross(a, b), a.dot(b));
  const double t2 = t1 + dt;
  clip.area += 0.5 * radius * radius * dt;
  clip.first_moment += radius * radius * radius / 3.0 *
                       Vec2(std::sin(t2) - std::sin(t1), std::cos(t1) - std::cos(t2));
}

// the signed piece of triangle (0, a, b) inside the disk
void clip_edge(const Vec2& a, const Vec2& b, double radius, DiskClip& clip) {
  const Vec2 d = b - a;
  const double r2 = radius * radius;
  const double qa = d.squaredNorm();
  if (qa == 0.0) return;
  // |a + t d|^2 = r^2  ->  qa t^2 + 2 qb t + qc = 0
  const double qb = a.dot(d);
  const double qc = a.squaredNorm() - r2;
  const double disc = qb * qb - qa * qc;
  if (disc <= 0.0) {  // the line misses the circle: the whole edge is outside
    add_sector(a, b, radius, clip);
    return;
  }
  const double root = std::sqrt(disc);
  const double t_in = std::clamp((-qb - root) / qa, 0.0, 1.0);
  const double t_out = std::clamp((-qb + root) / qa, 0.0, 1.0);
  const Vec2 p = a + t_in * d;
  const Vec2 q = a + t_out * d;
  if (t_in > 0.0) add_sector(a, p, radius, clip);
  if (t_out > t_in) add_triangle(p, q, clip);
  if (t_out < 1.0) add_sector(q, b, radius, clip);
}

}  // namespace

DiskClip clip_to_disk(const std::vector<Eigen::Vector2d>& polygon, double radius) {
  DiskClip clip;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) clip_edge(polygon[i], polygon[(i + 1) % n], radius, clip);
  if (signed_area(polygon) < 0.0) {  // clockwise outline
    clip.area = -clip.area;
    clip.first_moment = -clip.first_moment;
  }
  return clip;
}

std::vector<WingElement> wing_elements(const Design& design, int per_wing) {
  per_wing = std::max(1, per_wing);
  std::vector<WingElement> elements;
  for (std::size_t j = 0; j < design.wings.size(); ++j) {
    const Wing& wing = design.wings[j];
    const WingFrame frame = wing_frame(design, wing);
    std::vector<Vec2> scaled;
    scaled.reserve(wing.outline_m.size());
    double rho_max = 0.0;
    for (const Vec2& p : wing.outline_m) {
      scaled.push_back(wing.scale * p);
      rho_max = std::max(rho_max, scaled.back().norm());
    }
    if (rho_max <= 0.0) continue;

    // a point of the scaled wing-local plane in the design frame
    const auto place = [&](const Vec2& p) -> Eigen::Vector3d {
      return frame.origin + p.x() * frame.radial + p.y() * frame.chordwise;
    };
    const double width = rho_max / per_wing;
    DiskClip inner;  // the disk of radius 0
    for (int k = 1; k <= per_wing; ++k) {
      const DiskClip outer = k == per_wing ? clip_to_disk(scaled, rho_max * (1.0 + 1e-12))
                                           : clip_to_disk(scaled, k * width);
      const double area = outer.area - inner.area;
      const Vec2 moment = outer.first_moment - inner.first_moment;
      inner = outer;
      if (area <= 1e-14) continue;  // no wing in this annulus

      WingElement e;
      e.wing = static_cast<int>(j);
      e.r_inner_m = (k - 1) * width;
      e.r_outer_m = k * width;
      e.area_m2 = area;
      e.chord_m = area / width;
      const Vec2 centroid = moment / area;
      const double rho = centroid.norm();
      // tangent of the circle through the centroid, pointing the way +Y spin moves it
      const Vec2 tangent = rho > 0.0 ? Vec2(-centroid.y(), centroid.x()) / rho : Vec2(0.0, 1.0);
      e.centroid_m = place(centroid);
      e.cp_forward_m = place(centroid + 0.25 * e.chord_m * tangent);
      e.cp_backward_m = place(centroid - 0.25 * e.chord_m * tangent);
      e.leading = (tangent.x() * frame.radial + tangent.y() * frame.chordwise).normalized();
      e.normal = frame.normal;
      elements.push_back(e);
    }
  }
  return elements;
}

}  // namespace bamboo
