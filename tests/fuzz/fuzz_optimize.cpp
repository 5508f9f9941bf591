// libFuzzer target: one short optimisation (paper 6) of any design that reads, with small
// budgets so that each input takes a moment. The result must be a valid design whose file
// reads back, with finite costs.
#include <cmath>
#include <cstdlib>
#include <string>

#include "bamboo/io.h"
#include "bamboo/optimize.h"
#include "fuzz_input.h"

namespace {

bamboo::OptimizeSettings short_run() {
  bamboo::OptimizeSettings settings;
  settings.elements_per_wing = 4;
  settings.translational_max_evaluations = 40;
  settings.translational_restarts = 1;
  settings.angular_max_nodes = 50;
  settings.descent_max_iterations = 2;
  settings.check_flight.duration_s = 0.5;
  settings.flight_goal.coarse_evaluations = 6;  // the flight goal's searches, a few flights
  settings.flight_goal.max_evaluations = 4;
  // a design that fails first flies the 72-point grid of coarse flights (docs/optimize.md):
  // at the default 10 elements and 10 ms that took 4 s per input under the sanitizers
  settings.flight_goal.coarse_elements_per_wing = 3;
  settings.flight_goal.coarse_step_s = 0.02;
  return settings;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bamboo::CoefficientTable table(bamboo::default_aero_model());
  const auto design = bamboo::fuzz::read_or_refuse(
      data, size, [](const std::string& text) { return bamboo::read_design_json(text); });
  if (!design || design->wings.empty()) return 0;
  const bamboo::OptimizeResult result = bamboo::optimize_design(*design, table, short_run());
  if (!std::isfinite(result.after.total)) std::abort();
  // the improved design is valid: its file reads back
  bamboo::read_design_json(bamboo::write_design_json(result.design));
  return 0;
}
