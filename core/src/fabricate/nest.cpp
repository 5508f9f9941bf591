// Nesting pieces onto sheets for the class cutting job (docs/classroom.md "The cutting job").
//
// Bottom-left fill on exact geometry. Pieces go largest first. For a piece, every tried
// rotation (360 / rotations apart) and every candidate corner (the sheet's margin, and the
// right and top edges of each placed piece's box plus the gap) is a start; a start is kept
// when the piece stays inside the margins and at least gap_mm from every placed polygon
// (segment-to-segment distance, and no polygon inside another); a kept start then slides
// down and left in halving steps while it stays valid, which lets tapered wings tuck into
// each other's hollows. The lowest top edge wins (then the leftmost). A piece that fits no
// open sheet opens a new one.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "bamboo/design.h"
#include "bamboo/error.h"
#include "bamboo/units.h"
#include "fabricate/parts.h"

namespace bamboo {

namespace {

constexpr double kSlideStart_mm = 16.0;
constexpr double kSlideEnd_mm = 0.25;

using Box = fab::Extent;  // axis-aligned box of a polygon, mm

double point_segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

bool inside(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) {
      in = !in;
    }
  }
  return in;
}

// true when the two polygons are at least `gap` apart (and neither holds the other)
bool apart(const std::vector<Eigen::Vector2d>& p, const Box& pb,
           const std::vector<Eigen::Vector2d>& q, const Box& qb, double gap) {
  if (pb.x_min >= qb.x_max + gap || qb.x_min >= pb.x_max + gap || pb.y_min >= qb.y_max + gap ||
      qb.y_min >= pb.y_max + gap)
    return true;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    for (std::size_t j = 0; j < q.size(); ++j) {
      const auto& c = q[j];
      const auto& d = q[(j + 1) % q.size()];
      if (segments_cross(a, b, c, d)) return false;
      if (std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d),
                    point_segment_distance(c, a, b), point_segment_distance(d, a, b)}) < gap) {
        return false;
      }
    }
  }
  return !inside(p[0], q) && !inside(q[0], p);
}

struct Shape {
  double rotation_deg;
  std::vector<Eigen::Vector2d> outline;  // rotated, its box's corner at the origin
  double width, height;
  Eigen::Vector2d shift;  // rotated outline + shift = outline here
};

struct Placed {
  std::vector<Eigen::Vector2d> outline;
  Box box;
};

class Sheet {
 public:
  explicit Sheet(const NestSettings& s) : s_(s) {}

  bool fits(const Shape& shape, double x, double y) const {
    if (x < s_.margin_mm - 1e-9 || y < s_.margin_mm - 1e-9 ||
        x + shape.width > s_.sheet_width_mm - s_.margin_mm + 1e-9 ||
        y + shape.height > s_.sheet_height_mm - s_.margin_mm + 1e-9) {
      return false;
    }
    const auto moved = at(shape, x, y);
    const Box b{x, x + shape.width, y, y + shape.height};
    return std::all_of(placed_.begin(), placed_.end(), [&](const Placed& other) {
      return apart(moved, b, other.outline, other.box, s_.gap_mm);
    });
  }

  // the best corner for `shape` here: lowest top edge, then leftmost; false if none
  bool best_spot(const Shape& shape, double& best_x, double& best_y) const {
    std::vector<double> xs{s_.margin_mm}, ys{s_.margin_mm};
    for (const auto& p : placed_) {
      xs.push_back(p.box.x_max + s_.gap_mm);
      ys.push_back(p.box.y_max + s_.gap_mm);
    }
    bool found = false;
    double best_top = std::numeric_limits<double>::infinity();
    for (const double y0 : ys) {
      for (const double x0 : xs) {
        if (!fits(shape, x0, y0)) continue;
        double x = x0, y = y0;
        slide(shape, x, y);
        const double top = y + shape.height;
        if (top < best_top - 1e-9 || (std::abs(top - best_top) <= 1e-9 && x < best_x)) {
          best_top = top;
          best_x = x;
          best_y = y;
          found = true;
        }
      }
    }
    return found;
  }

  void place(const Shape& shape, double x, double y) {
    auto moved = at(shape, x, y);
    placed_.push_back({moved, Box{x, x + shape.width, y, y + shape.height}});
  }

 private:
  static std::vector<Eigen::Vector2d> at(const Shape& shape, double x, double y) {
    std::vector<Eigen::Vector2d> moved = shape.outline;
    for (auto& p : moved) p += Eigen::Vector2d(x, y);
    return moved;
  }

  // down, then left, in halving steps, while the piece stays valid
  void slide(const Shape& shape, double& x, double& y) const {
    for (int round = 0; round < 2; ++round) {
      for (double step = kSlideStart_mm; step >= kSlideEnd_mm; step /= 2) {
        while (fits(shape, x, y - step)) y -= step;
      }
      for (double step = kSlideStart_mm; step >= kSlideEnd_mm; step /= 2) {
        while (fits(shape, x - step, y)) x -= step;
      }
    }
  }

  const NestSettings& s_;
  std::vector<Placed> placed_;
};

std::vector<Shape> shapes_of(const std::vector<Eigen::Vector2d>& outline, int rotations) {
  std::vector<Shape> shapes;
  for (int k = 0; k < rotations; ++k) {
    const double deg = 360.0 * k / rotations;
    const double c = std::cos(deg_to_rad(deg)), s = std::sin(deg_to_rad(deg));
    Shape shape{deg, {}, 0.0, 0.0, Eigen::Vector2d::Zero()};
    for (const auto& p : outline)
      shape.outline.emplace_back(c * p.x() - s * p.y(), s * p.x() + c * p.y());
    const Box b = fab::extent_of(shape.outline);
    for (auto& p : shape.outline) p -= Eigen::Vector2d(b.x_min, b.y_min);
    shape.width = b.x_max - b.x_min;
    shape.height = b.y_max - b.y_min;
    shape.shift = -Eigen::Vector2d(b.x_min, b.y_min);
    shapes.push_back(std::move(shape));
  }
  return shapes;
}

}  // namespace

void validate(const NestSettings& s) {
  auto check = [](const char* field, double value, double min, double max) {
    if (!std::isfinite(value) || value < min || value > max) {
      throw InputError(std::string(field) + ": must be between " + fab::num(min) + " and " +
                       fab::num(max));
    }
  };
  check("sheet_width_mm", s.sheet_width_mm, 50.0, 3000.0);
  check("sheet_height_mm", s.sheet_height_mm, 50.0, 3000.0);
  check("gap_mm", s.gap_mm, 0.5, 50.0);
  check("margin_mm", s.margin_mm, 0.0, 50.0);
  if (s.rotations < 1 || s.rotations > 72) throw InputError("rotations: must be between 1 and 72");
}

NestResult nest_pieces(const std::vector<NestPiece>& pieces, const NestSettings& settings) {
  validate(settings);
  std::vector<std::vector<Shape>> shapes;
  std::vector<double> areas;
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    if (pieces[i].outline_mm.size() < 3)
      throw InputError("pieces[" + std::to_string(i) + "]: fewer than 3 points");
    shapes.push_back(shapes_of(pieces[i].outline_mm, settings.rotations));
    areas.push_back(std::abs(signed_area(pieces[i].outline_mm)));
  }
  std::vector<std::size_t> order(pieces.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return areas[a] > areas[b]; });

  NestResult result;
  result.placements.resize(pieces.size());
  std::vector<Sheet> sheets;
  for (const std::size_t i : order) {
    bool done = false;
    for (std::size_t pass = 0; pass < 2 && !done; ++pass) {
      // first every open sheet; then a fresh one
      if (pass == 1) sheets.emplace_back(settings);
      const std::size_t from = pass == 0 ? 0 : sheets.size() - 1;
      for (std::size_t s = from; s < sheets.size() && !done; ++s) {
        double best_top = std::numeric_limits<double>::infinity(), bx = 0, by = 0;
        const Shape* best = nullptr;
        for (const Shape& shape : shapes[i]) {
          double x = std::numeric_limits<double>::infinity(), y = 0;
          if (!sheets[s].best_spot(shape, x, y)) continue;
          if (y + shape.height < best_top - 1e-9) {
            best_top = y + shape.height;
            best = &shape;
            bx = x;
            by = y;
          }
        }
        if (!best) continue;
        sheets[s].place(*best, bx, by);
        NestPlacement& p = result.placements[i];
        p.piece = i;
        p.sheet = s;
        p.rotation_deg = best->rotation_deg;
        p.offset_mm = best->shift + Eigen::Vector2d(bx, by);
        p.outline_mm = best->outline;
        for (auto& q : p.outline_mm) q += Eigen::Vector2d(bx, by);
        done = true;
      }
    }
    if (!done) {
      const Box b = fab::extent_of(pieces[i].outline_mm);
      throw InputError("pieces[" + std::to_string(i) + "]: a piece of " +
                       fab::num(b.x_max - b.x_min, 1) + " x " + fab::num(b.y_max - b.y_min, 1) +
                       " mm does not fit a " + fab::num(settings.sheet_width_mm, 1) + " x " +
                       fab::num(settings.sheet_height_mm, 1) + " mm sheet inside its margins");
    }
  }
  result.sheet_count = sheets.size();
  const double total = std::accumulate(areas.begin(), areas.end(), 0.0);
  const double sheet_area =
      settings.sheet_width_mm * settings.sheet_height_mm * std::max<std::size_t>(1, sheets.size());
  result.material_use = pieces.empty() ? 0.0 : total / sheet_area;
  return result;
}

}  // namespace bamboo
