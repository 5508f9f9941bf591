// Embind glue for fitting the coefficients to recorded flights (core/include/bamboo/fit.h,
// flights.h). A flights file crosses as its text (*.flights.json, or the CSV import) with a
// JS object {path as written in the file: design text} for the designs it names by path: the
// browser cannot open paths (the native CLI resolves them against the file's folder). When a
// path is missing from that object the refusal says so as {__bamboo_error, missing_design:
// path}, so that the caller can fetch the file and call again. readFlights checks a file and
// describes it; fitFlights runs the core's fit_report and returns the *.aero.json text and,
// for every flight, measured against simulated snapshots under the default and the fitted
// model (replay_both). Progress goes to a JS callback {stage, centers, evaluations, misfit,
// fraction} that returns false to cancel (the best model so far comes back, marked
// cancelled); it must return, never throw (see optimize.cpp). Refusals come back as
// {__bamboo_error: message}. The glue runs once per call, never in the fit's inner loop
// (compiled -Oz, CMakeLists.txt).
#include "bamboo/fit.h"

#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "bamboo/io.h"
#include "convert.h"
#include "guarded.h"
#include "js_progress.h"

namespace {

using bamboo::wasm::float64_copy;
using bamboo::wasm::guarded;
using emscripten::val;

constexpr double kCurveInterval_s = 0.02;  // spacing of the drawn flight curves

// "centre k of K" stages: each new stage is one more centre; the cost is the misfit
class FitProgress final : public bamboo::wasm::JsProgress {
 public:
  using JsProgress::JsProgress;

 protected:
  void add_fields(const bamboo::Progress& p, val& progress) override {
    if (p.stage != stage_) {
      stage_ = p.stage;
      ++centers_;
    }
    progress.set("centers", centers_);
    progress.set("misfit", p.cost);
  }

 private:
  std::string stage_;
  int centers_ = 0;
};

// flights-file paths looked up in a JS object; the first missing one is remembered
bamboo::FlightSet read_set(const std::string& text, bool csv, const val& designs,
                           std::string& missing) {
  const bamboo::DesignResolver resolve = [&](const std::string& path) {
    const val file = designs.isUndefined() || designs.isNull() ? val::undefined() : designs[path];
    if (file.isString()) return file.as<std::string>();
    missing = path;
    throw bamboo::InputError("design file \"" + path + "\" not loaded");
  };
  return csv ? bamboo::read_flights_csv(text, resolve) : bamboo::read_flights_json(text, resolve);
}

// runs `work(set)` on the file's flights; a design path missing from `designs` is named
template <typename Work>
val with_flights(const std::string& text, bool csv, const val& designs, Work&& work) {
  std::string missing;
  val out = guarded([&] { return work(read_set(text, csv, designs, missing)); });
  if (!missing.empty()) out.set("missing_design", missing);
  return out;
}

// names, roles and sizes of the flights in `set`
val describe(const bamboo::FlightSet& set) {
  val flights = val::array();
  for (std::size_t i = 0; i < set.flights.size(); ++i) {
    const bamboo::RecordedFlight& f = set.flights[i];
    val flight = val::object();
    flight.set("name", f.name);
    flight.set("role", std::string(bamboo::role_name(f.role)));
    flight.set("design_name", f.design.name);
    flight.set("snapshots", static_cast<int>(f.snapshots.size()));
    flights.set(i, flight);
  }
  val result = val::object();
  result.set("name", set.name);
  result.set("source", set.source);
  result.set("synthetic", set.synthetic);
  result.set("flights", flights);
  return result;
}

val read_flights(const std::string& text, bool csv, val designs) {
  return with_flights(text, csv, designs, describe);
}

// speed over the measured components only, so that measured and simulated compare alike
double speed_m_s(const bamboo::FlightSnapshot& s, const bamboo::FlightSnapshot& recorded) {
  double sum = 0.0;
  bool any = false;
  for (int i = 0; i < 3; ++i) {
    if (!recorded.velocity_known[i]) continue;
    sum += s.velocity_m_s[i] * s.velocity_m_s[i];
    any = true;
  }
  return any ? std::sqrt(sum) : std::numeric_limits<double>::quiet_NaN();
}

// height, speed and spin (omega about world +Y: what a top camera sees) at every snapshot;
// NaN where a value was not measured or the replay ended early
val snapshot_values(const std::vector<bamboo::FlightSnapshot>& snapshots,
                    const bamboo::RecordedFlight& flight) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> height, speed, spin;
  for (std::size_t i = 0; i < flight.snapshots.size(); ++i) {
    const bamboo::FlightSnapshot& recorded = flight.snapshots[i];
    const bool have = i < snapshots.size();
    height.push_back(have ? snapshots[i].height_m : nan);
    speed.push_back(have ? speed_m_s(snapshots[i], recorded) : nan);
    spin.push_back(have && recorded.omega_known[1] ? snapshots[i].omega_rad_s.y() : nan);
  }
  val out = val::object();
  out.set("height_m", float64_copy(height));
  out.set("speed_m_s", float64_copy(speed));
  out.set("spin_rad_s", float64_copy(spin));
  return out;
}

// a simulated flight drawn from its first snapshot to its last: the graph's curve (t since the
// first snapshot, height_m) and spin_rad_s, omega about world +Y
val curve_value(const bamboo::Flight& f) {
  std::vector<double> spin;
  for (const bamboo::FlightSample& s : f.samples) spin.push_back(s.omega_rad_s.y());
  val out = bamboo::wasm::flight_value(f, bamboo::wasm::FlightArrays::kCurve);
  out.set("spin_rad_s", float64_copy(spin));
  return out;
}

struct Models {
  bamboo::CoefficientTable standard, fitted;
};

// one flight's snapshots as measured and as simulated under both models, and both curves
val compare_flight(const bamboo::RecordedFlight& f, const Models& models,
                   const bamboo::ReplaySettings& replay) {
  const bamboo::FlightReplays r =
      bamboo::replay_both(f, models.standard, models.fitted, replay, kCurveInterval_s);
  std::vector<double> times;
  for (const bamboo::FlightSnapshot& s : f.snapshots) times.push_back(s.t_s);
  val out = val::object();
  out.set("name", f.name);
  out.set("design_name", f.design.name);
  out.set("t_s", float64_copy(times));
  out.set("measured", snapshot_values(f.snapshots, f));
  out.set("default", snapshot_values(r.before.snapshots, f));
  out.set("fitted", snapshot_values(r.after.snapshots, f));
  out.set("curve_default", curve_value(r.curve_before));
  out.set("curve_fitted", curve_value(r.curve_after));
  return out;
}

// the core's fit report against the standard model, as the panel shows it
val fit(const bamboo::FlightSet& set, int centers, val on_progress) {
  bamboo::FitOptions options;
  options.centers = centers;
  options.threads = 1;
  const std::string data = set.name.empty() ? "the loaded flights" : set.name;
  const bamboo::FitProvenance provenance{"in the browser", data, data, "flights"};
  const bamboo::AeroModel standard = bamboo::default_aero_model();
  FitProgress progress(on_progress);
  const bamboo::FitReport report = bamboo::fit_report(set, options, standard, provenance, progress);
  const bamboo::FitResult& result = report.result;
  const Models models{bamboo::CoefficientTable(standard), bamboo::CoefficientTable(result.model)};

  // per flight: the misfit, the snapshots and the curves under both models
  val flights = val::array();
  val totals = val::object();
  int row = 0;
  for (const bamboo::RoleComparison& group : report.roles) {
    const std::string role = bamboo::role_name(group.role);
    totals.set(role + "_default", group.total_before);
    totals.set(role + "_fitted", group.total_after);
    for (std::size_t i = 0; i < group.flights.size(); ++i) {
      val flight = compare_flight(group.flights[i], models, options.replay);
      flight.set("role", role);
      flight.set("misfit_default", group.before[i].misfit);
      flight.set("misfit_fitted", group.after[i].misfit);
      flight.set("noise_level", group.flights[i].uncertainty.given ? val(group.after[i].noise_level)
                                                                   : val::null());
      flights.set(row++, flight);
    }
  }
  val stages = val::array();
  for (std::size_t i = 0; i < result.stages.size(); ++i) {
    const bamboo::FitStage& s = result.stages[i];
    val stage = val::object();
    stage.set("centers", s.centers);
    stage.set("training_misfit", s.training_misfit);
    stage.set("validation_misfit",
              s.validation_misfit >= 0.0 ? val(s.validation_misfit) : val::null());
    stage.set("evaluations", s.evaluations);
    stages.set(i, stage);
  }
  val out = val::object();
  out.set("aero", bamboo::write_aero_json(result.model));
  out.set("name", result.model.name);
  out.set("cancelled", result.cancelled);
  out.set("centers", static_cast<int>(result.model.rbf.centers.size()));
  out.set("evaluations", result.evaluations);
  out.set("stages", stages);
  out.set("totals", totals);
  out.set("flights", flights);
  return out;
}

val fit_flights(const std::string& text, bool csv, val designs, int centers, val on_progress) {
  return with_flights(text, csv, designs,
                      [&](const bamboo::FlightSet& set) { return fit(set, centers, on_progress); });
}

}  // namespace

EMSCRIPTEN_BINDINGS(bamboo_fit) {
  emscripten::function("readFlights", &read_flights);
  emscripten::function("fitFlights", &fit_flights);
}
