// Cost terms of the optimisation (paper 6.1.1 eqs. 9-10, 6.2 eqs. 11-15).
//
//   C_preserve  = sum_j (1 - s^j / s^j_user)^2   (eq. 9; the user's scale is the paper's 1)
//   C_align     = w_center C_center + w_preserve C_preserve                  (eq. 10)
//   f_large     = (I_b / I_a)^2 + (I_c / I_a)^2    stick on the largest axis  (eq. 12)
//   f_small     = (I_c / I_a)^2 + (I_c / I_b)^2    stick on the smallest axis (eq. 13)
//   C_spin      = w_center C_center + w_angle C_angle + w_stability f         (eq. 14)
//   C_flight    = sum_{s in S} -w_up F_up(s) |F_up(s)| + w_drag T_drag(s)^2   (eq. 15)
//   C'_preserve = (1 - l / l_orig)^2
//   C_total     = w_spin C_spin + w_flight C_flight + w'_preserve C'_preserve  (eq. 11)
//
// One reading of the paper, documented in the README: eq. 15 squares F_up, which would
// also reward a downward force; the signed square F_up |F_up| equals the paper's term
// whenever the wings push upwards and penalises them pushing down.
//
// The sample set S. The paper's S is 28 x 3 = 84 snapshots of its captured training flights:
// states of real flights, the same for every design optimised. We have no captured flights,
// so S is a fixed grid of the states a hand-launched copter passes through (paper 3: spin
// 160 rad/s, 5 degrees of tilt): 3 spin rates (the launch spin and two decayed ones) x
// 7 vertical speeds of the centre of mass (descending to climbing) x 4 directions of the
// 5-degree tilt in the body frame. Like the paper's S it is design-independent (so costs of
// different designs compare), deterministic, needs no simulation, stays meaningful for a
// design whose own flight fails at once, and has the paper's 84 states, which keeps the
// scale of the sum that the paper's weights were chosen for.
#include <algorithm>
#include <cmath>

#include "bamboo/forces.h"
#include "bamboo/optimize.h"

namespace bamboo {
namespace {

constexpr double kSampleSpins_rad_s[] = {160.0, 120.0, 80.0};
constexpr double kSampleClimb_m_s[] = {-1.5, -1.0, -0.5, 0.0, 0.5, 1.0, 1.5};
constexpr int kSampleTiltDirections = 4;
constexpr double kSampleTilt_rad = deg_to_rad(5.0);  // paper 3, the hand launch

// the allowed spin axis (0 largest, 2 smallest) nearer the stick
int spin_axis_of(const MassProperties& props) {
  return std::abs(props.principal_axes(1, 0)) >= std::abs(props.principal_axes(1, 2)) ? 0 : 2;
}

}  // namespace

std::vector<FlightStateSample> flight_quality_samples() {
  std::vector<FlightStateSample> samples;
  for (double spin : kSampleSpins_rad_s) {
    for (double climb : kSampleClimb_m_s) {
      for (int k = 0; k < kSampleTiltDirections; ++k) {
        // world up seen from the body: tilted from the stick towards azimuth psi
        const double psi = 2.0 * kPi * k / kSampleTiltDirections;
        FlightStateSample s;
        s.up = Eigen::Vector3d(std::sin(kSampleTilt_rad) * std::cos(psi), std::cos(kSampleTilt_rad),
                               std::sin(kSampleTilt_rad) * std::sin(psi));
        s.velocity_m_s = climb * s.up;
        s.omega_rad_s = Eigen::Vector3d(0.0, spin, 0.0);  // spin about the stick
        samples.push_back(s);
      }
    }
  }
  return samples;
}

namespace {

// eq. 9, with s^j measured from the user's own scale: the paper's s^j = 1 is the wing as the
// user drew it, and a file's scale is part of that drawing (so a balanced design stays as it is)
double scale_preserve_cost(const Design& design, const Design& original) {
  double sum = 0.0;
  for (std::size_t j = 0; j < design.wings.size(); ++j) {
    const double change = 1.0 - design.wings[j].scale / original.wings[j].scale;
    sum += change * change;
  }
  return sum;
}

}  // namespace

const char* principal_axis_name(int index) {
  return index == 0 ? "largest" : index == 1 ? "intermediate" : "smallest";
}

double translational_alignment_cost(const Design& design, const Design& original,
                                    const OptimizeWeights& weights) {
  return weights.center_per_m * mass_properties(design).com_to_stick_axis_m +
         weights.preserve_scale * scale_preserve_cost(design, original);
}

CostTerms cost_terms(const Design& design, const Design& reference, const CoefficientTable& table,
                     const OptimizeSettings& settings) {
  const OptimizeWeights& w = settings.weights;
  const MassProperties props = mass_properties(design);
  const Eigen::Vector3d& I = props.principal_moments_kg_m2;  // I_a >= I_b >= I_c

  CostTerms c;
  c.center_m = props.com_to_stick_axis_m;
  c.scale_preserve = scale_preserve_cost(design, reference);
  c.alignment = w.center_per_m * c.center_m + w.preserve_scale * c.scale_preserve;

  // spin quality, eqs. 12-14
  c.nearest_axis = principal_axis_nearest_stick(props);
  c.spin_axis = spin_axis_of(props);
  c.angle_rad = stick_angle_to_axis_rad(props, c.spin_axis);
  const double a = I[0], b = I[1], small = I[2];
  c.stability = c.spin_axis == 0 ? (b / a) * (b / a) + (small / a) * (small / a)
                                 : (small / a) * (small / a) + (small / b) * (small / b);
  c.spin = w.center_per_m * c.center_m + w.angle_per_rad * c.angle_rad + w.stability * c.stability;

  // flight quality, eq. 15: loads at each sample, about the centre of mass
  const ElementSet elements =
      make_element_set(wing_elements(design, settings.elements_per_wing), props.center_of_mass_m);
  for (const FlightStateSample& s : flight_quality_samples()) {
    const AeroLoads loads = aerodynamic_loads(elements, table, s.velocity_m_s, s.omega_rad_s);
    const double up_N = loads.force_N.dot(s.up);
    const double drag_N_m = loads.torque_N_m.y();  // about the stick
    c.up += up_N * std::abs(up_N);
    c.drag += drag_N_m * drag_N_m;
  }
  c.flight = -w.up_per_N2 * c.up + w.drag_per_N2m2 * c.drag;

  const double length_ratio = design.stick.length_m / reference.stick.length_m;
  c.length_preserve = (1.0 - length_ratio) * (1.0 - length_ratio);
  c.total = w.spin * c.spin + w.flight * c.flight + w.preserve_length * c.length_preserve;
  return c;
}

}  // namespace bamboo
