// A sort-and-sweep along x: an edge is compared only with the edges whose x-ranges overlap its
// own. An outline drawn by hand crosses any vertical line a few times, so a 1000-point wing
// costs a few thousand exact tests instead of the half million of every pair (the app checks
// each edit of a design; a 16 x 1000-point design took most of a second per edit that way).
#include "model/polygon_crossing.h"

#include <algorithm>
#include <numeric>

namespace bamboo {
namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// sign of the turn a -> b -> c: > 0 left, < 0 right, 0 collinear
double orient(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return cross(b - a, c - a);
}

// p lies in the bounding box of segment ab (used once p is known to be collinear with it)
bool within_box(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// closed segments ab and cd share at least one point
bool segments_touch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b);
  const double d3 = orient(a, b, c), d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return true;
  }
  return (d1 == 0 && within_box(c, d, a)) || (d2 == 0 && within_box(c, d, b)) ||
         (d3 == 0 && within_box(a, b, c)) || (d4 == 0 && within_box(a, b, d));
}

// edges prev -> shared and shared -> next fold back onto each other
bool folds_back(const Eigen::Vector2d& prev, const Eigen::Vector2d& shared,
                const Eigen::Vector2d& next) {
  return orient(prev, shared, next) == 0 && (prev - shared).dot(next - shared) > 0;
}

// edges i < j meet where they should not: neighbours only by folding back onto each other
bool edges_meet(const std::vector<Eigen::Vector2d>& p, std::size_t i, std::size_t j) {
  const std::size_t n = p.size();
  const Eigen::Vector2d& a = p[i];
  const Eigen::Vector2d& b = p[(i + 1) % n];
  const Eigen::Vector2d& c = p[j];
  const Eigen::Vector2d& d = p[(j + 1) % n];
  if (j == i + 1) return folds_back(a, b, d);
  if (i == 0 && j == n - 1) return folds_back(c, a, b);
  const bool boxes_apart = (c.cwiseMax(d).array() < a.cwiseMin(b).array()).any() ||
                           (c.cwiseMin(d).array() > a.cwiseMax(b).array()).any();
  return !boxes_apart && segments_touch(a, b, c, d);
}

}  // namespace

std::optional<std::pair<std::size_t, std::size_t>> first_crossing(
    const std::vector<Eigen::Vector2d>& p) {
  const std::size_t n = p.size();
  const auto left_x = [&](std::size_t e) { return std::min(p[e].x(), p[(e + 1) % n].x()); };
  const auto right_x = [&](std::size_t e) { return std::max(p[e].x(), p[(e + 1) % n].x()); };
  std::vector<std::size_t> by_left(n);
  std::iota(by_left.begin(), by_left.end(), std::size_t{0});
  std::sort(by_left.begin(), by_left.end(),
            [&](std::size_t a, std::size_t b) { return left_x(a) < left_x(b); });

  std::optional<std::pair<std::size_t, std::size_t>> first;
  std::vector<std::size_t> active;  // edges whose x-range reaches the sweep line
  for (const std::size_t e : by_left) {
    const double x = left_x(e);
    active.erase(
        std::remove_if(active.begin(), active.end(), [&](std::size_t a) { return right_x(a) < x; }),
        active.end());
    for (const std::size_t a : active) {
      const std::pair<std::size_t, std::size_t> pair{std::min(a, e), std::max(a, e)};
      if ((!first || pair < *first) && edges_meet(p, pair.first, pair.second)) first = pair;
    }
    active.push_back(e);
  }
  return first;
}

}  // namespace bamboo
