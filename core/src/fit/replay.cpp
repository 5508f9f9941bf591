// Replaying recorded flights for the misfit of paper 5.3 (eq. 8), many times per fit.
#include "fit/replay.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "bamboo/io.h"

namespace bamboo {
namespace {

// a flight that diverged or ran out of samples: far worse than any fit, but finite for COBYLA
constexpr double kIncompleteSnapshotMisfit = 1.0e4;

}  // namespace

ReplaySet::ReplaySet(const std::vector<RecordedFlight>& flights, const FitOptions& options)
    : flights_(flights), options_(options), pool_(options.threads) {
  if (options_.replay.inflow) wake_table_.emplace(options_.prior);
  // one FlightModel per distinct design: the two flights of a training copter share it
  std::map<std::string, std::size_t> by_design;
  for (const RecordedFlight& flight : flights_) {
    const std::string key = write_design_json(flight.design);
    auto it = by_design.find(key);
    if (it == by_design.end()) {
      it = by_design.emplace(key, models_.size()).first;
      models_.push_back(make_flight_model(flight.design, options_.replay.elements_per_wing));
    }
    model_index_.push_back(it->second);
  }
  // simulated time times elements is the work per flight
  order_.resize(flights_.size());
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  auto work = [this](std::size_t i) {
    const auto& s = flights_[i].snapshots;
    return (s.back().t_s - s.front().t_s) *
           static_cast<double>(model_of(i).elements.area_m2.size());
  };
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return work(a) > work(b); });
}

std::vector<FlightMisfit> ReplaySet::misfits(const CoefficientTable& coefficients,
                                             std::vector<double>* residuals) {
  std::vector<FlightMisfit> out(flights_.size());
  std::vector<std::vector<double>> parts(residuals ? flights_.size() : 0);
  pool_.run(flights_.size(), [&](std::size_t k) {
    const std::size_t i = order_[k];
    const ReplayedFlight replay =
        replay_flight(flights_[i], model_of(i), coefficients, options_.replay);
    out[i] = misfit_of(flights_[i], replay, options_.weights);
    if (residuals) parts[i] = residuals_of(flights_[i], replay, options_.weights);
  });
  if (residuals) {
    residuals->clear();
    for (const std::vector<double>& p : parts)
      residuals->insert(residuals->end(), p.begin(), p.end());
  }
  return out;
}

std::vector<double> residuals_of(const RecordedFlight& flight, const ReplayedFlight& replay,
                                 const MisfitWeights& weights) {
  std::vector<double> out;
  const double wh = std::sqrt(weights.height_per_m2);
  const double wv = std::sqrt(weights.linear_per_m2_s2);
  const double ww = std::sqrt(weights.angular_s2);
  for (std::size_t i = 1; i < flight.snapshots.size(); ++i) {
    const FlightSnapshot& recorded = flight.snapshots[i];
    const std::size_t first = out.size();
    const bool reached = i < replay.snapshots.size();
    const FlightSnapshot& simulated = reached ? replay.snapshots[i] : recorded;
    out.push_back(wh * (simulated.height_m - recorded.height_m));
    for (int c = 0; c < 3; ++c) {
      if (recorded.velocity_known[c])
        out.push_back(wv * (simulated.velocity_m_s[c] - recorded.velocity_m_s[c]));
    }
    for (int c = 0; c < 3; ++c) {
      if (recorded.omega_known[c])
        out.push_back(ww * (simulated.omega_rad_s[c] - recorded.omega_rad_s[c]));
    }
    if (!reached) {
      const double share = std::sqrt(kIncompleteSnapshotMisfit / double(out.size() - first));
      std::fill(out.begin() + std::ptrdiff_t(first), out.end(), share);
    }
  }
  return out;
}

FlightMisfit misfit_of(const RecordedFlight& flight, const ReplayedFlight& replay,
                       const MisfitWeights& weights) {
  FlightMisfit out;
  out.name = flight.name;
  const MeasurementUncertainty& u = flight.uncertainty;
  for (std::size_t i = 1; i < flight.snapshots.size(); ++i) {
    const FlightSnapshot& recorded = flight.snapshots[i];
    const double m = i < replay.snapshots.size()
                         ? snapshot_misfit(replay.snapshots[i], recorded, weights)
                         : kIncompleteSnapshotMisfit;
    out.snapshot_misfit.push_back(m);
    out.misfit += m;
    if (u.given) {
      // expected value of eq. 8 when only the measurement noise differs
      const auto known = [](const std::array<bool, 3>& k) {
        return double(k[0]) + double(k[1]) + double(k[2]);
      };
      out.noise_level +=
          weights.height_per_m2 * u.height_m * u.height_m +
          weights.linear_per_m2_s2 * known(recorded.velocity_known) * u.velocity_m_s *
              u.velocity_m_s +
          weights.angular_s2 * known(recorded.omega_known) * u.omega_rad_s * u.omega_rad_s;
    }
  }
  return out;
}

}  // namespace bamboo
