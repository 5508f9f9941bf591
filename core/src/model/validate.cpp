// Geometric checks of a design (paper 3 "Wing Generation", 4.2; docs/formats.md), shared by the
// file reader and by code that builds designs (the optimiser). Messages name the file's
// fields (millimetres, degrees) because that is what a user sees and edits.
#include <algorithm>
#include <cmath>
#include <string>

#include "bamboo/design.h"
#include "bamboo/error.h"
#include "model/polygon_crossing.h"

namespace bamboo {
namespace {

constexpr int kMessageDigits = 6;  // lengths and angles as the user drew them

// finite and > 0; `value` is already in the file's unit
void check_positive(const std::string& path, double value) {
  if (!std::isfinite(value)) throw InputError(path + ": not a finite number");
  if (value <= 0.0)
    throw InputError(path + ": must be positive, got " + format_number(value, kMessageDigits));
}

std::string edge_name(std::size_t i, std::size_t n) {
  return "edge from point " + std::to_string(i) + " to " + std::to_string((i + 1) % n);
}

void check_simple(const std::vector<Eigen::Vector2d>& p, const std::string& path) {
  if (const auto crossing = first_crossing(p)) {
    throw InputError(path + ": self-intersecting: " + edge_name(crossing->first, p.size()) +
                     " meets " + edge_name(crossing->second, p.size()));
  }
}

bool contains_origin(const std::vector<Eigen::Vector2d>& p) {
  // even-odd ray cast along +x
  bool inside = false;
  for (std::size_t i = 0, k = p.size() - 1; i < p.size(); k = i++) {
    if ((p[i].y() > 0) != (p[k].y() > 0)) {
      const double x = p[k].x() + (0 - p[k].y()) * (p[i].x() - p[k].x()) / (p[i].y() - p[k].y());
      if (x > 0) inside = !inside;
    }
  }
  return inside;
}

double distance_to_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp(-a.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab).norm();
}

// the wing reaches the stick: some edge touches or crosses the stick's circle (paper 3,
// "Wing Generation": the drawn stroke is closed through the stick)
void check_reaches_stick(const Wing& wing, double stick_radius_m, const std::string& path) {
  const double radius = stick_radius_m / wing.scale;  // in the outline's unscaled coordinates
  const double slack = 1e-9 * radius;
  const std::size_t n = wing.outline_m.size();
  double nearest = HUGE_VAL, farthest = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = wing.outline_m[i];
    const Eigen::Vector2d& b = wing.outline_m[(i + 1) % n];
    const double near_m = distance_to_segment(a, b);
    const double far_m = std::max(a.norm(), b.norm());
    if (near_m <= radius + slack && far_m >= radius - slack) return;
    nearest = std::min(nearest, near_m);
    farthest = std::max(farthest, far_m);
  }
  const std::string radius_text = format_number(stick_radius_m * 1000.0, kMessageDigits) + " mm";
  if (farthest < radius) {
    throw InputError(path + ": lies inside the stick (radius " + radius_text + ")");
  }
  if (contains_origin(wing.outline_m)) {
    throw InputError(path +
                     ": surrounds the stick without meeting it; the outline must reach "
                     "the stick's surface (radius " +
                     radius_text + ")");
  }
  throw InputError(path + ": does not reach the stick: nearest point is " +
                   format_number(nearest * wing.scale * 1000.0, kMessageDigits) +
                   " mm from the stick axis, stick radius " + radius_text);
}

void check_outline(const Wing& wing, double stick_radius_m, const std::string& path) {
  const auto& p = wing.outline_m;
  if (p.size() < 3) {
    throw InputError(path + ": needs at least 3 points, got " + std::to_string(p.size()));
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!p[i].allFinite())
      throw InputError(path + "[" + std::to_string(i) + "]: not a finite number");
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == p[(i + 1) % p.size()]) {
      throw InputError(path + ": points " + std::to_string(i) + " and " +
                       std::to_string((i + 1) % p.size()) + " coincide");
    }
  }
  check_simple(p, path);
  // a simple polygon has positive area; this catches what rounding let through
  Eigen::Vector2d lo = p[0], hi = p[0];
  for (const auto& q : p) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  if (std::abs(signed_area(p)) <= 1e-12 * (hi - lo).squaredNorm()) {
    throw InputError(path + ": has zero area");
  }
  check_reaches_stick(wing, stick_radius_m, path);
}

}  // namespace

void validate_design(const Design& design) {
  check_positive("stick.length_mm", design.stick.length_m * 1000.0);
  check_positive("stick.diameter_mm", design.stick.diameter_m * 1000.0);
  check_positive("stick.density_kg_m3", design.stick.density_kg_m3);
  check_positive("board.thickness_mm", design.board.thickness_m * 1000.0);
  check_positive("board.density_kg_m3", design.board.density_kg_m3);

  // h, paper 4.2: the wings sit on the stick
  const double h_mm = design.wing_height_m * 1000.0;
  if (!std::isfinite(h_mm)) throw InputError("wing_height_mm: not a finite number");
  if (h_mm <= 0.0 || design.wing_height_m > design.stick.length_m) {
    throw InputError("wing_height_mm: must be on the stick, above 0 and at most stick.length_mm " +
                     format_number(design.stick.length_m * 1000.0, kMessageDigits) + ", got " +
                     format_number(h_mm, kMessageDigits));
  }

  for (std::size_t j = 0; j < design.wings.size(); ++j) {
    const Wing& wing = design.wings[j];
    const std::string path = "wings[" + std::to_string(j) + "]";
    check_positive(path + ".scale", wing.scale);
    if (!std::isfinite(wing.mounting_direction_rad)) {
      throw InputError(path + ".mounting_direction_deg: not a finite number");
    }
    // Theta^j: a wing at +-90 degrees would stand edge-on to the spin
    const double theta_deg = rad_to_deg(wing.mounting_angle_rad);
    if (!std::isfinite(theta_deg))
      throw InputError(path + ".mounting_angle_deg: not a finite number");
    if (std::abs(theta_deg) >= 90.0) {
      throw InputError(path + ".mounting_angle_deg: must be between -90 and 90, got " +
                       format_number(theta_deg, kMessageDigits));
    }
    check_outline(wing, 0.5 * design.stick.diameter_m, path + ".outline_mm");
  }
}

}  // namespace bamboo
