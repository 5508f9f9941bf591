// libFuzzer target: the simulation entry point as the CLI and the app use it: read a design,
// build its flight model and fly half a second from the paper's launch. A design that reads
// must give a finite flight.
#include <cmath>
#include <cstdlib>
#include <string>

#include "bamboo/flight.h"
#include "bamboo/io.h"
#include "fuzz_input.h"

namespace {

constexpr int kElementsPerWing = 4;  // coarse, to keep each input fast

bool finite(const bamboo::FlightSample& s) {
  return std::isfinite(s.t_s) && s.position_m.allFinite() && s.velocity_m_s.allFinite() &&
         s.omega_rad_s.allFinite() && s.angular_momentum.allFinite() && std::isfinite(s.tilt_rad) &&
         std::isfinite(s.kinetic_energy_J);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bamboo::CoefficientTable table(bamboo::default_aero_model());
  const auto design = bamboo::fuzz::read_or_refuse(
      data, size, [](const std::string& text) { return bamboo::read_design_json(text); });
  if (!design) return 0;
  bamboo::SimulationSettings settings;
  settings.duration_s = 0.5;
  const bamboo::Flight flight =
      bamboo::simulate(bamboo::make_flight_model(*design, kElementsPerWing), table,
                       bamboo::paper_launch(), settings);
  if (flight.samples.empty()) std::abort();
  for (const bamboo::FlightSample& s : flight.samples) {
    if (!finite(s)) std::abort();
  }
  return 0;
}
