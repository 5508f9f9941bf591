// The simulation and launch settings' ranges (SimulationLimits in bamboo/flight.h), checked once
// here for the CLI, the wasm binding and the design reader alike.
#include <cmath>

#include "bamboo/error.h"
#include "bamboo/flight.h"
#include "io/json_read.h"

namespace bamboo {
namespace {

void check(const std::string& path, double x, const Range& range) {
  json_read::check_range(x, range.min, range.max, path);
}

}  // namespace

void validate(const SimulationSettings& s) {
  const SimulationLimits limits;
  check("duration_s", s.duration_s, limits.duration_s);
  check("dt_s", s.dt_s, limits.dt_s);
  check("tolerance", s.tolerance, limits.tolerance);
  check("sample_interval_s", s.sample_interval_s, {limits.sample_interval_s.min, s.duration_s});
  check("valid_spin_fraction", s.valid_spin_fraction, limits.valid_spin_fraction);
  if (s.duration_s / s.dt_s > limits.max_steps) {
    throw InputError("dt_s: too small for duration_s, at most " + format_number(limits.max_steps) +
                     " steps");
  }
  if (s.duration_s / s.sample_interval_s > limits.max_samples) {
    throw InputError("sample_interval_s: too small for duration_s, at most " +
                     format_number(limits.max_samples) + " samples");
  }
}

void validate(const LaunchSettings& launch, const std::string& path) {
  const SimulationLimits limits;
  check(json_read::field(path, "spin_rad_s"), launch.spin_rad_s, limits.spin_rad_s);
  check(json_read::field(path, "height_m"), launch.height_m, limits.height_m);
  check(json_read::field(path, "tilt_deg"), rad_to_deg(launch.tilt_rad), limits.tilt_deg);
}

}  // namespace bamboo
