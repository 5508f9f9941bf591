// Embind glue for the optimiser (core/include/bamboo/optimize.h). The design and the
// coefficient model cross as JSON text (an empty model text means the default); the goal as
// {goal: 'flight' | 'paper', prefer_height: 0..1} (absent fields: the core's defaults);
// progress goes to a JavaScript callback that gets {stage, iteration, evaluations, cost,
// fraction} and, in the flight goal, the best flight so far {time_aloft_s, max_height_m},
// and returns false to cancel (any other value continues). The callback must return, never
// throw: a JS exception would unwind through C++ frames without running their destructors
// (docs/toolchain.md), so the worker wraps it. Refusals come back as {__bamboo_error: message}.
#include "bamboo/optimize.h"

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <string>
#include <vector>

#include "bamboo/error.h"
#include "bamboo/io.h"
#include "convert.h"
#include "guarded.h"
#include "js_progress.h"

namespace {

using bamboo::wasm::flight_value;
using bamboo::wasm::FlightArrays;
using bamboo::wasm::float64_copy;
using bamboo::wasm::guarded;
using emscripten::val;

// the names of `bamboo optimize`'s report
val terms_value(const bamboo::CostTerms& c) {
  val out = val::object();
  out.set("center_m", c.center_m);
  out.set("scale_preserve", c.scale_preserve);
  out.set("alignment", c.alignment);
  out.set("nearest_axis", std::string(bamboo::principal_axis_name(c.nearest_axis)));
  out.set("spin_axis", std::string(bamboo::principal_axis_name(c.spin_axis)));
  out.set("angle_rad", c.angle_rad);
  out.set("stability", c.stability);
  out.set("spin", c.spin);
  out.set("up_N2", c.up);
  out.set("drag_N2m2", c.drag);
  out.set("flight", c.flight);
  out.set("length_preserve", c.length_preserve);
  out.set("total", c.total);
  return out;
}

// the flight goal's best flight so far, when the stage reports one
class OptimizeProgress final : public bamboo::wasm::JsProgress {
 public:
  using JsProgress::JsProgress;

 private:
  void add_fields(const bamboo::Progress& p, val& progress) override {
    if (!p.has_flight) return;
    progress.set("time_aloft_s", p.time_aloft_s);
    progress.set("max_height_m", p.max_height_m);
  }
};

// {goal, prefer_height, inflow} onto the core's settings; the core validates the values
bamboo::OptimizeSettings settings_of(const val& options) {
  bamboo::OptimizeSettings settings;
  if (options.isUndefined() || options.isNull()) return settings;
  const val goal = options["goal"];
  if (!goal.isUndefined()) {
    if (!goal.isString()) throw bamboo::InputError("goal: must be flight or paper");
    settings.goal = bamboo::goal_from_name(goal.as<std::string>());
  }
  const val prefer = options["prefer_height"];
  if (!prefer.isUndefined()) {
    if (!prefer.isNumber()) throw bamboo::InputError("prefer_height: must be a number within 0..1");
    settings.flight_goal.prefer_height = prefer.as<double>();
  }
  const val inflow = options["inflow"];
  if (!inflow.isUndefined()) {
    if (!inflow.isTrue() && !inflow.isFalse())
      throw bamboo::InputError("inflow: must be true or false");
    // the paper's still air for every flight, the final check too
    settings.flight_goal.inflow = settings.check_flight.inflow = inflow.isTrue();
  }
  return settings;
}

val optimize_design(const std::string& design_text, const std::string& aero_text, val options,
                    val on_progress) {
  return guarded([&] {
    const bamboo::Design design = bamboo::read_design_json(design_text);
    const bamboo::CoefficientTable table(aero_text.empty() ? bamboo::default_aero_model()
                                                           : bamboo::read_aero_json(aero_text));
    OptimizeProgress progress(on_progress);
    const bamboo::OptimizeResult r =
        bamboo::optimize_design(design, table, settings_of(options), &progress);
    val stages = val::array();
    for (std::size_t i = 0; i < r.stages.size(); ++i) {
      const bamboo::StageRecord& s = r.stages[i];
      val stage = val::object();
      stage.set("stage", s.stage);
      stage.set("changed", s.changed);
      stage.set("evaluations", s.evaluations);
      stage.set("costs", float64_copy(s.costs));
      stages.set(i, stage);
    }
    val out = val::object();
    out.set("design", bamboo::write_design_json(r.design));
    out.set("cancelled", r.cancelled);
    out.set("goal", std::string(bamboo::goal_name(r.goal)));
    out.set("flights_simulated", r.flights_simulated);
    out.set("before", terms_value(r.before));
    out.set("after", terms_value(r.after));
    // the height curves for the graph and the summaries
    out.set("flight_before", flight_value(r.flight_before, FlightArrays::kCurve));
    out.set("flight_after", flight_value(r.flight_after, FlightArrays::kCurve));
    out.set("stages", stages);
    return out;
  });
}

}  // namespace

EMSCRIPTEN_BINDINGS(bamboo_optimize) { emscripten::function("optimizeDesign", &optimize_design); }
