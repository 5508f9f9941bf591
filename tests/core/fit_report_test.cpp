// The fit as the CLI and the app report it (core/src/fit/report.cpp, docs/fit.md): option
// checks, flights split by role, the fitted model named from its provenance, every flight
// compared under both models, and the curves drawn through the replayed snapshots.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "bamboo/error.h"
#include "bamboo/fit.h"
#include "bamboo/io.h"
#include "synthetic_plans.h"

namespace bamboo {
namespace {

// the shipped synthetic flights with only the named ones, noise-free
FlightSet flights_of(const std::vector<std::string>& names) {
  const SyntheticPlan plan = test::plan_of(names, false);
  FlightSet set = synthesize_flights(plan);
  set.name = "two flights";
  return set;
}

// a fit of one centre on a small budget: enough to change the model, quick to run
FitOptions quick_options() {
  FitOptions options;
  options.centers = 1;
  options.min_evaluations_per_stage = 10;
  options.evaluations_per_weight = 5;
  return options;
}

const FitProvenance kProvenance{"by the test", "the test's flights", "tests/two.flights.json",
                                "two.flights.json"};

class QuietSink final : public ProgressSink {
 public:
  bool report(const Progress&) override { return true; }
};

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(FitReportTest, ValidateNamesTheField) {
  FitOptions options;
  EXPECT_NO_THROW(validate(options));
  options.centers = 0;
  EXPECT_EQ(refusal([&] { validate(options); }), "centers: must be within 1..64");
  options.centers = 65;
  EXPECT_EQ(refusal([&] { validate(options); }), "centers: must be within 1..64");
  options.centers = 8;
  options.threads = -1;
  EXPECT_EQ(refusal([&] { validate(options); }), "threads: must be within 0..256");
}

TEST(FitReportTest, RefusesASetWithoutTrainingFlightsNamingTheInput) {
  FlightSet set = flights_of({"narrow-12 #1"});
  ASSERT_EQ(set.flights.front().role, FlightRole::Validation);
  QuietSink sink;
  EXPECT_EQ(
      refusal([&] { fit_report(set, quick_options(), default_aero_model(), kProvenance, sink); }),
      "two.flights.json: no flight has role \"training\"");
}

TEST(FitReportTest, ComparesEachRoleUnderBothModelsAndNamesTheModel) {
  const FlightSet set = flights_of({"classic-20 #1", "narrow-12 #1"});
  const FitOptions options = quick_options();
  const AeroModel comparison = default_aero_model();
  QuietSink sink;
  const FitReport report = fit_report(set, options, comparison, kProvenance, sink);

  ASSERT_EQ(report.roles.size(), 2u);
  EXPECT_EQ(report.roles[0].role, FlightRole::Training);
  EXPECT_EQ(report.roles[1].role, FlightRole::Validation);
  for (const RoleComparison& role : report.roles) {
    ASSERT_EQ(role.flights.size(), 1u);
    // the replays are deterministic: the report's misfits are flight_misfits' exactly
    const auto before = flight_misfits(role.flights, comparison, options);
    const auto after = flight_misfits(role.flights, report.result.model, options);
    EXPECT_EQ(role.before[0].misfit, before[0].misfit) << role_name(role.role);
    EXPECT_EQ(role.after[0].misfit, after[0].misfit) << role_name(role.role);
    EXPECT_EQ(role.total_before, total_misfit(before)) << role_name(role.role);
    EXPECT_EQ(role.total_after, total_misfit(after)) << role_name(role.role);
  }
  EXPECT_EQ(report.roles[0].flights[0].name, "classic-20 #1");
  EXPECT_EQ(report.roles[1].flights[0].name, "narrow-12 #1");
  // the fit moved the model: the training flight fits better than under the standard one
  EXPECT_LT(report.roles[0].total_after, report.roles[0].total_before);

  EXPECT_EQ(report.result.model.name, "RBF fitted to the test's flights (1 centres)");
  const std::string& source = report.result.model.source;
  EXPECT_EQ(source.rfind("Fitted by the test (paper 5.3) to the 1 training flights of "
                         "tests/two.flights.json (SYNTHETIC data); training misfit (eq. 7) ",
                         0),
            0u)
      << source;
  EXPECT_NE(source.find("revolving-plate prior"), std::string::npos) << source;
}

TEST(FitReportTest, CurvesRunThroughTheReplayedSnapshots) {
  // the curve is one flight from the first snapshot, the replay restarts at every snapshot:
  // they differ only by the integrator's error
  constexpr double kCurveTol_m = 1e-4;
  constexpr double kInterval_s = 0.02;
  const FlightSet set = flights_of({"classic-20 #1"});
  const RecordedFlight& flight = set.flights.front();
  const CoefficientTable standard(default_aero_model());
  const FlightReplays r = replay_both(flight, standard, standard, ReplaySettings{}, kInterval_s);

  const double span_s = flight.snapshots.back().t_s - flight.snapshots.front().t_s;
  ASSERT_EQ(r.before.snapshots.size(), flight.snapshots.size());
  ASSERT_FALSE(r.curve_before.samples.empty());
  EXPECT_NEAR(r.curve_before.samples.back().t_s, span_s, 1e-9);
  EXPECT_NEAR(r.curve_before.samples.back().height_m(), r.before.snapshots.back().height_m,
              kCurveTol_m);
  EXPECT_NEAR(r.curve_before.samples[1].t_s - r.curve_before.samples[0].t_s, kInterval_s, 1e-12);
  // the same model both ways gives the same flights
  EXPECT_EQ(r.curve_after.samples.back().height_m(), r.curve_before.samples.back().height_m());
  EXPECT_EQ(r.after.snapshots.back().height_m, r.before.snapshots.back().height_m);
}

}  // namespace
}  // namespace bamboo
