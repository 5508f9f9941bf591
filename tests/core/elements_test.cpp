// Annular wing elements: exact polygon-disk clipping and element bookkeeping (paper 4.3).
#include "bamboo/elements.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_designs.h"

namespace bamboo {
namespace {

constexpr double kAreaTol = 1e-12;  // relative; the clipping is exact up to rounding

std::vector<Eigen::Vector2d> square(double a) { return test::rectangle(-a, a, a); }

TEST(ElementsTest, DiskInsideSquareIsTheWholeDisk) {
  const double a = 0.03, r = 0.02;
  const DiskClip c = clip_to_disk(square(a), r);
  EXPECT_NEAR(c.area, kPi * r * r, kAreaTol * kPi * r * r);
  EXPECT_NEAR(c.first_moment.norm(), 0.0, 1e-18);
}

TEST(ElementsTest, SquareInsideDiskIsTheWholeSquare) {
  const double a = 0.03;
  const DiskClip c = clip_to_disk(square(a), 2.0 * a);
  EXPECT_NEAR(c.area, 4 * a * a, kAreaTol * 4 * a * a);
}

// a < R < a sqrt(2): the disk minus four circular segments beyond the sides
TEST(ElementsTest, SquareCutByCircleMatchesSegments) {
  const double a = 0.03, r = 0.035;
  const double segment = r * r * std::acos(a / r) - a * std::sqrt(r * r - a * a);
  const double expected = kPi * r * r - 4 * segment;
  const DiskClip c = clip_to_disk(square(a), r);
  EXPECT_NEAR(c.area, expected, kAreaTol * expected);
  std::vector<Eigen::Vector2d> clockwise = square(a);
  std::reverse(clockwise.begin(), clockwise.end());
  const DiskClip reversed = clip_to_disk(clockwise, r);
  EXPECT_NEAR(reversed.area, expected, kAreaTol * expected);
}

// first moment of a half disk: 2 R^3 / 3 along its axis
TEST(ElementsTest, HalfDiskFirstMoment) {
  const double r = 0.05;
  const DiskClip c = clip_to_disk(test::rectangle(0.0, 1.0, 1.0), r);
  EXPECT_NEAR(c.area, kPi * r * r / 2, kAreaTol * r * r);
  EXPECT_NEAR(c.first_moment.x(), 2 * r * r * r / 3, kAreaTol * r * r * r);
  EXPECT_NEAR(c.first_moment.y(), 0.0, 1e-18);
}

Design free_form() {
  Design d;
  Wing w;  // a non-convex, leaf-like outline that crosses the stick
  w.outline_m = {{-0.002, -0.006}, {0.03, -0.015}, {0.06, -0.004}, {0.085, 0.002},
                 {0.05, 0.004},    {0.04, 0.018},  {0.02, 0.006},  {-0.002, 0.005}};
  w.mounting_angle_rad = deg_to_rad(18.0);
  w.mounting_direction_rad = deg_to_rad(40.0);
  w.scale = 1.2;
  d.wings.push_back(w);
  return d;
}

TEST(ElementsTest, AreasSumToTheWingArea) {
  const Design d = free_form();
  const double wing_area = d.wings[0].scale * d.wings[0].scale * signed_area(d.wings[0].outline_m);
  for (int n : {1, 3, 10, 37}) {
    double sum = 0.0;
    for (const WingElement& e : wing_elements(d, n)) sum += e.area_m2;
    EXPECT_NEAR(sum, wing_area, kAreaTol * wing_area) << n << " elements";
  }
}

TEST(ElementsTest, CentroidsAverageToTheWingCentroid) {
  Design d = test::rotor(1, 0.08, 0.02, 0.0);
  const std::vector<WingElement> elements = wing_elements(d, 10);
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  double area = 0.0;
  for (const WingElement& e : elements) {
    moment += e.area_m2 * e.centroid_m;
    area += e.area_m2;
  }
  const Eigen::Vector3d centroid = moment / area;
  EXPECT_NEAR(centroid.x(), 0.04, 1e-12);
  EXPECT_NEAR(centroid.y(), d.wing_height_m, 1e-12);
  EXPECT_NEAR(centroid.z(), 0.0, 1e-12);
}

// far from the axis an annulus of a straight rectangular blade is nearly a rectangle:
// mean chord = blade chord, centre of pressure a quarter chord ahead of mid-chord
TEST(ElementsTest, RectangularBladeElementsHaveItsChord) {
  const double chord = 0.02;
  Design d = test::rotor(1, 0.10, chord, 0.0);
  const std::vector<WingElement> elements = wing_elements(d, 10);
  ASSERT_EQ(elements.size(), 10u);
  const WingElement& e = elements[5];                       // about 50-60 mm out
  const double tip_corner_m = std::hypot(0.10, chord / 2);  // the farthest vertex
  EXPECT_NEAR(e.chord_m, chord, 0.01 * chord);
  EXPECT_NEAR(e.r_outer_m - e.r_inner_m, tip_corner_m / 10, 1e-12);
  // Phi = 0: the leading direction is -Z; cp_forward sits chord/4 towards it
  EXPECT_NEAR(e.leading.z(), -1.0, 1e-3);
  EXPECT_NEAR((e.cp_forward_m - e.centroid_m).dot(e.leading), chord / 4, 0.01 * chord);
  EXPECT_NEAR((e.cp_backward_m - e.centroid_m).dot(e.leading), -chord / 4, 0.01 * chord);
  EXPECT_NEAR(e.normal.y(), 1.0, 1e-12);
}

TEST(ElementsTest, MountingAngleTiltsTheNormalBack) {
  const double theta = deg_to_rad(20.0);
  const Design d = test::rotor(1, 0.08, 0.02, theta);
  const WingElement e = wing_elements(d, 4).back();
  // n = cos(Theta) Y - sin(Theta) t with t = -Z at Phi = 0
  EXPECT_NEAR(e.normal.y(), std::cos(theta), 1e-12);
  EXPECT_NEAR(e.normal.z(), std::sin(theta), 1e-12);
}

}  // namespace
}  // namespace bamboo
