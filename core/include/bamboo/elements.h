// Annular wing elements (paper 4.3): each wing cut by concentric circles about the stick.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "bamboo/design.h"

namespace bamboo {

constexpr int kDefaultElementsPerWing = 10;

/// One annular piece of one wing, in the design frame.
struct WingElement {
  int wing = 0;
  double r_inner_m = 0.0;  // radii in the wing plane, measured from the stick axis
  double r_outer_m = 0.0;
  double area_m2 = 0.0;  // exact polygon-annulus intersection
  double chord_m = 0.0;  // area / (r_outer - r_inner): the mean chord
  Eigen::Vector3d centroid_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d cp_forward_m = Eigen::Vector3d::Zero();   // quarter chord behind the +t edge
  Eigen::Vector3d cp_backward_m = Eigen::Vector3d::Zero();  // quarter chord behind the -t edge
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
  Eigen::Vector3d leading = Eigen::Vector3d::UnitX();  // local direction of motion for +Y spin
};

/// Cuts every wing into `per_wing` annuli of equal radial width from the axis to its tip.
/// Empty annuli (a wing with a gap) are dropped.
std::vector<WingElement> wing_elements(const Design& design,
                                       int per_wing = kDefaultElementsPerWing);

/// Area of the intersection of a closed polygon with the disk of radius r about the origin,
/// and its first moments (integral of x and y over it).
struct DiskClip {
  double area = 0.0;
  Eigen::Vector2d first_moment = Eigen::Vector2d::Zero();
};
DiskClip clip_to_disk(const std::vector<Eigen::Vector2d>& polygon, double radius);

}  // namespace bamboo
