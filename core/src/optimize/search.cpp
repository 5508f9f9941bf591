// The searches of optimize/search.h.
//
// Gradient descent. Each iteration:
//   g_i = (C(u + eps e_i) - C(u - eps e_i)) / (2 eps)          (numerical derivative)
//   u'  = P(u - t g)                                           (P: clamp to the box bounds)
// with a backtracking line search on t (halving, Armijo condition
//   C(u') <= C(u) - 1e-4 g.(u - u')), so the cost never increases; a candidate must also be
// feasible. The first trial step moves no variable by more than kFirstStep; later ones start
// from twice the last accepted step.
// NLopt (BOBYQA: quadratic models in a trust region, Powell 2009; COBYLA: linear models,
// Powell 1994). Both are derivative-free, which suits a cost that is one simulated flight.
#include "optimize/search.h"

#include <algorithm>
#include <cmath>

#include "numerics/nlopt_handle.h"

namespace bamboo {
namespace {

constexpr double kFirstStep = 0.05;  // in the problem's variables
constexpr double kArmijo = 1e-4;
constexpr int kMaxHalvings = 30;
constexpr double kInfeasiblePenalty = 1.0e3;  // added to the start's cost, so NLopt backs off

std::vector<double> project(const SearchProblem& p, std::vector<double> u) {
  for (std::size_t i = 0; i < u.size(); ++i) u[i] = std::clamp(u[i], p.lower[i], p.upper[i]);
  return u;
}

}  // namespace

SearchOutcome gradient_descent(const SearchProblem& p, const SearchLimits& limits) {
  SearchOutcome out;
  const auto cost = [&](const std::vector<double>& u) {
    ++out.evaluations;
    return p.cost(u);
  };
  const auto value = [&](const std::vector<double>& u) { return cost(u).cost; };
  std::vector<double> u = p.start;
  double c = cost(u).cost;
  out.costs = {c};
  out.best = u;
  if (u.empty() || !p.feasible(u)) return out;

  double step = 0.0;  // the last accepted step length t
  for (int iteration = 1; iteration <= limits.max_iterations; ++iteration) {
    // a gradient and at least one trial must fit in the budget
    if (out.evaluations + 2 * static_cast<int>(u.size()) + 1 > limits.max_evaluations) break;
    // central differences
    const double eps = limits.difference_step;
    std::vector<double> g(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      std::vector<double> plus = u, minus = u;
      plus[i] += eps;
      minus[i] -= eps;
      g[i] = (value(plus) - value(minus)) / (2.0 * eps);
    }
    double g_max = 0.0;
    for (double gi : g) g_max = std::max(g_max, std::abs(gi));
    if (!(g_max > 0.0) || !std::isfinite(g_max)) break;

    // backtracking line search along -g, projected onto the box
    double t = step > 0.0 ? std::min(2.0 * step, kFirstStep / g_max) : kFirstStep / g_max;
    bool accepted = false;
    double gained = 0.0;
    for (int k = 0; k < kMaxHalvings && !accepted && out.evaluations < limits.max_evaluations;
         ++k, t *= 0.5) {
      std::vector<double> trial(u.size());
      for (std::size_t i = 0; i < u.size(); ++i) trial[i] = u[i] - t * g[i];
      trial = project(p, trial);
      double decrease = 0.0;  // g . (u - trial)
      for (std::size_t i = 0; i < u.size(); ++i) decrease += g[i] * (u[i] - trial[i]);
      if (!(decrease > 0.0) || !p.feasible(trial)) continue;
      const Evaluated e = cost(trial);
      const double trial_cost = e.cost;
      if (e.acceptable && trial_cost <= c - kArmijo * decrease) {
        gained = c - trial_cost;
        u = trial;
        c = trial_cost;
        step = t;
        accepted = true;
      }
    }
    out.costs.push_back(c);
    if (!p.report(iteration, out.evaluations, c)) {
      out.cancelled = true;
      break;
    }
    if (!accepted || gained < limits.tolerance || out.evaluations >= limits.max_evaluations) break;
  }
  out.best = u;
  return out;
}

SearchOutcome nlopt_search(const SearchProblem& p, FlightSearch method,
                           const SearchLimits& limits) {
  SearchOutcome out;
  const std::size_t n = p.start.size();
  const double start_cost = p.cost(p.start).cost;
  out.evaluations = 1;
  out.costs = {start_cost};
  out.best = p.start;
  if (n == 0 || !p.feasible(p.start)) return out;

  double best = start_cost;
  NloptHandle opt(method == FlightSearch::kCobyla ? NLOPT_LN_COBYLA : NLOPT_LN_BOBYQA,
                  static_cast<unsigned>(n));
  opt.set_bounds(p.lower, p.upper);
  nlopt_set_initial_step(opt.get(), p.initial_step.data());
  nlopt_set_maxeval(opt.get(), std::max(1, limits.max_evaluations - 1));
  nlopt_set_ftol_abs(opt.get(), limits.tolerance);
  opt.set_min_objective([&](const double* x) {
    const std::vector<double> u(x, x + n);
    // an infeasible point costs no flight: it is refused before it is flown
    double c = start_cost + kInfeasiblePenalty;
    if (p.feasible(u)) {
      ++out.evaluations;
      const Evaluated e = p.cost(u);
      c = e.cost;
      if (e.acceptable && c < best) {
        best = c;
        out.best = u;
      }
    }
    out.costs.push_back(best);
    if (!p.report(static_cast<int>(out.costs.size() - 1), out.evaluations, best)) {
      out.cancelled = true;
      opt.stop();
    }
    return c;
  });
  std::vector<double> x = p.start;
  opt.optimize(x, nullptr);  // the best feasible point is kept in `out`
  return out;
}

bool record_outcome(const SearchOutcome& outcome, StageRecord& record, bool* cancelled) {
  record.costs = outcome.costs;
  record.evaluations = outcome.evaluations;
  if (outcome.cancelled && cancelled) *cancelled = true;
  record.changed = outcome.costs.back() < outcome.costs.front();
  return record.changed;
}

}  // namespace bamboo
