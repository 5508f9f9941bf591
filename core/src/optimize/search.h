// Box-bounded searches shared by the quality stages (paper 6.2 and the flight goal): the
// gradient descent with central differences and a halving line search, and NLopt's
// derivative-free BOBYQA and COBYLA. Each keeps the best feasible point it has evaluated,
// so the recorded cost never increases from one accepted iterate to the next.
#pragma once

#include <functional>
#include <vector>

#include "bamboo/optimize.h"

namespace bamboo {

/// One cost evaluation; only an acceptable point may become an accepted iterate.
struct Evaluated {
  double cost = 0.0;
  bool acceptable = true;
};

struct SearchProblem {
  std::vector<double> start, lower, upper;  // start inside [lower, upper]
  std::vector<double> initial_step;         // first trust-region radius per variable (NLopt)
  std::function<Evaluated(const std::vector<double>&)> cost;
  // a point that may be evaluated at all (bounds the box cannot express)
  std::function<bool(const std::vector<double>&)> feasible;
  // after each iteration (descent) or evaluation (NLopt); false cancels
  std::function<bool(int iteration, int evaluations, double best_cost)> report;
};

struct SearchLimits {
  int max_iterations = 60;        // descent iterations
  int max_evaluations = 1000;     // cost evaluations, any method
  double difference_step = 1e-5;  // central differences, in the problem's variables
  double tolerance = 1e-9;        // stop when an iteration gains less than this
};

struct SearchOutcome {
  std::vector<double> best;
  std::vector<double> costs;  // best cost after each iteration; costs[0] is the start's
  int evaluations = 0;
  bool cancelled = false;
};

/// Projected gradient descent (central differences, Armijo backtracking by halving).
SearchOutcome gradient_descent(const SearchProblem& problem, const SearchLimits& limits);

/// NLopt's BOBYQA or COBYLA from problem.start; infeasible points are given a cost above
/// the start's so the method backs off, and only feasible points become the result.
SearchOutcome nlopt_search(const SearchProblem& problem, FlightSearch method,
                           const SearchLimits& limits);

/// Copies the search's costs and evaluations into a stage's record and passes a cancel on;
/// sets and returns record.changed (the search gained).
bool record_outcome(const SearchOutcome& outcome, StageRecord& record, bool* cancelled);

}  // namespace bamboo
