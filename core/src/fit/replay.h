// The flights of one fit, ready to replay many times: each design's FlightModel built once,
// the flights spread over a FlightPool for every cost evaluation.
#pragma once

#include <optional>
#include <vector>

#include "bamboo/fit.h"
#include "fit/pool.h"

namespace bamboo {

class ReplaySet {
 public:
  ReplaySet(const std::vector<RecordedFlight>& flights, const FitOptions& options);

  /// Misfit of every flight under `coefficients`, in the flights' order. With `residuals`,
  /// also the weighted residuals whose squares sum to the total misfit (see residuals_of).
  std::vector<FlightMisfit> misfits(const CoefficientTable& coefficients,
                                    std::vector<double>* residuals = nullptr);

  const std::vector<RecordedFlight>& flights() const { return flights_; }
  const FlightModel& model_of(std::size_t flight) const { return models_[model_index_[flight]]; }
  /// The coefficients that set the wake for the snapshots' flow samples (the prior's), or null
  /// when the fit flies the paper's model without a wake.
  const CoefficientTable* wake_coefficients() const {
    return wake_table_ ? &*wake_table_ : nullptr;
  }

 private:
  const std::vector<RecordedFlight>& flights_;
  FitOptions options_;
  std::vector<FlightModel> models_;       // one per distinct design
  std::vector<std::size_t> model_index_;  // flight -> models_
  std::vector<std::size_t> order_;        // longest flights first, for load balance
  std::optional<CoefficientTable> wake_table_;
  FlightPool pool_;
};

/// How a replay flies: the replay's step control, through the ground and past any spin decay,
/// so that the misfit stays a smooth function of the coefficients.
SimulationSettings replay_simulation(const ReplaySettings& settings, double duration_s);

/// Eq. 8 of one replayed flight against its record, and the misfit its stated uncertainty
/// alone would give.
FlightMisfit misfit_of(const RecordedFlight& flight, const ReplayedFlight& replay,
                       const MisfitWeights& weights);

/// The terms of eq. 8 as residuals whose squares sum to the flight's misfit: per compared
/// snapshot sqrt(w_height) dh, then sqrt(w_linear) dv and sqrt(w_angular) domega for each
/// measured component. A snapshot the replay did not reach gives residuals of the same count
/// whose squares sum to the misfit_of penalty, so the vector's length never changes.
std::vector<double> residuals_of(const RecordedFlight& flight, const ReplayedFlight& replay,
                                 const MisfitWeights& weights);

}  // namespace bamboo
