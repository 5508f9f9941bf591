// Fitting the coefficients to recorded flights (paper 5.3) and the flight data formats.
// The fits here are small (a few flights, few centres) so that the suite stays fast; the full
// 28-flight, 8-centre fit is tests/bench/fit_bench.cpp. The fit is a correction on the default
// revolving-plate prior (fit.h); the synthetic reference is a plate with other numbers.
#include "bamboo/fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "bamboo/error.h"
#include "bamboo/io.h"
#include "synthetic_plans.h"

namespace bamboo {
namespace {

using test::from_flights_dir;
using test::kFlightsDir;
using test::plan_of;
using test::shipped_plan;

// a small training set covering lifting and flat wings, and held-out two-blade and asymmetric ones
const std::vector<std::string> kSmallTraining = {"classic-20 #1", "four-15 #2", "paddle-25 #1",
                                                 "flat-wide-0 #1"};
// (narrow-12, whose long blades the default model gets worst, keeps the noisy test from passing
// with the default model alone)
const std::vector<std::string> kSmallValidation = {"narrow-12 #1", "asymmetric-two #1"};

FitOptions small_fit_options(int centers) {
  FitOptions options;
  options.centers = centers;
  options.evaluations_per_weight = 40;
  return options;
}

// load-weighted RMS difference of (c_d, c_l) between two models over what the wing elements met
// along the reference flights between release and the last snapshot (every 10 ms): the range of
// (alpha, Re) the data cover, weighted by how much each element's coefficients move the copter
// (only elements with |alpha| <= max_alpha_rad count)
double coefficient_error(const std::vector<RecordedFlight>& flights, const AeroModel& truth,
                         const AeroModel& a, const AeroModel& b, double max_alpha_rad = kPi) {
  const CoefficientTable reference(truth), table_a(a), table_b(b);
  double sum = 0.0, weight = 0.0;
  for (const RecordedFlight& flight : flights) {
    const FlightModel model = make_flight_model(flight.design);
    SimulationSettings settings;
    settings.duration_s = flight.snapshots.back().t_s - flight.snapshots.front().t_s;
    settings.stop_at_ground = false;
    const Flight path =
        simulate(model, reference, launch_from_snapshot(flight.snapshots.front()), settings);
    for (const FlightSample& sample : path.samples) {
      const Eigen::Matrix3d to_body = sample.orientation.toRotationMatrix().transpose();
      std::vector<ElementState> sa, sb;
      aerodynamic_loads(model.elements, table_a, to_body * sample.velocity_m_s,
                        to_body * sample.omega_rad_s, {}, &sa);
      aerodynamic_loads(model.elements, table_b, to_body * sample.velocity_m_s,
                        to_body * sample.omega_rad_s, {}, &sb);
      for (std::size_t i = 0; i < sa.size(); ++i) {
        if (sa[i].reynolds <= 0.0 || std::fabs(sa[i].alpha_rad) > max_alpha_rad) continue;
        const double speed =
            sa[i].reynolds * kAirViscosity_Pa_s / (kAirDensity_kg_m3 * model.elements.chord_m[i]);
        const double load = speed * speed * model.elements.area_m2[i];
        const double dd = sa[i].coefficients.cd - sb[i].coefficients.cd;
        const double dl = sa[i].coefficients.cl - sb[i].coefficients.cl;
        sum += load * (dd * dd + dl * dl);
        weight += load;
      }
    }
  }
  return std::sqrt(sum / weight);
}

// the expected eq. 8 misfit of `flights` from measurement noise `u` at the compared snapshots
double expected_noise_misfit(const std::vector<RecordedFlight>& flights,
                             const MeasurementUncertainty& u) {
  const MisfitWeights w;
  const double per_snapshot = w.height_per_m2 * u.height_m * u.height_m +
                              3.0 * w.linear_per_m2_s2 * u.velocity_m_s * u.velocity_m_s +
                              3.0 * w.angular_s2 * u.omega_rad_s * u.omega_rad_s;
  double sum = 0.0;
  for (const RecordedFlight& f : flights) sum += per_snapshot * double(f.snapshots.size() - 1);
  return sum;
}

class CountingSink final : public ProgressSink {
 public:
  explicit CountingSink(int stop_after) : stop_after_(stop_after) {}
  bool report(const Progress& p) override {
    ++reports;
    best_cost = p.cost;
    last = p;
    return stop_after_ <= 0 || p.evaluations < stop_after_;
  }
  int reports = 0;
  double best_cost = 0.0;
  Progress last;

 private:
  int stop_after_;
};

// ---- the replay and the misfit ----

TEST(FitTest, ReferenceModelReplaysNoiseFreeFlightsExactly) {
  // the initial condition rebuilt from a snapshot is the launch the generator used
  constexpr double kMisfitTol = 1e-6;  // eq. 8 units; rounding of the recorded values only
  const SyntheticPlan plan =
      plan_of({"classic-15 #1", "three-25 #2", "flat-three-0 #2", "asymmetric-three #2"}, false);
  const FlightSet set = synthesize_flights(plan);
  const std::vector<FlightMisfit> misfits = flight_misfits(set.flights, plan.reference);
  for (const FlightMisfit& m : misfits) EXPECT_LT(m.misfit, kMisfitTol) << m.name;
  EXPECT_GT(total_misfit(flight_misfits(set.flights, default_aero_model())), 1e3 * kMisfitTol);
}

TEST(FitTest, LaunchFromSnapshotPutsTheStickAlongOmega) {
  constexpr double kAngleTol_rad = 1e-12;
  const Launch paper = paper_launch(150.0, deg_to_rad(7.0), 1.4);
  FlightSnapshot s;
  s.height_m = 1.4;
  s.omega_rad_s = paper.omega_rad_s;
  const Launch rebuilt = launch_from_snapshot(s);
  EXPECT_LT(rebuilt.orientation.angularDistance(paper.orientation), kAngleTol_rad);
  EXPECT_DOUBLE_EQ(rebuilt.position_m.y(), 1.4);
}

TEST(FitTest, MisfitIsEquationEightAndSkipsUnknownComponents) {
  constexpr double kTol = 1e-15;
  FlightSnapshot recorded, simulated;
  recorded.height_m = 1.0;
  simulated.height_m = 1.1;
  simulated.velocity_m_s = Eigen::Vector3d(1.0, 2.0, 0.0);
  simulated.omega_rad_s = Eigen::Vector3d(0.0, 10.0, 3.0);
  const MisfitWeights w;
  EXPECT_NEAR(snapshot_misfit(simulated, recorded, w), 0.01 + 1e-3 * 5.0 + 1e-5 * 109.0, kTol);
  recorded.velocity_known = {{false, true, true}};
  recorded.omega_known = {{true, true, false}};
  EXPECT_NEAR(snapshot_misfit(simulated, recorded, w), 0.01 + 1e-3 * 4.0 + 1e-5 * 100.0, kTol);
}

TEST(FitTest, ParallelAndSerialMisfitsAgreeExactly) {
  const FlightSet set = synthesize_flights(plan_of(kSmallTraining, true));
  FitOptions serial, parallel;
  serial.threads = 1;
  parallel.threads = 2;
  const auto a = flight_misfits(set.flights, default_aero_model(), serial);
  const auto b = flight_misfits(set.flights, default_aero_model(), parallel);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].misfit, b[i].misfit) << a[i].name;
}

// ---- the generator ----

TEST(FitTest, SyntheticNoiseHasTheStatedSize) {
  // residuals of the noisy set against the noise-free one: 36 flights x 3 snapshots
  constexpr double kSigmaTol = 0.25;  // relative; ~108 height and ~324 vector samples
  SyntheticPlan noisy = shipped_plan();
  SyntheticPlan clean = noisy;
  clean.noise = MeasurementUncertainty{};
  const FlightSet a = synthesize_flights(noisy);
  const FlightSet b = synthesize_flights(clean);
  ASSERT_EQ(a.flights.size(), 36u);
  double h2 = 0.0, v2 = 0.0, w2 = 0.0;
  int n = 0;
  for (std::size_t f = 0; f < a.flights.size(); ++f) {
    ASSERT_EQ(a.flights[f].snapshots.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const FlightSnapshot& x = a.flights[f].snapshots[i];
      const FlightSnapshot& y = b.flights[f].snapshots[i];
      h2 += (x.height_m - y.height_m) * (x.height_m - y.height_m);
      v2 += (x.velocity_m_s - y.velocity_m_s).squaredNorm() / 3.0;
      w2 += (x.omega_rad_s - y.omega_rad_s).squaredNorm() / 3.0;
      ++n;
    }
  }
  EXPECT_NEAR(std::sqrt(h2 / n), noisy.noise.height_m, kSigmaTol * noisy.noise.height_m);
  EXPECT_NEAR(std::sqrt(v2 / n), noisy.noise.velocity_m_s, kSigmaTol * noisy.noise.velocity_m_s);
  EXPECT_NEAR(std::sqrt(w2 / n), noisy.noise.omega_rad_s, kSigmaTol * noisy.noise.omega_rad_s);
}

TEST(FitTest, ShippedDataSetIsTheGeneratorsOutput) {
  // data/flights/synthetic.flights.json is `bamboo synth-flights synthetic-plan.json`, up to
  // what later refinements of the simulator may change: far below the noise
  constexpr double kShareOfNoise = 0.05;
  const FlightSet shipped = read_flights_file(kFlightsDir + "synthetic.flights.json");
  const FlightSet generated = synthesize_flights(shipped_plan());
  EXPECT_TRUE(shipped.synthetic);
  ASSERT_EQ(shipped.flights.size(), generated.flights.size());
  EXPECT_EQ(flights_with_role(shipped, FlightRole::Training).size(), 28u);
  for (std::size_t f = 0; f < shipped.flights.size(); ++f) {
    for (std::size_t i = 0; i < shipped.flights[f].snapshots.size(); ++i) {
      const FlightSnapshot& x = shipped.flights[f].snapshots[i];
      const FlightSnapshot& y = generated.flights[f].snapshots[i];
      const MeasurementUncertainty& u = shipped.flights[f].uncertainty;
      EXPECT_NEAR(x.height_m, y.height_m, kShareOfNoise * u.height_m) << shipped.flights[f].name;
      EXPECT_LT((x.velocity_m_s - y.velocity_m_s).norm(), kShareOfNoise * u.velocity_m_s)
          << shipped.flights[f].name;
      EXPECT_LT((x.omega_rad_s - y.omega_rad_s).norm(), kShareOfNoise * u.omega_rad_s)
          << shipped.flights[f].name;
    }
  }
}

// ---- the fit ----

TEST(FitTest, RecoversTheReferenceFromNoiseFreeFlights) {
  // noise-free flights of the reference model: the held-out flights' misfit falls to near zero
  // and the fitted coefficients approach the reference where the data are
  // held out: below 2% of the default model's misfit (measured 0.1%), and near zero: below a
  // tenth of what the stated measurement noise alone would give at these snapshots (measured
  // about a hundredth). Three snapshots per flight pin down the flights, not every coefficient:
  // where the flights carry under 1% of the load (|alpha| > 40 degrees, near the stick) the fit
  // is free to differ, so the load-weighted coefficient error must fall below 40% of the
  // prior's (measured 23%), not to zero.
  constexpr double kHeldOutShare = 0.02;
  constexpr double kHeldOutNoiseShare = 0.1;
  constexpr double kCoefficientShare = 0.4;
  // where most of the load is (|alpha| <= 20 degrees: 86% of it): below 30% of the prior's
  // error (measured 19%, an RMS of 0.019 in c_d and c_l against the prior's 0.10)
  constexpr double kCoreAlpha_rad = 20.0 * kPi / 180.0;
  constexpr double kCoreCoefficientShare = 0.3;
  const SyntheticPlan train_plan = plan_of(kSmallTraining, false);
  const FlightSet training = synthesize_flights(train_plan);
  const FlightSet validation = synthesize_flights(plan_of(kSmallValidation, false));
  SilentProgress silent;
  const FitResult fit =
      fit_aero(training.flights, small_fit_options(3), silent, validation.flights);
  ASSERT_EQ(fit.stages.size(), 3u);
  const double held_out_default =
      total_misfit(flight_misfits(validation.flights, default_aero_model()));
  const double held_out_fit = total_misfit(flight_misfits(validation.flights, fit.model));
  EXPECT_LT(held_out_fit, kHeldOutShare * held_out_default)
      << "default " << held_out_default << ", fit " << held_out_fit;
  const double noise_level = expected_noise_misfit(validation.flights, shipped_plan().noise);
  EXPECT_LT(held_out_fit, kHeldOutNoiseShare * noise_level)
      << "noise alone would give " << noise_level;
  // the fit starts from the prior (the default model); the coefficients must come closer
  const double error_start = coefficient_error(training.flights, train_plan.reference,
                                               default_aero_model(), train_plan.reference);
  const double error_fit =
      coefficient_error(training.flights, train_plan.reference, fit.model, train_plan.reference);
  EXPECT_LT(error_fit, kCoefficientShare * error_start)
      << "start " << error_start << ", fit " << error_fit;
  const double core_start =
      coefficient_error(training.flights, train_plan.reference, default_aero_model(),
                        train_plan.reference, kCoreAlpha_rad);
  const double core_fit = coefficient_error(training.flights, train_plan.reference, fit.model,
                                            train_plan.reference, kCoreAlpha_rad);
  EXPECT_LT(core_fit, kCoreCoefficientShare * core_start)
      << "start " << core_start << ", fit " << core_fit;
  // each stage starts from the previous optimum, so the training misfit never rises
  for (std::size_t k = 1; k < fit.stages.size(); ++k) {
    EXPECT_LE(fit.stages[k].training_misfit, fit.stages[k - 1].training_misfit) << "stage " << k;
  }
}

TEST(FitTest, WithNoiseHeldOutMisfitFallsToTheNoiseLevel) {
  // the noise level: the reference model's own misfit on the noisy held-out flights
  // within 1.5 times the noise level (measured 1.08; the default model leaves 5 times it): the
  // fit explains all but the noise, and four noisy training flights (their first snapshot is
  // the replay's initial condition) leave some of their own noise in the fitted coefficients
  constexpr double kNoiseLevelFactor = 1.5;
  const SyntheticPlan train_plan = plan_of(kSmallTraining, true);
  const FlightSet training = synthesize_flights(train_plan);
  const FlightSet validation = synthesize_flights(plan_of(kSmallValidation, true));
  SilentProgress silent;
  const FitResult fit =
      fit_aero(training.flights, small_fit_options(3), silent, validation.flights);
  ASSERT_EQ(fit.stages.size(), 3u);
  const double noise_level = total_misfit(flight_misfits(validation.flights, train_plan.reference));
  const double held_out_default =
      total_misfit(flight_misfits(validation.flights, default_aero_model()));
  // The first stage (the prior and one centre) already reaches 1.4 times the noise level on
  // these flights, whose snapshots now stop where the model stops holding (the copter still
  // spinning, as the paper filmed them): the later centres can only fit noise, so they may not
  // make the held-out flights more than 20 % worse. How much noise they fit moves with the
  // flights' last bits (measured +7 %, 0.00373 -> 0.00400, and +14 %, 0.00367 -> 0.00417, for
  // two builds whose element loops differ only in rounding), so 10 % was too tight. Before
  // the snapshots were cut at the model's validity the first stage was far above the noise
  // level and this asserted a strict fall.
  constexpr double kLaterStageSlack = 1.2;
  EXPECT_LT(fit.stages.back().validation_misfit,
            kLaterStageSlack * fit.stages.front().validation_misfit);
  EXPECT_LT(fit.stages.back().validation_misfit, held_out_default)
      << "first " << fit.stages.front().validation_misfit << ", last "
      << fit.stages.back().validation_misfit;
  EXPECT_LT(fit.stages.back().validation_misfit, kNoiseLevelFactor * noise_level)
      << "noise level " << noise_level;
}

TEST(FitTest, CancelReturnsTheBestSoFar) {
  constexpr int kStopAfter = 25;
  constexpr double kMisfitTol = 1e-12;  // relative: the same replay twice
  // the fit replays on a fixed table grid (aero.h), flight_misfits on the model's adaptive one;
  // both hold c to kCoefficientTableTol, which moves this misfit by about 1e-4 relative
  constexpr double kTableMisfitTol = 1e-3;  // relative
  const FlightSet training = synthesize_flights(plan_of(kSmallTraining, true));
  CountingSink sink(kStopAfter);
  const FitResult fit = fit_aero(training.flights, small_fit_options(4), sink);
  EXPECT_TRUE(fit.cancelled);
  EXPECT_EQ(fit.evaluations, kStopAfter);
  ASSERT_FALSE(fit.stages.empty());
  EXPECT_EQ(sink.last.stage, "centre 1 of 4");
  const double replayed = total_misfit(flight_misfits(training.flights, fit.model));
  EXPECT_NEAR(replayed, sink.best_cost, kTableMisfitTol * sink.best_cost);
  EXPECT_NEAR(fit.stages.back().training_misfit, sink.best_cost, kMisfitTol * sink.best_cost);
}

TEST(FitTest, ProgressFractionGrowsToOne) {
  const FlightSet training = synthesize_flights(plan_of({"classic-20 #1"}, false));
  CountingSink sink(0);
  FitOptions options = small_fit_options(2);
  options.min_evaluations_per_stage = 10;
  options.evaluations_per_weight = 5;
  const FitResult fit = fit_aero(training.flights, options, sink);
  EXPECT_FALSE(fit.cancelled);
  EXPECT_EQ(sink.reports, fit.evaluations);
  EXPECT_LE(sink.last.fraction, 1.0);
  EXPECT_GT(sink.last.fraction, 0.0);
}

// ---- the fitted coefficient file: an RBF correction on a revolving-plate prior ----

AeroModel prior_rbf() {
  AeroModel m = default_aero_model();
  m.kind = AeroModel::Kind::Rbf;
  m.rbf_on_plate = true;
  m.plate = RevolvingPlateModel{1.5, 3.1, 3.0};
  m.rbf.centers = {{deg_to_rad(25.0), 4600.0, 0.07, -0.3}, {deg_to_rad(10.0), 12000.0, -0.2, 0.1}};
  return m;
}

TEST(FitFileTest, PriorIsWrittenReadAndAdded) {
  constexpr double kTol = 1e-14;  // the same sums in another order
  const AeroModel m = prior_rbf();
  const AeroModel again = read_aero_json(write_aero_json(m));
  EXPECT_TRUE(again.rbf_on_plate);
  EXPECT_EQ(again.plate.cl_max, m.plate.cl_max);
  EXPECT_EQ(again.plate.cd_normal, m.plate.cd_normal);
  EXPECT_EQ(again.plate.friction, m.plate.friction);
  // c = plate + RBF, c_d kept >= 0
  AeroModel plate = default_aero_model();
  plate.plate = m.plate;
  AeroModel rbf = m;
  rbf.rbf_on_plate = false;
  for (const double deg : {-40.0, -5.0, 0.0, 3.0, 12.0, 30.0, 80.0}) {
    for (const double re : {1500.0, 9000.0, 25000.0}) {
      const AeroCoefficients c = evaluate(again, deg_to_rad(deg), re);
      const AeroCoefficients p = evaluate(plate, deg_to_rad(deg), re);
      const AeroCoefficients r = evaluate(rbf, deg_to_rad(deg), re);
      EXPECT_NEAR(c.cd, std::max(0.0, p.cd + r.cd), kTol) << deg << " deg, Re " << re;
      EXPECT_NEAR(c.cl, p.cl + r.cl, kTol) << deg << " deg, Re " << re;
      EXPECT_GE(c.cd, 0.0);
    }
  }
  // a file without "prior" (older fits) is the RBF alone
  std::string text = write_aero_json(m);
  const auto from = text.find("  \"prior\"");
  const auto to = text.find("  \"distance_weights\"");
  ASSERT_NE(from, std::string::npos);
  text.erase(from, to - from);
  EXPECT_FALSE(read_aero_json(text).rbf_on_plate);
}

TEST(FitFileTest, RejectsABadPriorNamingTheField) {
  const std::string good = write_aero_json(prior_rbf());
  auto with = [&](const std::string& from, const std::string& to) {
    const auto at = good.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return good.substr(0, at) + to + good.substr(at + from.size());
  };
  const std::map<std::string, std::string> cases = {
      {with("\"model\": \"revolving-plate\"", "\"model\": \"rbf\""),
       "prior.model: expected \"revolving-plate\""},
      {with("\"cl_max\": 1.5", "\"cl_max\": -1"), "prior.parameters.cl_max: "},
      {with("\"friction\": 3.0", "\"friction\": \"x\""), "prior.parameters.friction: not a number"},
      {with("\"prior\": {", "\"prior\": 3, \"x\": {"), "prior: expected an object"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      read_aero_json(text);
      ADD_FAILURE() << "accepted; expected " << expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << e.what() << "\nexpected: " << expected;
    }
  }
}

TEST(FitFileTest, FixedGridTableHoldsTheModel) {
  // the fit's fixed grid (1 degree by 1/128 of the Re range, or the prior's finer grid) holds a
  // prior model with weights of a few tenths to the simulator's table tolerance
  const AeroModel m = prior_rbf();
  const CoefficientTable adaptive(m);
  const CoefficientTable fixed(m, std::max(90, adaptive.alpha_count() - 1),
                               std::max(128, adaptive.reynolds_count() - 1));
  double worst = 0.0;
  for (int i = -180; i <= 180; ++i) {
    for (int j = 0; j <= 97; ++j) {
      const double alpha = deg_to_rad(0.5 * i + 0.013);
      const double re = m.reynolds_min + (m.reynolds_max - m.reynolds_min) * (j + 0.37) / 98.0;
      const AeroCoefficients a = fixed(alpha, re), b = evaluate(m, alpha, re);
      worst = std::max({worst, std::fabs(a.cd - b.cd), std::fabs(a.cl - b.cl)});
    }
  }
  EXPECT_LT(worst, kCoefficientTableTol);
  // a fixed grid does not depend on the weights
  AeroModel other = m;
  other.rbf.centers[0].cl_weight *= 3.0;
  const CoefficientTable fixed_other(other, fixed.alpha_count() - 1, fixed.reynolds_count() - 1);
  EXPECT_EQ(fixed_other.alpha_count(), fixed.alpha_count());
  EXPECT_EQ(fixed_other.reynolds_count(), fixed.reynolds_count());
}

TEST(FitTest, FromZeroFitsTheRbfAloneAndWritesNoPrior) {
  // the paper's variant: c from zero, drag weights >= 0, Re range of the data
  const FlightSet training =
      synthesize_flights(plan_of({"classic-20 #1", "flat-wide-0 #1"}, false));
  FitOptions options = small_fit_options(1);
  options.correct_prior = false;
  SilentProgress silent;
  const FitResult fit = fit_aero(training.flights, options, silent);
  ASSERT_EQ(fit.stages.size(), 1u);
  EXPECT_FALSE(fit.model.rbf_on_plate);
  EXPECT_GE(fit.model.rbf.centers[0].cd_weight, 0.0);
  EXPECT_EQ(write_aero_json(fit.model).find("prior"), std::string::npos);
  EXPECT_LT(fit.model.reynolds_min,
            default_aero_model().reynolds_min);  // slow elements near the stick
}

// ---- the file formats ----

const char* const kGoodFlights = R"({
  "format": "bamboo-copter-flights", "version": 1, "name": "two flights",
  "uncertainty": {"height_m": 0.02, "velocity_m_s": 0.15, "omega_rad_s": 4},
  "flights": [
    {"name": "a", "design": "designs/train-classic-20.bamboo.json",
     "snapshots": [
       {"t_s": 0, "height_m": 1.5, "velocity_m_s": [0, 0, 0], "omega_rad_s": [0, 160, 0]},
       {"t_s": 0.2, "height_m": 1.6, "velocity_m_s": [null, 0.5, null], "omega_rad_s": [0, 80, 0]},
       {"t_s": 0.4, "height_m": 1.62, "velocity_m_s": [0, -0.2, 0], "omega_rad_s": [null, 40, null]}]},
    {"name": "b", "role": "validation", "design": "designs/heldout-swept-18.bamboo.json",
     "snapshots": [
       {"t_s": 0, "height_m": 1.5, "velocity_m_s": [0, 0, 0], "omega_rad_s": [0, 160, 0]},
       {"t_s": 0.3, "height_m": 1.6, "velocity_m_s": [0, 0.1, 0], "omega_rad_s": [0, 70, 0]}]}
  ]})";

TEST(FlightsFormatTest, ReadsPathsNullsRolesAndUncertainty) {
  const FlightSet set = read_flights_json(kGoodFlights, from_flights_dir);
  ASSERT_EQ(set.flights.size(), 2u);
  EXPECT_EQ(set.flights[0].role, FlightRole::Training);
  EXPECT_EQ(set.flights[1].role, FlightRole::Validation);
  EXPECT_EQ(set.flights[0].design.wings.size(), 2u);
  EXPECT_FALSE(set.flights[0].snapshots[1].velocity_known[0]);
  EXPECT_TRUE(set.flights[0].snapshots[1].velocity_known[1]);
  EXPECT_FALSE(set.flights[0].snapshots[2].omega_known[2]);
  EXPECT_TRUE(set.flights[1].uncertainty.given);
  EXPECT_DOUBLE_EQ(set.flights[1].uncertainty.omega_rad_s, 4.0);
}

TEST(FlightsFormatTest, WriteThenReadKeepsEverything) {
  const FlightSet set = read_flights_json(kGoodFlights, from_flights_dir);
  const FlightSet again = read_flights_json(write_flights_json(set));  // designs now embedded
  ASSERT_EQ(again.flights.size(), set.flights.size());
  for (std::size_t f = 0; f < set.flights.size(); ++f) {
    EXPECT_EQ(again.flights[f].name, set.flights[f].name);
    EXPECT_EQ(again.flights[f].role, set.flights[f].role);
    EXPECT_EQ(write_design_json(again.flights[f].design), write_design_json(set.flights[f].design));
    for (std::size_t i = 0; i < set.flights[f].snapshots.size(); ++i) {
      const FlightSnapshot& a = set.flights[f].snapshots[i];
      const FlightSnapshot& b = again.flights[f].snapshots[i];
      EXPECT_EQ(a.t_s, b.t_s);
      EXPECT_EQ(a.height_m, b.height_m);
      EXPECT_EQ(a.velocity_m_s, b.velocity_m_s);
      EXPECT_EQ(a.omega_rad_s, b.omega_rad_s);
      EXPECT_EQ(a.velocity_known, b.velocity_known);
      EXPECT_EQ(a.omega_known, b.omega_known);
    }
  }
}

TEST(FlightsFormatTest, ReadsTheHandFilledCsv) {
  const std::string csv =
      "# side camera: height and vertical speed; top camera: spin\n"
      "flight,design,role,t_s,height_m,vy_m_s,wy_rad_s\r\n"
      "one,designs/train-classic-20.bamboo.json,training,0,1.5,0,160\r\n"
      "one,designs/train-classic-20.bamboo.json,,0.2,1.61,0.5,82\n"
      "two,designs/train-three-20.bamboo.json,validation,0,1.5,0.1,150\n"
      "one,,,0.4,1.63,-0.2,41\n"
      "two,designs/train-three-20.bamboo.json,validation,0.3,1.58,,70\n";
  const FlightSet set = read_flights_csv(csv, from_flights_dir);
  ASSERT_EQ(set.flights.size(), 2u);
  EXPECT_EQ(set.flights[0].snapshots.size(), 3u);
  EXPECT_EQ(set.flights[1].role, FlightRole::Validation);
  EXPECT_DOUBLE_EQ(set.flights[0].snapshots[2].height_m, 1.63);
  EXPECT_FALSE(set.flights[0].snapshots[0].velocity_known[0]);  // no vx column
  EXPECT_TRUE(set.flights[0].snapshots[0].velocity_known[1]);
  EXPECT_FALSE(set.flights[1].snapshots[1].velocity_known[1]);  // empty cell
  EXPECT_DOUBLE_EQ(set.flights[1].snapshots[1].omega_rad_s.y(), 70.0);
}

TEST(FlightsFormatTest, ShippedCsvExampleReads) {
  const FlightSet set = read_flights_file(kFlightsDir + "example.csv");
  EXPECT_GE(set.flights.size(), 1u);
}

// each bad file names the field
TEST(FlightsFormatTest, RejectsBadFilesNamingTheField) {
  const std::string good = kGoodFlights;
  auto with = [&](const std::string& from, const std::string& to) {
    const auto at = good.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return good.substr(0, at) + to + good.substr(at + from.size());
  };
  const std::map<std::string, std::string> cases = {
      {with("\"height_m\": 1.6,", "\"height_m\": \"abc\","),
       "flights[0].snapshots[1].height_m: not a number"},
      {with("{\"t_s\": 0.2,", "{"), "flights[0].snapshots[1].t_s: missing"},
      {with("\"t_s\": 0.4", "\"t_s\": 0.1"), "flights[0].snapshots[2].t_s: 0.1 s is not after"},
      {with("\"height_m\": 1.62", "\"height_m\": -1"),
       "flights[0].snapshots[2].height_m: -1 is outside"},
      {with("\"velocity_m_s\": [0, -0.2, 0]", "\"velocity_m_s\": [0, -0.2]"),
       "flights[0].snapshots[2].velocity_m_s: expected [x, y, z]"},
      {with("\"omega_rad_s\": [0, 70, 0]", "\"omega_rad_s\": [0, true, 0]"),
       "flights[1].snapshots[1].omega_rad_s[1]: not a number"},
      {with("\"role\": \"validation\"", "\"role\": \"test\""),
       "flights[1].role: expected \"training\" or"},
      {with("\"design\": \"designs/heldout-swept-18.bamboo.json\"",
            "\"design\": \"designs/none.bamboo.json\""),
       "flights[1].design: "},
      {with("\"design\": \"designs/heldout-swept-18.bamboo.json\"", "\"design\": 7"),
       "flights[1].design: expected a path or an embedded design"},
      {with("\"design\": \"designs/heldout-swept-18.bamboo.json\"",
            "\"design\": {\"format\": \"x\"}"),
       "flights[1].design: format"},
      {with(",\n       {\"t_s\": 0.3, \"height_m\": 1.6, \"velocity_m_s\": [0, 0.1, 0], "
            "\"omega_rad_s\": [0, 70, 0]}",
            ""),
       "flights[1].snapshots: 1 snapshot(s), need at least 2"},
      {with("\"t_s\": 0.3", "\"t_s\": 30"), "flights[1].snapshots: span 30 s"},
      {with("\"omega_rad_s\": 4}", "\"omega_rad_s\": -4}"),
       "uncertainty.omega_rad_s: -4 is outside"},
      {with("bamboo-copter-flights", "bamboo-copter-design"),
       "format: expected \"bamboo-copter-flights\""},
      {with("\"version\": 1", "\"version\": 2"), "version: unsupported 2"},
      {with("\"flights\": [", "\"flights\": 3, \"x\": ["), "flights: expected an array"},
      {good.substr(0, 100), "json: "},
  };
  for (const auto& [text, expected] : cases) {
    try {
      read_flights_json(text, from_flights_dir);
      ADD_FAILURE() << "accepted; expected " << expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << e.what() << "\nexpected: " << expected;
    }
  }
  // a path needs a resolver (the browser embeds designs)
  EXPECT_THROW(read_flights_json(kGoodFlights), InputError);
}

TEST(FlightsFormatTest, RejectsBadCsvNamingLineAndColumn) {
  const std::string header = "flight,design,t_s,height_m,vy_m_s,wy_rad_s\n";
  const std::string row1 = "a,designs/train-classic-20.bamboo.json,0,1.5,0,160\n";
  const std::map<std::string, std::string> cases = {
      {header + row1 + "a,,0.2,abc,0,80\n", "line 3, column height_m: not a number: 'abc'"},
      {header + row1 + "a,,0.2,1.6,nan,80\n", "line 3, column vy_m_s: not a number: 'nan'"},
      {"flight,design,height_m\n" + row1, "line 1: missing column t_s"},
      {header + row1 + "a,,0.2,1.6,0,80,9\n", "line 3: 7 cells, the header has 6"},
      {header + row1, "flight a.snapshots: 1 snapshot(s)"},
      {header + "b,designs/none.bamboo.json,0,1.5,0,160\n", "line 2, column design: "},
      {header + row1 + "a,designs/train-three-20.bamboo.json,0.2,1.6,0,80\n",
       "line 3, column design: flight a already flew"},
      {header + row1 + ",,0.2,1.6,0,80\n", "line 3, column flight: empty"},
      {header + row1 + "a,,0.2,1.6,0,\"80\n", "line 3: unterminated quote"},
      {"# only a comment\n", "csv: no header line"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      read_flights_csv(text, from_flights_dir);
      ADD_FAILURE() << "accepted; expected " << expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos)
          << e.what() << "\nexpected: " << expected;
    }
  }
}

TEST(FlightsFormatTest, FileErrorsNameTheFile) {
  try {
    read_flights_file(kFlightsDir + "no-such.flights.json");
    ADD_FAILURE() << "accepted a missing file";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such.flights.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bamboo
