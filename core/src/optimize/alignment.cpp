// Spin-axis alignment (paper 6.1), run once before the quality optimisation.
//
// 6.1.1 translational: min over {Phi^j}, {s^j} of  w_center C_center + w_preserve C_preserve
//   (eq. 10; s^j from the user's own scales, see scale_preserve_cost), C_center the distance of the
//   centre of mass from the stick axis, with COBYLA [Pow98] from NLopt. The distance term is an
//   exact penalty (w_center is far above what balancing costs in scale changes), so eq. 10's
//   minimiser is the smallest scale change that puts the centre of mass on the axis. COBYLA's
//   linear models cannot follow the V-shaped valley of a distance, so it also gets that as two
//   smooth equality constraints, com_x = com_z = 0; the objective and the recorded cost stay
//   eq. 10. Candidates outside the buildable bounds get a cost above the start so COBYLA backs off;
//   only buildable candidates can become the result.
// 6.1.2 angular: when the principal axis nearest the stick is the intermediate one (I_b),
//   breadth-first search over a grid of stick length l and wing height h, starting at the
//   user's values, for the nearest configuration whose stick is nearest the largest (I_a) or
//   the smallest (I_c) principal axis [BWBSH14, HG01], with a margin between its moment and
//   I_b so that the quality stage starts from a clear spin axis, not from the border. The
//   stage's cost is the angle between the stick and the nearer of those two axes.
#include <algorithm>
#include <cmath>
#include <deque>
#include <set>
#include <utility>

#include "bamboo/optimize.h"
#include "numerics/nlopt_handle.h"

namespace bamboo {
namespace {

constexpr double kInfeasiblePenalty = 1.0e3;  // added to the starting cost, eq. 10 units
constexpr int kReportEvery = 10;              // COBYLA evaluations between progress reports
constexpr double kCenterConstraintTol_mm = 1e-4;

struct TranslationProblem {
  const Design* start = nullptr;
  const OptimizeSettings* settings = nullptr;
  ProgressSink* progress = nullptr;
  StageRecord* record = nullptr;
  NloptHandle* opt = nullptr;
  double start_cost = 0.0;
  std::vector<double> best_x;
  double best_cost = HUGE_VAL;
  bool cancelled = false;
};

// x = (Phi^1..Phi^n, s^1..s^n)
Design translation_design(const Design& start, const double* x) {
  Design d = start;
  const std::size_t n = d.wings.size();
  for (std::size_t j = 0; j < n; ++j) {
    d.wings[j].mounting_direction_rad = x[j];
    d.wings[j].scale = x[n + j];
  }
  return d;
}

double translation_objective(TranslationProblem& p, const double* x) {
  const Design d = translation_design(*p.start, x);
  double cost = translational_alignment_cost(d, *p.start, p.settings->weights);
  if (within_bounds(d, *p.start, p.settings->bounds)) {
    if (cost < p.best_cost) {
      p.best_cost = cost;
      p.best_x.assign(x, x + 2 * d.wings.size());
    }
  } else {
    cost = p.start_cost + kInfeasiblePenalty + cost;
  }
  StageRecord& r = *p.record;
  ++r.evaluations;
  r.costs.push_back(p.best_cost);
  if (r.evaluations % kReportEvery == 0) {
    const double fraction =
        std::min(1.0, r.evaluations / double(p.settings->translational_max_evaluations));
    if (!p.progress->report(
            stage_progress(r.stage, r.evaluations, r.evaluations, p.best_cost, fraction))) {
      p.cancelled = true;
      p.opt->stop();
    }
  }
  return cost;
}

// com_x and com_z in millimetres, which COBYLA keeps at zero
void center_constraint(const TranslationProblem& p, double* result, const double* x) {
  const Eigen::Vector3d com = mass_properties(translation_design(*p.start, x)).center_of_mass_m;
  result[0] = 1000.0 * com.x();
  result[1] = 1000.0 * com.z();
}

// the stick is nearest I_a or I_c, and that moment is clear of I_b by the margin
bool clear_spin_axis(const MassProperties& props, double margin) {
  const Eigen::Vector3d& I = props.principal_moments_kg_m2;
  const int axis = principal_axis_nearest_stick(props);
  if (axis == 0) return I[0] >= (1.0 + margin) * I[1];
  if (axis == 2) return I[1] >= (1.0 + margin) * I[2];
  return false;
}

// the angle between the stick and the nearer of the largest and smallest principal axes
double allowed_axis_angle_rad(const MassProperties& props) {
  return std::min(stick_angle_to_axis_rad(props, 0), stick_angle_to_axis_rad(props, 2));
}

}  // namespace

Design align_translation(const Design& design, const OptimizeSettings& settings,
                         ProgressSink& progress, StageRecord& record, bool* cancelled) {
  record.stage = "translational alignment";
  const std::size_t n = design.wings.size();
  TranslationProblem p;
  p.start = &design;
  p.settings = &settings;
  p.progress = &progress;
  p.record = &record;
  p.start_cost = translational_alignment_cost(design, design, settings.weights);
  p.best_cost = p.start_cost;
  record.costs = {p.start_cost};
  if (n == 0) return design;

  std::vector<double> x(2 * n), lower(2 * n), upper(2 * n), step(2 * n);
  const OptimizeBounds& b = settings.bounds;
  for (std::size_t j = 0; j < n; ++j) {
    const Wing& w = design.wings[j];
    x[j] = w.mounting_direction_rad;
    lower[j] = x[j] - b.mounting_direction_change_max_rad;
    upper[j] = x[j] + b.mounting_direction_change_max_rad;
    step[j] = deg_to_rad(5.0);
    x[n + j] = w.scale;
    lower[n + j] = std::min(b.scale_min, w.scale);
    upper[n + j] = std::max(b.scale_max, w.scale);
    step[n + j] = 0.05 * w.scale;
  }
  p.best_x = x;

  // COBYLA's linear models stall in the sharp valley of C_center (a distance, not a square);
  // a fresh start from the best point so far, with fresh trust-region steps, goes on
  for (int run = 0; run < settings.translational_restarts && !p.cancelled; ++run) {
    const double run_start = p.best_cost;
    const int budget = settings.translational_max_evaluations - record.evaluations;
    if (budget <= 0) break;
    x = p.best_x;
    NloptHandle opt(NLOPT_LN_COBYLA, static_cast<unsigned>(2 * n));
    p.opt = &opt;
    opt.set_min_objective([&p](const double* u) { return translation_objective(p, u); });
    opt.set_bounds(lower, upper);
    nlopt_set_initial_step(opt.get(), step.data());
    const double tol[2] = {kCenterConstraintTol_mm, kCenterConstraintTol_mm};
    opt.add_equality_constraints(
        2, [&p](double* result, const double* u) { center_constraint(p, result, u); }, tol);
    nlopt_set_maxeval(opt.get(), budget);
    nlopt_set_xtol_abs1(opt.get(), 1e-9);
    nlopt_set_ftol_abs(opt.get(), 1e-10);
    opt.optimize(x, nullptr);  // the best buildable point is kept in p
    p.opt = nullptr;
    if (!(p.best_cost < run_start - 1e-9)) break;
  }

  if (cancelled && p.cancelled) *cancelled = true;
  record.changed = p.best_cost < p.start_cost;
  return record.changed ? translation_design(design, p.best_x.data()) : design;
}

Design align_angular(const Design& design, const OptimizeSettings& settings, ProgressSink& progress,
                     StageRecord& record, bool* cancelled) {
  record.stage = "angular alignment";
  const MassProperties start_props = mass_properties(design);
  const double start_angle = allowed_axis_angle_rad(start_props);
  record.costs = {start_angle};
  record.evaluations = 1;
  // nothing to be done unless the stick is nearest the intermediate axis (paper 6.1.2)
  if (principal_axis_nearest_stick(start_props) != 1) return design;

  // grid node (i, k): l = l0 + i step, h = h0 + k step; layer by layer from (0, 0)
  const double step = settings.angular_step_m;
  auto candidate = [&](std::pair<int, int> node) {
    Design d = design;
    d.stick.length_m += node.first * step;
    d.wing_height_m += node.second * step;
    return d;
  };
  std::set<std::pair<int, int>> seen{{0, 0}};
  std::deque<std::pair<int, int>> layer{{0, 0}};
  const Design* chosen = nullptr;
  Design best;
  double best_angle = start_angle;
  int layer_index = 0;
  while (!layer.empty() && !chosen && record.evaluations < settings.angular_max_nodes) {
    std::deque<std::pair<int, int>> next;
    for (const auto& node : layer) {
      constexpr int kMoves[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
      for (const auto& move : kMoves) {
        const std::pair<int, int> to{node.first + move[0], node.second + move[1]};
        if (!seen.insert(to).second) continue;
        const Design d = candidate(to);
        if (!within_bounds(d, design, settings.bounds)) continue;
        ++record.evaluations;
        next.push_back(to);
        const MassProperties props = mass_properties(d);
        const double angle = allowed_axis_angle_rad(props);
        // of this layer's nodes whose stick is nearest I_a or I_c, the best aligned one
        if (clear_spin_axis(props, settings.angular_moment_margin) && angle < best_angle) {
          best_angle = angle;
          best = d;
          chosen = &best;
        }
      }
    }
    layer = std::move(next);
    ++layer_index;

    const double fraction = std::min(1.0, record.evaluations / double(settings.angular_max_nodes));
    if (!progress.report(
            stage_progress(record.stage, layer_index, record.evaluations, best_angle, fraction))) {
      if (cancelled) *cancelled = true;
      break;
    }
  }
  record.costs.push_back(best_angle);
  record.changed = chosen != nullptr;
  return chosen ? best : design;
}

}  // namespace bamboo
