// The loads on a copter in steady motion, as `bamboo forces` and the wasm binding report them
// (paper eqs. 2-4, with the wake of bamboo/inflow.h in equilibrium).
#include <stdexcept>

#include "bamboo/flight.h"

namespace bamboo {

SteadyLoads steady_loads(const Design& design, const CoefficientTable& coefficients,
                         const Eigen::Vector3d& velocity_m_s, const Eigen::Vector3d& omega_rad_s,
                         int elements_per_wing, bool inflow) {
  const FlightModel model = make_flight_model(design, elements_per_wing);
  SteadyLoads out;
  out.elements = wing_elements(design, elements_per_wing);
  if (out.elements.size() != model.elements.area_m2.size())
    throw std::logic_error("element tables disagree");
  out.center_of_mass_m = model.mass.center_of_mass_m;
  out.wake.radius_m = model.disk.radius_m > 0.0 ? model.disk.radius_m : 1.0;
  if (inflow)
    out.wake =
        equilibrium_inflow(model.elements, model.disk, coefficients, velocity_m_s, omega_rad_s);
  out.loads = aerodynamic_loads(model.elements, coefficients, velocity_m_s, omega_rad_s, out.wake,
                                &out.states);
  return out;
}

}  // namespace bamboo
