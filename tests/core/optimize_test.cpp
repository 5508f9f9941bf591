// Optimisation (paper 6): the cost terms against their definitions, the workflow on the
// examples that do not fly, monotone stages, small changes to a design that already flies,
// cancellation, buildable bounds and the `bamboo optimize` command.
#include "bamboo/optimize.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "bamboo/error.h"
#include "bamboo/io.h"
#include "test_designs.h"

namespace bamboo {
namespace {

constexpr double kCenterTol_m = 0.0005;           // the optimised COM within 0.5 mm of the stick
constexpr double kAxisTol_rad = deg_to_rad(1.0);  // stick within 1 degree of I_a or I_c
constexpr double kStableFor_s = 3.0;              // no failure for 3 s
constexpr double kFormulaTol = 1e-12;             // relative, the same arithmetic
// the classic design already flies: bounds on how far the optimiser may move it. The paper's
// flight-quality weights (eq. 15: w_up 5.3, w_drag 6000) value thrust over drag torque, so the
// 7-degree classic is steepened to about 13 degrees (it climbs 24 cm higher but spins down
// sooner); 6 degrees was the bound for the old 20-degree classic, which moved 3.8 degrees.
constexpr double kClassicAngleChange_rad = deg_to_rad(7.0);
constexpr double kClassicDirectionChange_rad = deg_to_rad(1.0);
constexpr double kClassicLengthChange = 0.05;  // relative
constexpr double kClassicScaleChange = 1e-6;

const CoefficientTable& default_table() {
  static const CoefficientTable table(default_aero_model());
  return table;
}

Design example(const std::string& name) {
  return read_design_json(read_text_file(std::string(BAMBOO_DATA_DIR) + "/designs/" + name));
}

// the optimised flight check, with a message naming what failed
void expect_flies_stably(const OptimizeResult& r, const std::string& name) {
  const Flight& f = r.flight_after;
  // no failure while it flies, up to 3 s
  EXPECT_FALSE(f.failed && f.failure_time_s < kStableFor_s)
      << name << ": failed at " << f.failure_time_s << " s";
  EXPECT_GT(f.max_height_m, paper_launch().position_m.y()) << name << ": does not climb";
}

class Counting final : public ProgressSink {
 public:
  explicit Counting(int allowed) : allowed_(allowed) {}
  bool report(const Progress& p) override {
    EXPECT_GE(p.fraction, last_fraction_) << p.stage;  // progress never goes back
    EXPECT_LE(p.fraction, 1.0);
    last_fraction_ = p.fraction;
    stages.push_back(p.stage);
    return ++reports <= allowed_;
  }
  int reports = 0;
  std::vector<std::string> stages;

 private:
  int allowed_;
  double last_fraction_ = 0.0;
};

// eight wide blades on a short stick: the stick is the largest principal axis
Design disc() {
  Design d = test::rotor(8, 0.09, 0.03);
  d.stick.length_m = 0.05;
  d.wing_height_m = 0.025;
  return d;
}

TEST(OptimizeTest, SpinQualityFollowsEquations12To14) {
  const OptimizeSettings settings;
  // two blades: the stick is the smallest axis (f_small); a flat disc of blades: largest
  for (const Design& d : {test::rotor(2), disc()}) {
    const MassProperties props = mass_properties(d);
    const CostTerms c = cost_terms(d, d, default_table(), settings);
    const double a = props.principal_moments_kg_m2[0], b = props.principal_moments_kg_m2[1],
                 s = props.principal_moments_kg_m2[2];
    const int axis = principal_axis_nearest_stick(props);
    ASSERT_NE(axis, 1);
    EXPECT_EQ(c.spin_axis, axis);
    const double f = axis == 0 ? (b / a) * (b / a) + (s / a) * (s / a)   // eq. 12
                               : (s / a) * (s / a) + (s / b) * (s / b);  // eq. 13
    EXPECT_NEAR(c.stability, f, kFormulaTol * f);
    const double spin = 1000.0 * c.center_m + 0.1 * c.angle_rad + 1.0 * f;  // eq. 14
    EXPECT_NEAR(c.spin, spin, kFormulaTol * spin);
    const double total = c.spin + c.flight + 0.4 * c.length_preserve;  // eq. 11
    EXPECT_NEAR(c.total, total, kFormulaTol * std::abs(total));
  }
  EXPECT_EQ(principal_axis_nearest_stick(mass_properties(test::rotor(2))), 2);
  EXPECT_EQ(principal_axis_nearest_stick(mass_properties(disc())), 0);
}

TEST(OptimizeTest, FlightSamplesAreThePaperCountAroundTheLaunch) {
  constexpr double kUnitTol = 1e-12;
  const auto samples = flight_quality_samples();
  EXPECT_EQ(samples.size(), 84u);  // 28 x 3, as the paper's S
  for (const FlightStateSample& s : samples) {
    EXPECT_NEAR(s.up.norm(), 1.0, kUnitTol);
    EXPECT_NEAR(std::acos(s.up.y()), deg_to_rad(5.0), kUnitTol);    // the paper's launch tilt
    EXPECT_NEAR(s.velocity_m_s.cross(s.up).norm(), 0.0, kUnitTol);  // vertical in the world
    EXPECT_GT(s.omega_rad_s.y(), 0.0);
  }
}

TEST(OptimizeTest, FlightCostRewardsLiftAndPenalisesDrag) {
  // eq. 15 on a design whose wings push up: F_up > 0 in every sample at hover or climb
  const Design d = test::rotor(2);
  const CostTerms c = cost_terms(d, d, default_table(), OptimizeSettings{});
  EXPECT_GT(c.up, 0.0);
  EXPECT_GT(c.drag, 0.0);
  EXPECT_NEAR(c.flight, -5.3 * c.up + 6000.0 * c.drag,
              kFormulaTol * (5.3 * c.up + 6000.0 * c.drag));
  // a wing mounted upside down pushes down: the signed square must not reward that
  Design down = d;
  for (Wing& w : down.wings) w.mounting_angle_rad = -w.mounting_angle_rad;
  EXPECT_LT(cost_terms(down, down, default_table(), OptimizeSettings{}).up, 0.0);
}

// the examples that do not fly: off-centre and spinning about the intermediate axis
class FailingExample : public ::testing::TestWithParam<const char*> {};

TEST_P(FailingExample, BecomesAlignedAndFliesWithoutFailing) {
  const Design original = example(GetParam());
  const OptimizeResult r = optimize_design(original, default_table());
  ASSERT_FALSE(r.cancelled);
  EXPECT_NO_THROW(validate_design(r.design));
  EXPECT_TRUE(within_bounds(r.design, original, OptimizeSettings{}.bounds));

  const MassProperties props = mass_properties(r.design);
  EXPECT_LT(props.com_to_stick_axis_m, kCenterTol_m);
  const int axis = principal_axis_nearest_stick(props);
  EXPECT_NE(axis, 1) << "the stick is still nearest the intermediate axis";
  EXPECT_LT(stick_angle_to_axis_rad(props, axis), kAxisTol_rad);

  EXPECT_TRUE(r.flight_before.failed) << "the example was meant not to fly";
  expect_flies_stably(r, GetParam());
}

TEST_P(FailingExample, EveryStageCostIsNonIncreasing) {
  const OptimizeResult r = optimize_design(example(GetParam()), default_table());
  ASSERT_EQ(r.stages.size(), 3u);
  for (const StageRecord& s : r.stages) {
    ASSERT_FALSE(s.costs.empty()) << s.stage;
    for (std::size_t k = 1; k < s.costs.size(); ++k) {
      EXPECT_LE(s.costs[k], s.costs[k - 1]) << s.stage << ", iteration " << k;
    }
  }
  EXPECT_LT(r.after.center_m, r.before.center_m + kCenterTol_m);
}

INSTANTIATE_TEST_SUITE_P(Examples, FailingExample,
                         ::testing::Values("off-axis.bamboo.json",
                                           "intermediate-axis.bamboo.json"));

OptimizeSettings paper_goal() {
  OptimizeSettings settings;
  settings.goal = OptimizeGoal::kPaper;
  return settings;
}

TEST(OptimizeTest, ClassicDesignChangesOnlyALittleUnderThePaperGoal) {
  const Design original = example("classic-two-blade.bamboo.json");
  const OptimizeResult r = optimize_design(original, default_table(), paper_goal());
  EXPECT_LE(r.after.total, r.before.total);
  const double l0 = original.stick.length_m;
  EXPECT_NEAR(r.design.stick.length_m, l0, kClassicLengthChange * l0);
  for (std::size_t j = 0; j < original.wings.size(); ++j) {
    const Wing& a = original.wings[j];
    const Wing& b = r.design.wings[j];
    EXPECT_NEAR(b.mounting_angle_rad, a.mounting_angle_rad, kClassicAngleChange_rad) << j;
    EXPECT_NEAR(b.mounting_direction_rad, a.mounting_direction_rad, kClassicDirectionChange_rad)
        << j;
    EXPECT_NEAR(b.scale, a.scale, kClassicScaleChange) << j;
  }
  EXPECT_FALSE(r.flight_after.failed);
}

TEST(OptimizeTest, CancelReturnsAValidDesignAtEveryPoint) {
  const Design original = example("off-axis.bamboo.json");
  Counting all(1 << 30);
  optimize_design(original, default_table(), OptimizeSettings{}, &all);
  ASSERT_GT(all.reports, 3);
  // refuse at the first report, early, in the middle and at the last one
  for (int allowed : {0, 1, all.reports / 3, 2 * all.reports / 3, all.reports - 1}) {
    Counting sink(allowed);
    const OptimizeResult r = optimize_design(original, default_table(), OptimizeSettings{}, &sink);
    EXPECT_TRUE(r.cancelled) << allowed;
    EXPECT_NO_THROW(validate_design(r.design)) << allowed;
    EXPECT_TRUE(within_bounds(r.design, original, OptimizeSettings{}.bounds)) << allowed;
    // cancelling stops the work: no report after the refusal
    EXPECT_EQ(sink.reports, allowed + 1) << allowed;
  }
}

TEST(OptimizeTest, ProgressNamesEveryStageOfEitherGoal) {
  for (const OptimizeGoal goal : {OptimizeGoal::kFlight, OptimizeGoal::kPaper}) {
    OptimizeSettings settings;
    settings.goal = goal;
    Counting sink(1 << 30);
    const OptimizeResult r =
        optimize_design(example("intermediate-axis.bamboo.json"), default_table(), settings, &sink);
    EXPECT_FALSE(r.cancelled);
    const char* third = goal == OptimizeGoal::kFlight ? "flight goal" : "spin and flight quality";
    for (const char* stage :
         {"translational alignment", "angular alignment", third, "flight check"}) {
      EXPECT_NE(std::find(sink.stages.begin(), sink.stages.end(), stage), sink.stages.end())
          << goal_name(goal) << ": " << stage;
    }
  }
}

TEST(OptimizeTest, BoundsRejectCrossingWingsAndUnbuildableRanges) {
  const Design original = test::rotor(2);
  const OptimizeBounds bounds;
  EXPECT_TRUE(within_bounds(original, original, bounds));

  Design apart = original;  // the second wing swung to 90 degrees: still clear
  apart.wings[1].mounting_direction_rad = deg_to_rad(90.0);
  EXPECT_TRUE(within_bounds(apart, original, bounds));
  Design crossing = original;  // swung onto the first at a steeper angle: the plates cut
  crossing.wings[1].mounting_direction_rad = deg_to_rad(8.0);
  crossing.wings[1].mounting_angle_rad = deg_to_rad(40.0);
  EXPECT_FALSE(within_bounds(crossing, original, bounds));

  Design steep = original;
  steep.wings[0].mounting_angle_rad = deg_to_rad(70.0);
  EXPECT_FALSE(within_bounds(steep, original, bounds));
  Design tiny = original;
  tiny.wings[0].scale = 0.2;
  EXPECT_FALSE(within_bounds(tiny, original, bounds));
  Design off_stick = original;
  off_stick.wing_height_m = off_stick.stick.length_m - 0.001;
  EXPECT_FALSE(within_bounds(off_stick, original, bounds));
}

TEST(OptimizeTest, RejectsAnInvalidDesign) {
  Design bad = test::rotor(2);
  bad.wing_height_m = 2.0 * bad.stick.length_m;
  EXPECT_THROW(optimize_design(bad, default_table()), InputError);
}

std::string run_cli(const std::string& arguments, int* status) {
  const std::string command = std::string(BAMBOO_CLI_PATH) + " " + arguments + " 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int raw = pclose(pipe);
  *status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return out;
}

TEST(OptimizeTest, CommandWritesTheDesignAndReportsBeforeAndAfter) {
  const std::string in = std::string(BAMBOO_DATA_DIR) + "/designs/off-axis.bamboo.json";
  const std::string out = ::testing::TempDir() + "optimize_test.bamboo.json";
  int status = -1;
  const std::string text = run_cli("optimize " + in + " -o " + out, &status);
  ASSERT_EQ(status, 0);
  const nlohmann::json report = nlohmann::json::parse(text);
  for (const char* key : {"cost_before", "cost_after"}) {
    for (const char* term : {"center_m", "angle_rad", "stability", "spin", "up_N2", "drag_N2m2",
                             "flight", "length_preserve", "total"}) {
      EXPECT_TRUE(report[key][term].is_number()) << key << "." << term;
    }
  }
  for (const char* key : {"flight_before", "flight_after"}) {
    for (const char* field : {"flight_time_s", "max_height_m", "failed", "failure_time_s"}) {
      EXPECT_TRUE(report[key].contains(field)) << key << "." << field;
    }
  }
  const Design written = read_design_json(read_text_file(out));
  EXPECT_LT(mass_properties(written).com_to_stick_axis_m, kCenterTol_m);
  std::remove(out.c_str());

  run_cli("optimize " + std::string(BAMBOO_DATA_DIR) +
              "/designs/invalid/self-intersecting.json -o " + out,
          &status);
  EXPECT_EQ(status, 2);
  run_cli("optimize " + in, &status);  // no -o
  EXPECT_EQ(status, 2);
}

TEST(OptimizeTest, CommandTakesTheGoalAndThePreference) {
  const std::string in = std::string(BAMBOO_DATA_DIR) + "/designs/classic-two-blade.bamboo.json";
  const std::string out = ::testing::TempDir() + "optimize_goal_test.bamboo.json";
  int status = -1;
  const nlohmann::json paper =
      nlohmann::json::parse(run_cli("optimize " + in + " -o " + out + " --goal paper", &status));
  ASSERT_EQ(status, 0);
  EXPECT_EQ(paper["goal"], "paper");
  EXPECT_EQ(paper["stages"][2]["stage"], "spin and flight quality");
  const nlohmann::json flight = nlohmann::json::parse(
      run_cli("optimize " + in + " -o " + out + " --prefer-height 0.2", &status));
  ASSERT_EQ(status, 0);
  EXPECT_EQ(flight["goal"], "flight");
  EXPECT_EQ(flight["prefer_height"], 0.2);
  EXPECT_GT(flight["flights_simulated"].get<int>(), 2);
  EXPECT_GE(flight["flight_after"]["climb_m"].get<double>(),
            flight["flight_before"]["climb_m"].get<double>());
  std::remove(out.c_str());
  for (const char* bad : {" --goal fastest", " --prefer-height 2", " --prefer-height x"}) {
    run_cli("optimize " + in + " -o " + out + bad, &status);
    EXPECT_EQ(status, 2) << bad;
  }
}

}  // namespace
}  // namespace bamboo
