// The fit as the CLI (`bamboo fit`) and the app (Calibrate) report it (docs/fit.md): the
// flights split by role, the greedy fit of paper 5.3 on the training ones, the fitted model
// named after where it came from, and every flight's misfit (eq. 8) under the comparison
// model and under the fit; for drawing, any one flight flown again under both.
#include <algorithm>
#include <string>

#include "bamboo/error.h"
#include "bamboo/fit.h"
#include "fit/replay.h"

namespace bamboo {
namespace {

constexpr int kMaxCenters = 64;  // more centres than snapshots only fit the noise
constexpr int kMaxThreads = 256;

// "RBF fitted to <flights> (K centres)" and a source text that says how, on what, how well,
// and what the centres mean away from the data
void describe_fitted_model(AeroModel& model, const FitResult& result, const FlightSet& set,
                           std::size_t training_flights, const FitOptions& options,
                           const FitProvenance& provenance) {
  model.name = "RBF fitted to " + provenance.flights_name + " (" +
               std::to_string(model.rbf.centers.size()) + " centres)";
  model.source =
      "Fitted " + provenance.fitted_by + " (paper 5.3) to the " + std::to_string(training_flights) +
      " training flights of " + provenance.flights_where +
      (set.synthetic ? " (SYNTHETIC data)" : "") + "; training misfit (eq. 7) " +
      std::to_string(result.stages.back().training_misfit) +
      (result.cancelled ? "; stopped early, the best so far" : "") +
      (model.rbf_on_plate
           ? ". The centres are a correction to the revolving-plate prior (" + options.prior.name +
                 "); away from the (alpha, Re) the data cover they fade and the prior remains."
           : ". Valid over the Reynolds range of the data; outside the angles of attack the data "
             "cover, the Gaussian centres fade to zero.");
}

// one role's flights under both models
RoleComparison compare_role(FlightRole role, std::vector<RecordedFlight> flights,
                            const AeroModel& comparison, const AeroModel& fitted,
                            const FitOptions& options) {
  RoleComparison c;
  c.role = role;
  c.flights = std::move(flights);
  c.before = flight_misfits(c.flights, comparison, options);
  c.after = flight_misfits(c.flights, fitted, options);
  c.total_before = total_misfit(c.before);
  c.total_after = total_misfit(c.after);
  return c;
}

}  // namespace

void validate(const FitOptions& options) {
  if (options.centers < 1 || options.centers > kMaxCenters) {
    throw InputError("centers: must be within 1.." + std::to_string(kMaxCenters));
  }
  if (options.threads < 0 || options.threads > kMaxThreads) {
    throw InputError("threads: must be within 0.." + std::to_string(kMaxThreads));
  }
}

FitReport fit_report(const FlightSet& set, const FitOptions& options, const AeroModel& comparison,
                     const FitProvenance& provenance, ProgressSink& progress) {
  validate(options);
  std::vector<RecordedFlight> training = flights_with_role(set, FlightRole::Training);
  std::vector<RecordedFlight> validation = flights_with_role(set, FlightRole::Validation);
  if (training.empty()) {
    throw InputError(provenance.input + ": no flight has role \"training\"");
  }

  FitReport report;
  report.result = fit_aero(training, options, progress, validation);
  if (report.result.stages.empty()) {
    throw InputError("fit: stopped before the first evaluation; no model to keep");
  }
  AeroModel& fitted = report.result.model;
  describe_fitted_model(fitted, report.result, set, training.size(), options, provenance);

  report.roles.push_back(
      compare_role(FlightRole::Training, std::move(training), comparison, fitted, options));
  if (!validation.empty()) {
    report.roles.push_back(
        compare_role(FlightRole::Validation, std::move(validation), comparison, fitted, options));
  }
  return report;
}

FlightReplays replay_both(const RecordedFlight& flight, const CoefficientTable& before,
                          const CoefficientTable& after, const ReplaySettings& settings,
                          double curve_interval_s) {
  const FlightModel model = make_flight_model(flight.design, settings.elements_per_wing);
  // the curve flies as the replay does, so that it passes through the compared snapshots
  SimulationSettings sim =
      replay_simulation(settings, flight.snapshots.back().t_s - flight.snapshots.front().t_s);
  sim.sample_interval_s = std::min(curve_interval_s, sim.duration_s);
  const Launch launch = launch_from_snapshot(flight.snapshots.front());

  FlightReplays out;
  out.before = replay_flight(flight, model, before, settings);
  out.after = replay_flight(flight, model, after, settings);
  out.curve_before = simulate(model, before, launch, sim);
  out.curve_after = simulate(model, after, launch, sim);
  return out;
}

}  // namespace bamboo
