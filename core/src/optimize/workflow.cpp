// The optimisation workflow of paper 6, Figure 11: spin-axis alignment (6.1.1, 6.1.2), then
// the goal (the simulated flight, or the paper's spin and flight quality of 6.2), then one
// simulated flight of the design before and after (the design's launch: the file's own, else
// the paper's) as a check for the user. Progress fractions: the stages share [0, 1] in
// proportion to their typical run time.
#include <algorithm>

#include "bamboo/error.h"
#include "bamboo/optimize.h"

namespace bamboo {
namespace {

// Maps one stage's own progress (fraction in [0, 1], its own evaluation count) onto the
// whole workflow's.
class StageSink final : public ProgressSink {
 public:
  StageSink(ProgressSink& outer, double begin, double end, int evaluations_before)
      : outer_(outer), begin_(begin), end_(end), before_(evaluations_before) {}
  bool report(const Progress& stage) override {
    Progress p = stage;
    p.evaluations = before_ + stage.evaluations;
    p.fraction = begin_ + (end_ - begin_) * std::clamp(stage.fraction, 0.0, 1.0);
    return outer_.report(p);
  }

 private:
  ProgressSink& outer_;
  double begin_, end_;
  int before_;
};

constexpr double kTranslationEnd = 0.2;
constexpr double kAngularEnd = 0.3;
constexpr double kQualityEnd = 0.95;

// less time aloft or less climb than `reference` (the same launch)
bool flies_worse(const Flight& flight, const Flight& reference) {
  return flight.flight_time_s < reference.flight_time_s ||
         flight.max_height_m < reference.max_height_m;
}

int evaluations_of(const std::vector<StageRecord>& stages) {
  int total = 0;
  for (const StageRecord& s : stages) total += s.evaluations;
  return total;
}

}  // namespace

OptimizeResult optimize_design(const Design& design, const CoefficientTable& table,
                               const OptimizeSettings& settings, ProgressSink* progress) {
  validate_design(design);
  validate(settings.flight_goal);
  SilentProgress silent;
  ProgressSink& sink = progress ? *progress : silent;

  OptimizeResult result;
  result.goal = settings.goal;
  result.before = cost_terms(design, design, table, settings);
  Design current = design;

  // each stage starts only when nothing has cancelled; each returns its best so far
  const double ends[3] = {kTranslationEnd, kAngularEnd, kQualityEnd};
  for (int stage = 0; stage < 3 && !result.cancelled; ++stage) {
    StageSink stage_sink(sink, stage == 0 ? 0.0 : ends[stage - 1], ends[stage],
                         evaluations_of(result.stages));
    StageRecord record;
    Design next;
    if (stage == 0) {
      next = align_translation(current, settings, stage_sink, record, &result.cancelled);
    } else if (stage == 1) {
      next = align_angular(current, settings, stage_sink, record, &result.cancelled);
    } else if (settings.goal == OptimizeGoal::kFlight) {
      next =
          optimize_flight(current, design, table, settings, stage_sink, record, &result.cancelled);
    } else {
      next =
          optimize_quality(current, design, table, settings, stage_sink, record, &result.cancelled);
    }
    // a stage's result must stay a valid design; otherwise it is dropped
    try {
      validate_design(next);
      current = next;
    } catch (const InputError&) {
      record.changed = false;
    }
    result.stages.push_back(record);
  }
  result.design = current;
  result.after = cost_terms(current, design, table, settings);

  // the final check: the user's launch (the file's, else the paper's) for both designs
  if (!result.cancelled) {
    result.cancelled = !sink.report(stage_progress("flight check", 0, evaluations_of(result.stages),
                                                   result.after.total, kQualityEnd));
  }
  const Launch launch = launch_of(design);
  result.flight_before = simulate(make_flight_model(design, settings.elements_per_wing), table,
                                  launch, settings.check_flight);
  result.flight_after = simulate(make_flight_model(current, settings.elements_per_wing), table,
                                 launch, settings.check_flight);
  // the flight goal never hands back a design that flies worse than the user's: if the
  // flight the user sees lost time aloft or climb, the user's design stays as it was
  if (settings.goal == OptimizeGoal::kFlight && !result.flight_before.failed &&
      flies_worse(result.flight_after, result.flight_before)) {
    result.design = design;
    result.after = result.before;
    result.flight_after = result.flight_before;
    for (StageRecord& s : result.stages) s.changed = false;
  }
  result.flights_simulated =
      2 + (settings.goal == OptimizeGoal::kFlight && result.stages.size() == 3
               ? result.stages[2].evaluations
               : 0);
  return result;
}

}  // namespace bamboo
