// `bamboo optimize D -o OUT [--aero F] [--goal flight|paper] [--prefer-height 0..1]`: the
// workflow of paper 6 (Figure 11) with the goal chosen (default: the simulated flight).
// Writes the improved design to OUT and prints on stdout each cost term and the simulated
// flight (paper launch) before and after, and each stage's cost history.
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bamboo/error.h"
#include "bamboo/flight_summary.h"
#include "bamboo/io.h"
#include "bamboo/optimize.h"
#include "command.h"
#include "inputs.h"
#include "output_file.h"

namespace bamboo::cli {
namespace {

nlohmann::json terms_json(const CostTerms& c) {
  return {{"center_m", c.center_m},
          {"scale_preserve", c.scale_preserve},
          {"alignment", c.alignment},
          {"nearest_axis", principal_axis_name(c.nearest_axis)},
          {"spin_axis", principal_axis_name(c.spin_axis)},
          {"angle_rad", c.angle_rad},
          {"stability", c.stability},
          {"spin", c.spin},
          {"up_N2", c.up},
          {"drag_N2m2", c.drag},
          {"flight", c.flight},
          {"length_preserve", c.length_preserve},
          {"total", c.total}};
}

nlohmann::json flight_json(const Flight& flight) {
  const FlightSummary s = summarize(flight);
  const double launch_height_m = flight.samples.empty() ? 0.0 : flight.samples.front().height_m();
  return {{"flight_time_s", s.flight_time_s},
          {"max_height_m", s.max_height_m},
          {"climb_m", s.max_height_m - launch_height_m},
          {"failed", s.failed},
          {"failure_time_s", s.failure_time_s}};
}

int run(const Args& args) {
  args.allow_only({"aero", "goal", "prefer-height", "no-inflow"});
  OptimizeSettings settings;
  try {
    settings.goal = goal_from_name(args.text("goal", "flight"));
  } catch (const InputError& e) {
    throw InputError(std::string("--") + e.what());
  }
  settings.flight_goal.prefer_height =
      number_within(args, "prefer-height", settings.flight_goal.prefer_height, 0.0, 1.0);
  // the paper's still air: every flight, the final check too
  settings.flight_goal.inflow = settings.check_flight.inflow = !args.has("no-inflow");
  const std::string& path = args.input("DESIGN");
  const std::string out = output_path(args);
  if (out.empty()) throw InputError("-o: missing (the optimised *.bamboo.json file to write)");
  const Design design = load_design(path);
  const CoefficientTable table(load_aero(args));

  const OptimizeResult result = optimize_design(design, table, settings);

  write_file_atomically(out, write_design_json(result.design) + '\n');

  nlohmann::json stages = nlohmann::json::array();
  for (const StageRecord& s : result.stages) {
    stages.push_back({{"stage", s.stage},
                      {"changed", s.changed},
                      {"evaluations", s.evaluations},
                      {"cost_before", s.costs.front()},
                      {"cost_after", s.costs.back()},
                      {"iterations", s.costs.size() - 1}});
  }
  const nlohmann::json report = {{"design", path},
                                 {"output", out},
                                 {"goal", goal_name(result.goal)},
                                 {"prefer_height", settings.flight_goal.prefer_height},
                                 {"inflow", settings.flight_goal.inflow},
                                 {"flights_simulated", result.flights_simulated},
                                 {"cost_before", terms_json(result.before)},
                                 {"cost_after", terms_json(result.after)},
                                 {"flight_before", flight_json(result.flight_before)},
                                 {"flight_after", flight_json(result.flight_after)},
                                 {"stages", stages}};
  std::cout << report.dump(2) << '\n';
  return 0;
}

const Registration registration{{
    "optimize",
    "optimize DESIGN -o OUT [--aero F] [--goal flight|paper] [--prefer-height 0..1] [--no-inflow]",
    "Aligns the spin axis (paper 6.1), then makes the simulated flight longer and higher "
    "(--goal flight, the default; --prefer-height 0 longest, 1 highest, 0.5) or improves the "
    "paper's spin and flight quality (--goal paper, eqs. 11-15); writes the new design to OUT "
    "and prints the cost terms and flights before and after; --no-inflow flies in the paper's "
    "still air (no wake).",
    {"no-inflow"},
    run,
}};

}  // namespace
}  // namespace bamboo::cli
