// The sweep that finds an outline's first self-crossing (core/src/model/polygon_crossing.cpp),
// against an independent test of every pair in exact integer arithmetic.
#include "model/polygon_crossing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace bamboo {
namespace {

using Point = Eigen::Vector2d;
using Pair = std::pair<std::size_t, std::size_t>;

long long orientation(const Point& a, const Point& b, const Point& c) {
  // integer coordinates well below 2^26: the products are exact in long long
  const auto ax = std::llround(a.x()), ay = std::llround(a.y());
  return (std::llround(b.x()) - ax) * (std::llround(c.y()) - ay) -
         (std::llround(b.y()) - ay) * (std::llround(c.x()) - ax);
}

bool on_segment(const Point& a, const Point& b, const Point& p) {
  return orientation(a, b, p) == 0 && std::min(a.x(), b.x()) <= p.x() &&
         p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

int sign(long long v) { return (v > 0) - (v < 0); }

bool closed_segments_meet(const Point& a, const Point& b, const Point& c, const Point& d) {
  const int s1 = sign(orientation(a, b, c)), s2 = sign(orientation(a, b, d));
  const int s3 = sign(orientation(c, d, a)), s4 = sign(orientation(c, d, b));
  if (s1 * s2 < 0 && s3 * s4 < 0) return true;
  return on_segment(a, b, c) || on_segment(a, b, d) || on_segment(c, d, a) || on_segment(c, d, b);
}

// every pair, in edge order; neighbours may share their common point only
std::optional<Pair> first_crossing_by_every_pair(const std::vector<Point>& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      const Point &a = p[i], &b = p[(i + 1) % n], &c = p[j], &d = p[(j + 1) % n];
      bool meet;
      if (j == i + 1) {  // a-b-d: overlap beyond b means d lies back along b->a, or a along b->d
        meet = on_segment(b, a, d) || on_segment(b, d, a);
      } else if (i == 0 && j == n - 1) {  // c-a-b around point 0
        meet = on_segment(a, c, b) || on_segment(a, b, c);
      } else {
        meet = closed_segments_meet(a, b, c, d);
      }
      if (meet) return Pair{i, j};
    }
  }
  return std::nullopt;
}

// random outlines on a small integer grid, so touching, collinear and folded edges are common
std::vector<Point> random_outline(std::mt19937& rng, std::size_t n, int grid) {
  std::uniform_int_distribution<int> coordinate(0, grid);
  std::vector<Point> p(n);
  bool neighbours_differ = false;
  while (!neighbours_differ) {  // the reader refuses equal neighbours before this check
    for (auto& q : p) q = Point(coordinate(rng), coordinate(rng));
    neighbours_differ = true;
    for (std::size_t i = 0; i < n; ++i) neighbours_differ &= p[i] != p[(i + 1) % n];
  }
  return p;
}

TEST(PolygonCrossingTest, FindsTheSameFirstCrossingAsEveryPairOnRandomOutlines) {
  std::mt19937 rng(12345);
  int simple = 0, crossed = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const std::size_t n = 3 + trial % 12;
    const auto outline = random_outline(rng, n, trial % 2 ? 4 : 50);
    const auto expected = first_crossing_by_every_pair(outline);
    ASSERT_EQ(first_crossing(outline), expected) << "trial " << trial << ", " << n << " points";
    (expected ? crossed : simple)++;
  }
  // both kinds were tried often enough for the comparison to mean something
  EXPECT_GT(simple, 200);
  EXPECT_GT(crossed, 200);
}

// a star-shaped outline (angles increasing, radius varying) is simple however many points
std::vector<Point> star(std::size_t n) {
  std::vector<Point> p;
  for (std::size_t k = 0; k < n; ++k) {
    const double angle = 2.0 * M_PI * k / n;
    const double radius = 10000.0 + 3000.0 * std::sin(7.0 * angle) + 50.0 * (k % 3);
    p.emplace_back(std::round(radius * std::cos(angle)), std::round(radius * std::sin(angle)));
  }
  return p;
}

TEST(PolygonCrossingTest, ALargeSimpleOutlineHasNoCrossingAndOneSwapIsFound) {
  auto outline = star(3000);
  EXPECT_EQ(first_crossing(outline), std::nullopt);
  std::swap(outline[1000], outline[1001]);  // edges 999 and 1001 now cross
  EXPECT_EQ(first_crossing(outline), first_crossing_by_every_pair(outline));
  EXPECT_EQ(first_crossing(outline), (Pair{999, 1001}));
}

}  // namespace
}  // namespace bamboo
