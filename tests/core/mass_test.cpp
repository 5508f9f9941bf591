// Mass properties against textbook formulas (thin rectangular plate, solid cylinder).
#include "bamboo/mass.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "test_designs.h"

namespace bamboo {
namespace {

constexpr double kRelTol = 1e-12;  // relative; exact integrals, only rounding differs

Design stick_only() {
  Design d;
  d.stick.length_m = 0.2;
  d.stick.diameter_m = 0.004;
  d.stick.density_kg_m3 = 600.0;
  return d;
}

TEST(MassTest, SolidCylinderMatchesTextbook) {
  const Design d = stick_only();
  const MassProperties p = mass_properties(d);
  const double r = 0.002, l = 0.2;
  const double m = 600.0 * kPi * r * r * l;
  EXPECT_NEAR(p.mass_kg, m, kRelTol * m);
  EXPECT_NEAR(p.center_of_mass_m.y(), l / 2, kRelTol * l);
  const double axial = m * r * r / 2.0;
  const double transverse = m * (3.0 * r * r + l * l) / 12.0;
  EXPECT_NEAR(p.inertia_kg_m2(1, 1), axial, kRelTol * axial);
  EXPECT_NEAR(p.inertia_kg_m2(0, 0), transverse, kRelTol * transverse);
  EXPECT_NEAR(p.inertia_kg_m2(2, 2), transverse, kRelTol * transverse);
  EXPECT_NEAR(p.principal_moments_kg_m2[2], axial, kRelTol * axial);
  EXPECT_EQ(principal_axis_nearest_stick(p), 2);  // a bare stick spins about its smallest axis
  EXPECT_NEAR(p.com_to_stick_axis_m, 0.0, 1e-15);
}

// A flat rectangular plate a x b of mass m about its centre: I = m/12 (a^2 + b^2) about the
// normal, m/12 b^2 and m/12 a^2 about the in-plane axes; a massless stick isolates it.
TEST(MassTest, RectangularPlateMatchesTextbook) {
  Design d = stick_only();
  d.stick.density_kg_m3 = 1e-30;
  d.board.thickness_m = 1e-6;       // thin: the tau^2/12 term is negligible at this tolerance
  const double a = 0.08, b = 0.02;  // radial length, chord
  Wing w;
  w.outline_m = test::rectangle(0.01, 0.01 + a, b / 2);
  w.mounting_angle_rad = 0.0;
  d.wings.push_back(w);
  const MassProperties p = mass_properties(d);
  const double m = d.board.density_kg_m3 * d.board.thickness_m * a * b;
  EXPECT_NEAR(p.mass_kg, m, 1e-9 * m);
  EXPECT_NEAR(p.center_of_mass_m.x(), 0.01 + a / 2, 1e-9);
  EXPECT_NEAR(p.center_of_mass_m.y(), d.wing_height_m, 1e-9);
  // Phi = 0: radial is +X, chordwise is -Z, normal is +Y
  EXPECT_NEAR(p.inertia_kg_m2(1, 1), m * (a * a + b * b) / 12, 1e-9 * m * a * a);
  EXPECT_NEAR(p.inertia_kg_m2(0, 0), m * b * b / 12, 1e-9 * m * a * a);
  EXPECT_NEAR(p.inertia_kg_m2(2, 2), m * a * a / 12, 1e-9 * m * a * a);
  EXPECT_NEAR(p.com_to_stick_axis_m, 0.01 + a / 2, 1e-9);
}

TEST(MassTest, ClockwiseOutlineGivesTheSameMass) {
  Design d = test::rotor(2);
  const MassProperties ccw = mass_properties(d);
  for (Wing& w : d.wings) std::reverse(w.outline_m.begin(), w.outline_m.end());
  const MassProperties cw = mass_properties(d);
  EXPECT_NEAR(cw.mass_kg, ccw.mass_kg, kRelTol * ccw.mass_kg);
  EXPECT_LT((cw.inertia_kg_m2 - ccw.inertia_kg_m2).norm(), kRelTol * ccw.inertia_kg_m2.norm());
}

// Two opposite blades balance on the axis; rotating the whole copter about the stick keeps
// the moments and turns the tensor.
TEST(MassTest, SymmetricRotorIsBalancedAndRotationInvariant) {
  Design d = test::rotor(3);
  const MassProperties a = mass_properties(d);
  EXPECT_LT(a.com_to_stick_axis_m, 1e-15 + 1e-12 * 0.08);
  const double turn = 0.7;
  for (Wing& w : d.wings) w.mounting_direction_rad += turn;
  const MassProperties b = mass_properties(d);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d rotated = R * a.inertia_kg_m2 * R.transpose();
  EXPECT_LT((b.inertia_kg_m2 - rotated).norm(), 1e-12 * a.inertia_kg_m2.norm());
  EXPECT_LT((b.principal_moments_kg_m2 - a.principal_moments_kg_m2).norm(),
            1e-12 * a.principal_moments_kg_m2.norm());
}

TEST(MassTest, PrincipalAxesAreOrthonormalAndOrdered) {
  Design d = test::rotor(2);
  d.wings[1].mounting_direction_rad += 0.3;  // asymmetric: off-diagonal terms
  const MassProperties p = mass_properties(d);
  EXPECT_GE(p.principal_moments_kg_m2[0], p.principal_moments_kg_m2[1]);
  EXPECT_GE(p.principal_moments_kg_m2[1], p.principal_moments_kg_m2[2]);
  const Eigen::Matrix3d& A = p.principal_axes;
  EXPECT_LT((A.transpose() * A - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  const Eigen::Matrix3d diag = A.transpose() * p.inertia_kg_m2 * A;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(diag(k, k), p.principal_moments_kg_m2[k], 1e-12 * p.principal_moments_kg_m2[0]);
  }
}

}  // namespace
}  // namespace bamboo
