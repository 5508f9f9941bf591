// The greedy RBF fit of paper 5.3 (eqs. 7-8).
//
//   minimise  sum_f C_diff(f_sim(c), f_rec)  over the weights (wd_k, wl_k) of the centres k
//   c = c_prior + RBF (FitOptions::correct_prior; the paper fits c = RBF from zero)
//   k_0 = mean (alpha, Re) of every wing element at every snapshot of every training flight
//   k_n = (alpha, Re) of a wing element at the worst-fitted snapshot under centres k_0..k_n-1;
//         where the paper takes an arbitrary element, we take the one with the largest dynamic
//         load 1/2 rho |v|^2 A among those at least half a kernel width from the centres so far
//         and their ghosts (failing that, 0.3 kernel widths; failing that, the next-worst
//         snapshot): the slow elements near the stick hardly move the misfit, a centre next to
//         another only makes the weights ill-conditioned, and one forced a whole kernel width
//         away lands where the flights carry almost no load and its weights go astray
// Each stage starts from the previous optimum with the new centre's weights at zero (so a stage
// never ends worse than the one before), takes one Levenberg-Marquardt step on the residuals of
// eq. 8 (the new weights start from what the model so far leaves unexplained), then COBYLA
// re-optimises all weights with first steps scaled by the same Jacobian. Every evaluation uses
// one table grid, fixed for the fit, so the cost is a smooth function of the weights. On the
// prior the weights are a correction of either sign (the model keeps c_d >= 0); from zero the
// drag weights are kept >= 0. Both within a box.
#include <nlopt.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <string>

#include "bamboo/error.h"
#include "bamboo/fit.h"
#include "fit/replay.h"
#include "numerics/nlopt_handle.h"

namespace bamboo {
namespace {

constexpr double kNewCenterDistance = 0.5;  // weighted (alpha, Re) distance: phi = exp(-1/4) apart
constexpr double kMinCenterDistance =
    0.3;  // closer, a centre only makes the weights ill-conditioned
constexpr double kOldWeightStepShare = 0.25;  // old weights are near their optimum already
constexpr double kBadObjective = 1e8;         // stands in for a non-finite total
constexpr double kJacobianStep = 0.02;        // forward difference on a weight (c changes by ~0.02)
constexpr double kDampings[] = {1e-3, 1e-1, 1.0};  // Levenberg-Marquardt, tried in turn
constexpr double kStepCostShare = 0.1;             // COBYLA's first steps raise the cost by ~10%
constexpr double kMinStep = 1e-3;                  // nor smaller than this on a weight

struct DataRange {
  double mean_alpha_rad = 0.0;
  double mean_reynolds = 0.0;
  double reynolds_min = std::numeric_limits<double>::infinity();
  double reynolds_max = 0.0;
};

DataRange data_range(const ReplaySet& set) {
  DataRange range;
  double count = 0.0;
  for (std::size_t f = 0; f < set.flights().size(); ++f) {
    const RecordedFlight& flight = set.flights()[f];
    for (std::size_t i = 0; i < flight.snapshots.size(); ++i) {
      for (const FlowSample& s : snapshot_flow_samples(flight, set.model_of(f), static_cast<int>(i),
                                                       set.wake_coefficients())) {
        range.mean_alpha_rad += s.alpha_rad;
        range.mean_reynolds += s.reynolds;
        range.reynolds_min = std::min(range.reynolds_min, s.reynolds);
        range.reynolds_max = std::max(range.reynolds_max, s.reynolds);
        count += 1.0;
      }
    }
  }
  if (count == 0.0)
    throw InputError("flights: no wing element meets any air at the snapshots (no spin, no speed)");
  range.mean_alpha_rad /= count;
  range.mean_reynolds /= count;
  range.reynolds_max = std::max(range.reynolds_max, 1.01 * range.reynolds_min);
  return range;
}

// weighted distance of paper 5.1 from (alpha, Re) to the nearest centre or ghost
double distance_to_centers(const RbfModel& rbf, const FlowSample& s) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const RbfCenter& k : rbf.centers) {
    const double dr = rbf.reynolds_weight * (s.reynolds - k.reynolds);
    for (const double alpha_k : {k.alpha_rad, -k.alpha_rad}) {
      const double da = rbf.alpha_weight_per_rad * (s.alpha_rad - alpha_k);
      nearest = std::min(nearest, std::sqrt(da * da + dr * dr));
    }
  }
  return nearest;
}

// the next centre: an element of the worst-fitted snapshot, the one carrying the largest load
// among those half a kernel width from every centre; failing that, among those not next to one
bool next_center(const ReplaySet& set, const std::vector<FlightMisfit>& misfits,
                 const RbfModel& rbf, RbfCenter& center) {
  struct Candidate {
    double misfit;
    std::size_t flight, snapshot;
  };
  std::vector<Candidate> snapshots;
  for (std::size_t f = 0; f < misfits.size(); ++f) {
    for (std::size_t i = 0; i < misfits[f].snapshot_misfit.size(); ++i) {
      snapshots.push_back({misfits[f].snapshot_misfit[i], f, i + 1});
    }
  }
  std::stable_sort(snapshots.begin(), snapshots.end(),
                   [](const Candidate& a, const Candidate& b) { return a.misfit > b.misfit; });
  for (const double min_distance : {kNewCenterDistance, kMinCenterDistance}) {
    for (const Candidate& c : snapshots) {
      const RecordedFlight& flight = set.flights()[c.flight];
      double best_load = -1.0;
      for (const FlowSample& s :
           snapshot_flow_samples(flight, set.model_of(c.flight), static_cast<int>(c.snapshot),
                                 set.wake_coefficients())) {
        if (s.load_N > best_load && distance_to_centers(rbf, s) >= min_distance) {
          best_load = s.load_N;
          center = RbfCenter{s.alpha_rad, s.reynolds, 0.0, 0.0};
        }
      }
      if (best_load >= 0.0) return true;
    }
  }
  return false;
}

void set_weights(RbfModel& rbf, const std::vector<double>& x) {
  for (std::size_t k = 0; k < rbf.centers.size(); ++k) {
    rbf.centers[k].cd_weight = x[2 * k];
    rbf.centers[k].cl_weight = x[2 * k + 1];
  }
}

// The fit's table grid, fixed for the whole fit: an adaptive grid re-chosen for every trial
// model would make the cost jump between nearby weights. The prior's own adaptive grid, and
// at least 1 degree by 1/128 of the Re range, which holds the Gaussians of paper 5.1 to well
// within kCoefficientTableTol for weights of a few units.
struct Grid {
  int alpha_intervals = 90;
  int reynolds_intervals = 128;
};

Grid fit_grid(const AeroModel& model_without_centers) {
  const CoefficientTable prior(model_without_centers);
  Grid grid;
  grid.alpha_intervals = std::max(grid.alpha_intervals, prior.alpha_count() - 1);
  grid.reynolds_intervals = std::max(grid.reynolds_intervals, prior.reynolds_count() - 1);
  return grid;
}

// Every cost evaluation of the fit goes through here: it replays the flights, keeps the best
// point of the stage and reports progress; a false from the sink sets `cancelled`.
class Evaluator {
 public:
  Evaluator(ReplaySet& set, Grid grid, ProgressSink& progress, int& evaluations, int budget_total)
      : set_(set),
        grid_(grid),
        progress_(progress),
        evaluations_(evaluations),
        budget_total_(budget_total) {}

  void begin_stage(const std::string& name, const AeroModel& model, int budget_before) {
    model_ = model;
    stage_ = name;
    budget_before_ = budget_before;
    stage_evaluations = 0;
    best = std::numeric_limits<double>::infinity();
    best_x.clear();
    best_misfits.clear();
  }

  CoefficientTable table(const std::vector<double>& x) {
    set_weights(model_.rbf, x);
    return CoefficientTable(model_, grid_.alpha_intervals, grid_.reynolds_intervals);
  }

  double cost(const std::vector<double>& x, std::vector<double>* residuals = nullptr) {
    std::vector<FlightMisfit> misfits = set_.misfits(table(x), residuals);
    double c = total_misfit(misfits);
    if (!std::isfinite(c)) c = kBadObjective;
    ++evaluations_;
    ++stage_evaluations;
    if (c < best) {
      best = c;
      best_x = x;
      best_misfits = std::move(misfits);
    }
    const double fraction =
        std::min(1.0, double(budget_before_ + stage_evaluations) / budget_total_);
    if (!progress_.report(stage_progress(stage_, stage_evaluations, evaluations_, best, fraction)))
      cancelled = true;
    return c;
  }

  bool cancelled = false;
  int stage_evaluations = 0;
  double best = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;
  std::vector<FlightMisfit> best_misfits;

 private:
  ReplaySet& set_;
  Grid grid_;
  ProgressSink& progress_;
  int& evaluations_;
  int budget_total_;
  int budget_before_ = 0;
  AeroModel model_;
  std::string stage_;
};

// A damped Gauss-Newton (Levenberg-Marquardt) step from x on the residuals of eq. 8, with a
// forward-difference Jacobian: the new centre's weights start from what the model so far
// leaves unexplained instead of from zero, and the old ones follow. Returns the COBYLA step
// of each weight: the change that alone would raise the cost by kStepCostShare, from the
// Jacobian (so weights the flights barely feel get large steps, sensitive ones small).
std::vector<double> residual_start(Evaluator& ev, std::vector<double>& x,
                                   const std::vector<double>& lower,
                                   const std::vector<double>& upper, double max_step) {
  const std::size_t n = x.size();
  std::vector<double> steps(n, max_step);
  std::vector<double> r0;
  const double c0 = ev.cost(x, &r0);
  if (ev.cancelled || c0 >= kBadObjective) return steps;
  Eigen::MatrixXd jacobian(r0.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<double> xi = x;
    const double h = x[i] + kJacobianStep <= upper[i] ? kJacobianStep : -kJacobianStep;
    xi[i] += h;
    std::vector<double> ri;
    ev.cost(xi, &ri);
    if (ev.cancelled) return steps;
    for (std::size_t j = 0; j < r0.size(); ++j)
      jacobian(Eigen::Index(j), Eigen::Index(i)) = (ri[j] - r0[j]) / h;
  }
  const Eigen::Map<const Eigen::VectorXd> r(r0.data(), Eigen::Index(r0.size()));
  const Eigen::MatrixXd jtj = jacobian.transpose() * jacobian;
  const Eigen::VectorXd gradient = jacobian.transpose() * r;
  double cost = c0;
  for (const double damping : kDampings) {
    Eigen::MatrixXd a = jtj;
    for (Eigen::Index i = 0; i < a.rows(); ++i) a(i, i) += damping * jtj(i, i) + 1e-12;
    const Eigen::VectorXd delta = a.ldlt().solve(-gradient);
    std::vector<double> trial = x;
    for (std::size_t i = 0; i < n; ++i)
      trial[i] = std::clamp(x[i] + delta[Eigen::Index(i)], lower[i], upper[i]);
    const double c = ev.cost(trial);
    if (ev.cancelled) return steps;
    if (c < cost) {
      x = trial;
      cost = c;
      break;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double curvature = jtj(Eigen::Index(i), Eigen::Index(i));
    if (curvature > 0.0) {
      steps[i] = std::clamp(std::sqrt(kStepCostShare * cost / curvature), kMinStep, max_step);
    }
  }
  return steps;
}

int stage_budget(const FitOptions& options, int centers) {
  return std::max(options.min_evaluations_per_stage, options.evaluations_per_weight * 2 * centers);
}

int start_budget(const FitOptions& options, int centers) {
  return options.residual_start ? 2 * centers + 1 + int(std::size(kDampings)) : 0;
}

void check_fit_inputs(const std::vector<RecordedFlight>& training, const FitOptions& options) {
  if (training.empty()) throw InputError("flights: no training flights");
  if (options.centers < 1 || options.centers > 64)
    throw InputError("--centers: must be within 1..64");
  if (options.correct_prior && options.prior.kind != AeroModel::Kind::RevolvingPlate) {
    throw InputError("prior: must be a revolving-plate model");
  }
}

// the RBF model the fit fills in, still without centres
AeroModel model_to_fit(const FitOptions& options, const DataRange& range) {
  AeroModel model;
  model.kind = AeroModel::Kind::Rbf;
  model.name = "RBF fitted to recorded flights (bamboo fit)";
  model.rbf.alpha_weight_per_rad = options.alpha_weight_per_rad;
  model.rbf.reynolds_weight = options.reynolds_weight;
  if (options.correct_prior) {
    // a correction on the prior, over the Re range the prior is valid for
    model.rbf_on_plate = true;
    model.plate = options.prior.plate;
    model.reynolds_min = options.prior.reynolds_min;
    model.reynolds_max = options.prior.reynolds_max;
  } else {
    model.reynolds_min = range.reynolds_min;  // the range the data covers
    model.reynolds_max = range.reynolds_max;
  }
  return model;
}

// One stage's search over all weights x (the k-th centre's last): the residual start, then
// COBYLA from the best point so far; the evaluator keeps the stage's best.
void fit_stage_weights(Evaluator& ev, std::vector<double>& x, const FitOptions& options, int k) {
  // the box: on a prior the drag weights are a correction of either sign (c_d is kept >= 0
  // by the model); from zero they stay >= 0, so c_d >= 0 everywhere: the air never pushes a
  // wing forward, the flight cannot gain energy from it and no replay runs away
  const unsigned n = static_cast<unsigned>(x.size());
  std::vector<double> lower(n, -options.weight_bound);
  const std::vector<double> upper(n, options.weight_bound);
  if (!options.correct_prior) {
    for (unsigned i = 0; i < n; i += 2) lower[i] = 0.0;
  }
  std::vector<double> step(n, kOldWeightStepShare * options.initial_step);
  step[n - 2] = step[n - 1] = options.initial_step;
  if (options.residual_start) step = residual_start(ev, x, lower, upper, options.initial_step);
  if (ev.cancelled) return;

  NloptHandle opt(NLOPT_LN_COBYLA, n);
  opt.set_bounds(lower, upper);
  nlopt_set_initial_step(opt.get(), step.data());
  nlopt_set_ftol_rel(opt.get(), options.tolerance);
  nlopt_set_maxeval(opt.get(), stage_budget(options, k));
  opt.set_min_objective([&](const double* u) {
    const double cost = ev.cost(std::vector<double>(u, u + n));
    if (ev.cancelled) opt.stop();
    return cost;
  });
  std::vector<double> start = ev.best_x.empty() ? x : ev.best_x;
  opt.optimize(start, nullptr);  // rethrows what a cost evaluation threw
}

// what a finished stage of k centres leaves: its misfits, and the held-out flights' under it
FitStage stage_record(const Evaluator& ev, const AeroModel& model, int k, int evaluations,
                      ReplaySet* held_out, const Grid& grid) {
  FitStage record;
  record.centers = k;
  record.training_misfit = ev.best;
  record.evaluations = evaluations;
  record.model = model;
  if (held_out) {
    record.validation_misfit = total_misfit(
        held_out->misfits(CoefficientTable(model, grid.alpha_intervals, grid.reynolds_intervals)));
  }
  return record;
}

}  // namespace

FitResult fit_aero(const std::vector<RecordedFlight>& training, const FitOptions& options,
                   ProgressSink& progress, const std::vector<RecordedFlight>& validation) {
  check_fit_inputs(training, options);
  ReplaySet set(training, options);
  std::unique_ptr<ReplaySet> held_out;
  if (!validation.empty()) held_out = std::make_unique<ReplaySet>(validation, options);

  const DataRange range = data_range(set);
  AeroModel model = model_to_fit(options, range);
  const Grid grid = fit_grid(model);
  int budget_total = 0;
  for (int k = 1; k <= options.centers; ++k)
    budget_total += start_budget(options, k) + stage_budget(options, k);

  FitResult result;
  result.model = model;
  Evaluator ev(set, grid, progress, result.evaluations, budget_total);
  std::vector<double> x;
  std::vector<FlightMisfit> misfits;
  int budget_before = 0;
  for (int k = 1; k <= options.centers; ++k) {
    // place the k-th centre
    RbfCenter center{range.mean_alpha_rad, range.mean_reynolds, 0.0, 0.0};
    if (k > 1 && !next_center(set, misfits, model.rbf, center)) break;  // every element is covered
    model.rbf.centers.push_back(center);
    x.push_back(0.0);
    x.push_back(0.0);
    ev.begin_stage("centre " + std::to_string(k) + " of " + std::to_string(options.centers), model,
                   budget_before);
    fit_stage_weights(ev, x, options, k);
    budget_before += start_budget(options, k) + stage_budget(options, k);
    if (ev.best_x.empty()) {  // cancelled before the first evaluation
      model.rbf.centers.pop_back();
      result.cancelled = true;
      break;
    }

    // keep the best point of the stage
    x = ev.best_x;
    misfits = ev.best_misfits;
    set_weights(model.rbf, x);
    result.stages.push_back(stage_record(ev, model, k, result.evaluations, held_out.get(), grid));
    result.model = model;
    if (ev.cancelled) {
      result.cancelled = true;
      break;
    }
  }
  return result;
}

}  // namespace bamboo
