// flight_value (convert.h): a flight as JavaScript values. Compiled for speed, not size
// (wasm-bindings/CMakeLists.txt): the app converts every flight it draws, 401 samples of 26
// numbers for 4 s.
#include "bamboo/units.h"
#include "convert.h"

namespace bamboo::wasm {

emscripten::val flight_value(const Flight& flight, FlightArrays arrays) {
  using emscripten::val;
  const std::size_t n = flight.samples.size();
  std::vector<double> t(n), height(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = flight.samples[i].t_s;
    height[i] = flight.samples[i].height_m();
  }
  val out = val::object();
  out.set("t", float64_copy(t));
  out.set("height_m", float64_copy(height));
  if (arrays == FlightArrays::kFull) {
    std::vector<double> spin(n), tilt(n), energy(n);
    std::vector<double> position(3 * n), velocity(3 * n), omega(3 * n), momentum(3 * n);
    std::vector<double> orientation(4 * n);
    for (std::size_t i = 0; i < n; ++i) {
      const FlightSample& s = flight.samples[i];
      spin[i] = s.spin_rad_s;
      tilt[i] = rad_to_deg(s.tilt_rad);
      energy[i] = s.kinetic_energy_J;
      for (int k = 0; k < 3; ++k) {
        position[3 * i + k] = s.position_m[k];
        velocity[3 * i + k] = s.velocity_m_s[k];
        omega[3 * i + k] = s.omega_rad_s[k];
        momentum[3 * i + k] = s.angular_momentum[k];
      }
      orientation[4 * i + 0] = s.orientation.w();
      orientation[4 * i + 1] = s.orientation.x();
      orientation[4 * i + 2] = s.orientation.y();
      orientation[4 * i + 3] = s.orientation.z();
    }
    out.set("spin_rad_s", float64_copy(spin));
    out.set("tilt_deg", float64_copy(tilt));
    out.set("kinetic_energy_J", float64_copy(energy));
    out.set("position_m", float64_copy(position));
    out.set("velocity_m_s", float64_copy(velocity));
    out.set("omega_rad_s", float64_copy(omega));
    out.set("angular_momentum", float64_copy(momentum));
    out.set("orientation", float64_copy(orientation));
  }
  out.set("failed", flight.failed);
  out.set("failure_time_s", flight.failed ? val(flight.failure_time_s) : val::null());
  out.set("flight_time_s", flight.flight_time_s);
  out.set("max_height_m", flight.max_height_m);
  out.set("landed", flight.landed);
  out.set("end_reason", std::string(name(flight.end_reason)));
  out.set("model_valid_until_s", flight.model_valid_until_s);
  out.set("model_limit", std::string(name(flight.model_limit)));
  out.set("steps", flight.steps);
  out.set("rejected_steps", flight.rejected_steps);
  return out;
}

}  // namespace bamboo::wasm
