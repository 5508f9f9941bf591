// Progress and cancellation for long work (optimisation, fitting).
#pragma once

#include <string>

namespace bamboo {

/// What long work reports as it goes.
struct Progress {
  std::string stage;      // e.g. "translational alignment", "centre 3 of 8"
  int iteration = 0;      // within the stage
  int evaluations = 0;    // cost evaluations so far, all stages
  double cost = 0.0;      // best cost so far in this stage
  double fraction = 0.0;  // overall progress estimate in [0, 1]
  // the optimiser's flight goal: its best flight so far (has_flight false elsewhere)
  bool has_flight = false;
  double time_aloft_s = 0.0;
  double max_height_m = 0.0;
};

/// A stage's report; `fraction` as the caller estimates it.
inline Progress stage_progress(const std::string& stage, int iteration, int evaluations,
                               double cost, double fraction) {
  Progress p;
  p.stage = stage;
  p.iteration = iteration;
  p.evaluations = evaluations;
  p.cost = cost;
  p.fraction = fraction;
  return p;
}

/// Receives progress; returning false asks the work to stop and return its best so far.
class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  virtual bool report(const Progress& progress) = 0;
};

/// A sink that never cancels and ignores reports.
class SilentProgress final : public ProgressSink {
 public:
  bool report(const Progress&) override { return true; }
};

}  // namespace bamboo
