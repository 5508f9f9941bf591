// Spin and flight quality optimisation (paper 6.2): gradient descent on C_total (eq. 11).
//
// Variables u = (l / l_orig, Phi^1..Phi^n, Theta^1..Theta^n); the wing height follows the
// stick, h = (h_0 / l_0) l, and the scales stay fixed (paper 6.2). The descent itself
// (central differences, halving line search, the cost never increases) is in
// optimize/search.cpp; a candidate must also be buildable (within_bounds) and keep the stick
// nearest the largest or smallest principal axis, which the alignment of 6.1 established.
#include <algorithm>
#include <cmath>

#include "bamboo/optimize.h"
#include "optimize/search.h"

namespace bamboo {
namespace {

class QualityProblem {
 public:
  QualityProblem(const Design& start, const Design& original, const CoefficientTable& table,
                 const OptimizeSettings& settings)
      : start_(start),
        original_(original),
        table_(table),
        settings_(settings),
        height_ratio_(start.wing_height_m / start.stick.length_m) {
    const OptimizeBounds& b = settings.bounds;
    const double l0 = original.stick.length_m;
    const double ratio0 = start.stick.length_m / l0;
    lower_.push_back(std::min(std::max(b.stick_ratio_min, b.stick_length_min_m / l0), ratio0));
    upper_.push_back(std::max(std::min(b.stick_ratio_max, b.stick_length_max_m / l0), ratio0));
    for (const Wing& w : original.wings) {
      lower_.push_back(w.mounting_direction_rad - b.mounting_direction_change_max_rad);
      upper_.push_back(w.mounting_direction_rad + b.mounting_direction_change_max_rad);
    }
    for (const Wing& w : original.wings) {
      lower_.push_back(std::min(b.mounting_angle_min_rad, w.mounting_angle_rad));
      upper_.push_back(std::max(b.mounting_angle_max_rad, w.mounting_angle_rad));
    }
  }

  std::vector<double> variables(const Design& d) const {
    std::vector<double> u{d.stick.length_m / original_.stick.length_m};
    for (const Wing& w : d.wings) u.push_back(w.mounting_direction_rad);
    for (const Wing& w : d.wings) u.push_back(w.mounting_angle_rad);
    return u;
  }

  Design design(const std::vector<double>& u) const {
    Design d = start_;
    const std::size_t n = d.wings.size();
    d.stick.length_m = u[0] * original_.stick.length_m;
    d.wing_height_m = height_ratio_ * d.stick.length_m;
    for (std::size_t j = 0; j < n; ++j) {
      d.wings[j].mounting_direction_rad = u[1 + j];
      d.wings[j].mounting_angle_rad = u[1 + n + j];
    }
    return d;
  }

  double cost(const std::vector<double>& u) const {
    return cost_terms(design(u), start_, table_, settings_).total;
  }

  bool feasible(const std::vector<double>& u) const {
    const Design d = design(u);
    return within_bounds(d, original_, settings_.bounds) &&
           principal_axis_nearest_stick(mass_properties(d)) != 1;
  }

  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }

 private:
  const Design& start_;
  const Design& original_;
  const CoefficientTable& table_;
  const OptimizeSettings& settings_;
  double height_ratio_;
  std::vector<double> lower_, upper_;
};

}  // namespace

Design optimize_quality(const Design& design, const Design& original, const CoefficientTable& table,
                        const OptimizeSettings& settings, ProgressSink& progress,
                        StageRecord& record, bool* cancelled) {
  record.stage = "spin and flight quality";
  const QualityProblem problem(design, original, table, settings);
  SearchProblem search;
  search.start = problem.variables(design);
  search.lower = problem.lower();
  search.upper = problem.upper();
  search.cost = [&](const std::vector<double>& u) { return Evaluated{problem.cost(u)}; };
  search.feasible = [&](const std::vector<double>& u) { return problem.feasible(u); };
  search.report = [&](int iteration, int evaluations, double cost) {
    return progress.report(stage_progress(record.stage, iteration, evaluations, cost,
                                          iteration / double(settings.descent_max_iterations)));
  };
  SearchLimits limits;
  limits.max_iterations = settings.descent_max_iterations;
  limits.difference_step = settings.descent_difference_step;
  limits.tolerance = settings.descent_tolerance;
  const SearchOutcome outcome = gradient_descent(search, limits);

  return record_outcome(outcome, record, cancelled) ? problem.design(outcome.best) : design;
}

}  // namespace bamboo
