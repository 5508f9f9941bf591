// Shared by the binding files: the library's results as JavaScript values. Bulk data goes
// out as Float64Array copies that JavaScript owns (they survive heap growth and the C++
// vector's death); a flight as per-sample arrays plus its summary, with `bamboo simulate`'s
// names and units.
#pragma once

#include <emscripten/val.h>

#include <vector>

#include "bamboo/flight.h"

namespace bamboo::wasm {

/// A Float64Array holding a copy of `data`.
inline emscripten::val float64_copy(const std::vector<double>& data) {
  return emscripten::val(emscripten::typed_memory_view(data.size(), data.data()))
      .call<emscripten::val>("slice");
}

/// Which per-sample arrays a flight carries: the height curve (t, height_m) that a graph
/// draws, or every state the 3D view and the tests read.
enum class FlightArrays { kCurve, kFull };

/// The flight as {t, height_m[, spin_rad_s, tilt_deg, kinetic_energy_J, position_m,
/// velocity_m_s, omega_rad_s, angular_momentum, orientation], failed, failure_time_s (null
/// when not failed), flight_time_s, max_height_m, landed, end_reason, model_valid_until_s,
/// model_limit, steps, rejected_steps}.
/// Vectors are flattened per sample (xyz, quaternion wxyz); tilt in degrees.
emscripten::val flight_value(const Flight& flight, FlightArrays arrays = FlightArrays::kFull);

}  // namespace bamboo::wasm
