// Aerodynamic force and torque on the wing elements (paper eqs. 2-4).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "bamboo/aero.h"
#include "bamboo/elements.h"

namespace bamboo {

constexpr double kAirDensity_kg_m3 = 1.225;
constexpr double kAirViscosity_Pa_s = 1.789e-5;

/// The wing elements as the inner loop reads them: body frame (origin at the centre of mass,
/// axes of the design frame), structure of arrays.
struct ElementSet {
  /// One row per element, one column per coordinate: each coordinate of all the elements is
  /// contiguous, so the inner loop reads a batch of elements with vector loads.
  using Vectors = Eigen::Matrix<double, Eigen::Dynamic, 3>;
  std::vector<int> wing;
  std::vector<double> area_m2, chord_m;
  Vectors cp_forward_m, cp_backward_m, normal, leading;
  // c x t for the element's centroid c (between the two centres of pressure): the flow at c
  // leads along t when omega . (c x t) + v . t > 0, a test a mirrored copter spun the other
  // way answers the same
  Vectors centroid_cross_leading;
  Eigen::Vector3d axis_to_com_m =
      Eigen::Vector3d::Zero();  // (x, 0, z) of the COM from the stick axis
};

/// Moves `elements` from the design frame into the body frame about `center_of_mass_m`.
ElementSet make_element_set(const std::vector<WingElement>& elements,
                            const Eigen::Vector3d& center_of_mass_m);

/// The rotor's wake as the elements see it, in the body frame: the air moves along -Y (down
/// the stick) at uniform_m_s + gradient_m_s . p / radius_m at a point p of the disk plane
/// (measured from the stick axis; the gradient's Y part does not act). Zero: still air.
struct BodyInflow {
  double uniform_m_s = 0.0;
  Eigen::Vector3d gradient_m_s = Eigen::Vector3d::Zero();
  double radius_m = 1.0;
};

/// Total aerodynamic force and torque about the centre of mass, in the body frame, and the
/// thrust's first moment sum_i (f_i . Y) p_i over the disk plane (p_i from the stick axis),
/// which drives the wake's gradient.
struct AeroLoads {
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque_N_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d thrust_moment_N_m = Eigen::Vector3d::Zero();
};

/// How the loads change, to first order, with the wake's gradient g (body frame, its Y part
/// unused): F(g) = F(0) + force_per_gradient g, and so on. From the element loop's own
/// derivatives, so the quasi-steady gradient (bamboo/inflow.h) costs no second pass.
struct GradientResponse {
  Eigen::Matrix3d force_per_gradient = Eigen::Matrix3d::Zero();          // N per m/s
  Eigen::Matrix3d torque_per_gradient = Eigen::Matrix3d::Zero();         // N m per m/s
  Eigen::Matrix3d thrust_moment_per_gradient = Eigen::Matrix3d::Zero();  // N m per m/s
  // the same for the uniform part v0
  Eigen::Vector3d force_per_uniform = Eigen::Vector3d::Zero();          // N per m/s
  Eigen::Vector3d torque_per_uniform = Eigen::Vector3d::Zero();         // N m per m/s
  Eigen::Vector3d thrust_moment_per_uniform = Eigen::Vector3d::Zero();  // N m per m/s
};

/// What one element sees and feels, for reports and tests.
struct ElementState {
  Eigen::Vector3d center_of_pressure_m = Eigen::Vector3d::Zero();  // body frame
  double alpha_rad = 0.0;
  double reynolds = 0.0;
  AeroCoefficients coefficients;
  Eigen::Vector3d force_N = Eigen::Vector3d::Zero();
  double induced_m_s = 0.0;  // the wake's inflow at the element, along -Y
};

/// tan(alpha / 2) of the signed angle of attack alpha = atan2(-v.n, |v_t|) in [-pi/2, pi/2],
/// from the normal and the (non-negative) tangential speed, as the element loop finds it for
/// the coefficient table: -v.n / (|v| + |v_t|), in [-1, 1].
double half_angle_tangent(double normal_speed, double tangential_speed);

/// Loads for centre-of-mass velocity v and angular velocity omega (both body frame) in air
/// that moves only by the rotor's wake `inflow` (still air far away). When `states` is given
/// it receives one entry per element; when `response` is given it receives the loads'
/// first-order change with the inflow's gradient.
AeroLoads aerodynamic_loads(const ElementSet& elements, const CoefficientTable& coefficients,
                            const Eigen::Vector3d& velocity_m_s, const Eigen::Vector3d& omega_rad_s,
                            const BodyInflow& inflow = {},
                            std::vector<ElementState>* states = nullptr,
                            GradientResponse* response = nullptr);

}  // namespace bamboo
