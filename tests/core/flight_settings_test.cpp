// The one check of the simulation and launch settings (core/src/model/flight_settings.cpp)
// that the CLI, the wasm binding and the app share: every setting out of its stated range
// (SimulationLimits) is refused naming the field, and so is a run too long or too finely
// sampled for its output to be written.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "bamboo/error.h"
#include "bamboo/flight.h"

namespace bamboo {
namespace {

// `change` makes the settings (SimulationSettings or LaunchSettings) invalid; the message must
// start with `field`
template <typename Settings, typename Change>
void expect_refused(Change change, const std::string& field) {
  Settings settings;
  change(settings);
  try {
    validate(settings);
    ADD_FAILURE() << field << ": accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(field + ": ", 0), 0u) << e.what();
  }
}

TEST(FlightSettingsTest, TheDefaultsAndSettingsAtTheirLimitsAreAccepted) {
  EXPECT_NO_THROW(validate(SimulationSettings{}));
  EXPECT_NO_THROW(validate(LaunchSettings{}));
  const SimulationLimits limits;
  SimulationSettings s;
  s.duration_s = limits.duration_s.max;
  s.dt_s = limits.dt_s.max;
  s.tolerance = limits.tolerance.min;
  s.sample_interval_s = 2 * s.duration_s / limits.max_samples;  // half the samples allowed
  EXPECT_NO_THROW(validate(s));
}

TEST(FlightSettingsTest, EachSettingOutOfRangeIsNamed) {
  const SimulationLimits limits;
  using S = SimulationSettings&;
  expect_refused<SimulationSettings>([&](S s) { s.duration_s = limits.duration_s.max * 2; },
                                     "duration_s");
  expect_refused<SimulationSettings>([](S s) { s.duration_s = NAN; }, "duration_s");
  expect_refused<SimulationSettings>([](S s) { s.dt_s = 0.0; }, "dt_s");
  expect_refused<SimulationSettings>([](S s) { s.dt_s = INFINITY; }, "dt_s");
  expect_refused<SimulationSettings>([&](S s) { s.tolerance = limits.tolerance.max * 10; },
                                     "tolerance");
  expect_refused<SimulationSettings>([](S s) { s.sample_interval_s = -1.0; }, "sample_interval_s");
  expect_refused<SimulationSettings>([](S s) { s.sample_interval_s = s.duration_s * 2; },
                                     "sample_interval_s");
  expect_refused<SimulationSettings>([](S s) { s.valid_spin_fraction = 1.5; },
                                     "valid_spin_fraction");
  using L = LaunchSettings&;
  expect_refused<LaunchSettings>([](L l) { l.spin_rad_s = 1e308; }, "launch.spin_rad_s");
  expect_refused<LaunchSettings>([](L l) { l.height_m = -0.1; }, "launch.height_m");
  expect_refused<LaunchSettings>([](L l) { l.tilt_rad = 3.0; }, "launch.tilt_deg");
}

TEST(FlightSettingsTest, RunsTooLongForTheirStepOrSamplingAreRefused) {
  const SimulationLimits limits;
  // 600 s at 1 ms samples: 600 000 samples is within the cap, 0.1 ms is not
  expect_refused<SimulationSettings>(
      [&](SimulationSettings& s) {
        s.duration_s = 600.0;
        s.sample_interval_s = 600.0 / limits.max_samples / 2;
      },
      "sample_interval_s");
  expect_refused<SimulationSettings>(
      [&](SimulationSettings& s) {
        s.duration_s = 600.0;
        s.dt_s = 600.0 / limits.max_steps / 2;
        s.sample_interval_s = 0.01;
      },
      "dt_s");
}

}  // namespace
}  // namespace bamboo
