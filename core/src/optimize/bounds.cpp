// Bounds that keep an optimised design buildable (paper 3 "Bamboo-Copter Fabrication", 6).
//
// A candidate is buildable when
//  - every scale s^j, mounting angle Theta^j, mounting direction Phi^j (a change of at most
//    a set angle) and the stick length l lie in their ranges, each range widened to include
//    the user's own value;
//  - the wing height h leaves a margin to both stick ends (the joint must fit on the stick);
//  - no two wings cross outside the joint's hub: all wings share h, so two planar wings
//    overlap exactly when an edge of one pierces the other (the planes meet in a line, and
//    overlapping intervals on it have an end inside the other wing). Piercings within
//    joint_radius of the stick axis are inside the printed joint and allowed;
//  - no wing crosses more than it did in the user's design (a design the user built with
//    touching wings stays allowed, it only must not get worse).
#include <algorithm>
#include <cmath>

#include "bamboo/optimize.h"

namespace bamboo {
namespace {

struct WingPolygon {
  WingFrame frame;
  std::vector<Eigen::Vector3d> points;  // outline in the design frame
  std::vector<Eigen::Vector2d> local;   // outline in wing-local metres, scale applied
};

WingPolygon wing_polygon(const Design& design, const Wing& wing) {
  WingPolygon p;
  p.frame = wing_frame(design, wing);
  for (const Eigen::Vector2d& q : wing.outline_m) {
    p.points.push_back(wing_point(p.frame, wing, q));
    p.local.push_back(wing.scale * q);
  }
  return p;
}

bool inside_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& q) {
  // even-odd ray cast along +x
  bool inside = false;
  for (std::size_t i = 0, k = poly.size() - 1; i < poly.size(); k = i++) {
    if ((poly[i].y() > q.y()) != (poly[k].y() > q.y())) {
      const double x = poly[k].x() + (q.y() - poly[k].y()) * (poly[i].x() - poly[k].x()) /
                                         (poly[i].y() - poly[k].y());
      if (x > q.x()) inside = !inside;
    }
  }
  return inside;
}

// edges of `a` that pierce wing `b` outside the hub radius
int piercings(const WingPolygon& a, const WingPolygon& b, double hub_radius_m) {
  int count = 0;
  const Eigen::Vector3d& n = b.frame.normal;
  const std::size_t m = a.points.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector3d& p0 = a.points[i];
    const Eigen::Vector3d& p1 = a.points[(i + 1) % m];
    const double d0 = (p0 - b.frame.origin).dot(n);
    const double d1 = (p1 - b.frame.origin).dot(n);
    if ((d0 > 0) == (d1 > 0) || d0 == d1) continue;
    const Eigen::Vector3d hit = p0 + d0 / (d0 - d1) * (p1 - p0);
    if (std::hypot(hit.x(), hit.z()) <= hub_radius_m) continue;
    const Eigen::Vector3d rel = hit - b.frame.origin;
    const Eigen::Vector2d local(rel.dot(b.frame.radial), rel.dot(b.frame.chordwise));
    if (inside_polygon(b.local, local)) ++count;
  }
  return count;
}

int crossings(const Design& design, double hub_radius_m) {
  std::vector<WingPolygon> wings;
  for (const Wing& w : design.wings) wings.push_back(wing_polygon(design, w));
  int count = 0;
  for (std::size_t j = 0; j < wings.size(); ++j) {
    for (std::size_t k = j + 1; k < wings.size(); ++k) {
      count +=
          piercings(wings[j], wings[k], hub_radius_m) + piercings(wings[k], wings[j], hub_radius_m);
    }
  }
  return count;
}

bool in_range(double x, double lo, double hi, double original) {
  return x >= std::min(lo, original) && x <= std::max(hi, original);
}

}  // namespace

bool within_bounds(const Design& design, const Design& original, const OptimizeBounds& bounds) {
  if (design.wings.size() != original.wings.size()) return false;
  for (std::size_t j = 0; j < design.wings.size(); ++j) {
    const Wing& w = design.wings[j];
    const Wing& o = original.wings[j];
    if (!in_range(w.scale, bounds.scale_min, bounds.scale_max, o.scale)) return false;
    if (!in_range(w.mounting_angle_rad, bounds.mounting_angle_min_rad,
                  bounds.mounting_angle_max_rad, o.mounting_angle_rad)) {
      return false;
    }
    if (!(std::abs(w.mounting_direction_rad - o.mounting_direction_rad) <=
          bounds.mounting_direction_change_max_rad)) {
      return false;
    }
  }

  // l: relative to the user's stick and absolute
  const double l = design.stick.length_m;
  const double l0 = original.stick.length_m;
  if (!in_range(l, std::max(bounds.stick_ratio_min * l0, bounds.stick_length_min_m),
                std::min(bounds.stick_ratio_max * l0, bounds.stick_length_max_m), l0)) {
    return false;
  }

  // h: the joint must fit on the stick
  const double h = design.wing_height_m;
  const double h0 = original.wing_height_m;
  if (h < std::min(bounds.wing_end_margin_m, h0)) return false;
  if (l - h < std::min(bounds.wing_end_margin_m, l0 - h0)) return false;

  return crossings(design, bounds.joint_radius_m) <= crossings(original, bounds.joint_radius_m);
}

}  // namespace bamboo
