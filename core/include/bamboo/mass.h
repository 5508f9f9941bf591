// Mass properties (paper 3, 6.1.2): thin-plate wings plus a solid cylindrical stick.
#pragma once

#include <Eigen/Core>

#include "bamboo/design.h"

namespace bamboo {

struct MassProperties {
  double mass_kg = 0.0;
  Eigen::Vector3d center_of_mass_m = Eigen::Vector3d::Zero();         // design frame
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Zero();            // about the COM, design axes
  Eigen::Vector3d principal_moments_kg_m2 = Eigen::Vector3d::Zero();  // I_a >= I_b >= I_c
  Eigen::Matrix3d principal_axes = Eigen::Matrix3d::Identity();       // columns, same order
  double com_to_stick_axis_m = 0.0;                                   // C_center, paper 6.1.1
};

/// Exact polygon integrals over each wing and the stick cylinder.
MassProperties mass_properties(const Design& design);

/// Index (0 = largest, 1 = intermediate, 2 = smallest) of the principal axis nearest the stick.
int principal_axis_nearest_stick(const MassProperties& props);

/// Angle between the stick (+Y) and principal axis `index`, in [0, pi/2].
double stick_angle_to_axis_rad(const MassProperties& props, int index);

}  // namespace bamboo
