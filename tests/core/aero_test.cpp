// Aerodynamic coefficients (paper 4.1, 5.1): the revolving-plate default against its sources,
// the RBF model against hand-computed values, symmetry, the lookup table's error bound and
// the *.aero.json reader's rejections.
#include "bamboo/aero.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bamboo/error.h"
#include "bamboo/io.h"

namespace bamboo {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kExactTol = 1e-12;         // absolute, identities of the formulas
constexpr double kPeakAngleTol_deg = 0.05;  // of the scan step below
constexpr double kDickinsonTol = 0.15;      // absolute, against the published fit's curves
constexpr double kHandTol = 1e-12;          // absolute, RBF against the values computed by hand

const double kReynoldsSamples[] = {1.0e3, 2.5e3, 7.0e3, 1.0e4, 2.2e4, 3.0e4};

AeroModel two_center_rbf() {
  AeroModel m;
  m.kind = AeroModel::Kind::Rbf;
  m.name = "two centres";
  m.source = "test";
  m.rbf.alpha_weight_per_rad = 2.0;
  m.rbf.reynolds_weight = 1.0e-4;
  m.rbf.centers = {{deg_to_rad(30.0), 1.0e4, 0.5, 1.2}, {deg_to_rad(-60.0), 2.5e4, 0.8, -0.4}};
  return m;
}

// an RBF shaped like a fitted one: eight centres over the range, mixed weights
AeroModel eight_center_rbf() {
  AeroModel m = two_center_rbf();
  m.rbf.centers = {{deg_to_rad(5.0), 3.0e3, 0.05, 0.6}, {deg_to_rad(15.0), 8.0e3, 0.2, 1.1},
                   {deg_to_rad(25.0), 1.5e4, 0.4, 0.9}, {deg_to_rad(40.0), 2.0e4, 0.9, 1.4},
                   {deg_to_rad(55.0), 1.2e4, 1.3, 0.8}, {deg_to_rad(70.0), 2.8e4, 1.8, 0.5},
                   {deg_to_rad(85.0), 6.0e3, 2.2, 0.1}, {deg_to_rad(-35.0), 1.8e4, -0.3, -0.7}};
  return m;
}

std::string data_file(const std::string& name) { return std::string(BAMBOO_DATA_DIR) + "/" + name; }

void expect_same_model(const AeroModel& a, const AeroModel& b) {
  EXPECT_EQ(a.kind, b.kind);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.reynolds_min, b.reynolds_min);
  EXPECT_EQ(a.reynolds_max, b.reynolds_max);
  if (a.kind == AeroModel::Kind::RevolvingPlate) {
    EXPECT_EQ(a.plate.cl_max, b.plate.cl_max);
    EXPECT_EQ(a.plate.cd_normal, b.plate.cd_normal);
    EXPECT_EQ(a.plate.friction, b.plate.friction);
  } else {
    EXPECT_EQ(a.rbf.alpha_weight_per_rad, b.rbf.alpha_weight_per_rad);
    EXPECT_EQ(a.rbf.reynolds_weight, b.rbf.reynolds_weight);
    ASSERT_EQ(a.rbf.centers.size(), b.rbf.centers.size());
    for (std::size_t k = 0; k < a.rbf.centers.size(); ++k) {
      EXPECT_EQ(a.rbf.centers[k].alpha_rad, b.rbf.centers[k].alpha_rad) << "centre " << k;
      EXPECT_EQ(a.rbf.centers[k].reynolds, b.rbf.centers[k].reynolds) << "centre " << k;
      EXPECT_EQ(a.rbf.centers[k].cd_weight, b.rbf.centers[k].cd_weight) << "centre " << k;
      EXPECT_EQ(a.rbf.centers[k].cl_weight, b.rbf.centers[k].cl_weight) << "centre " << k;
    }
  }
}

TEST(Aero, DefaultFileIsTheDefaultModel) {
  const AeroModel file = read_aero_json(read_text_file(data_file("aero/default.aero.json")));
  expect_same_model(file, default_aero_model());
}

// ---- the revolving-plate default ----

TEST(Aero, PlateDragEvenLiftOddExactly) {
  for (const AeroModel& model : {default_aero_model(), eight_center_rbf()}) {
    for (int i = 0; i <= 900; ++i) {
      const double a = deg_to_rad(0.1 * i) + 1e-7 * i;  // off the tidy values too
      for (double re : kReynoldsSamples) {
        const AeroCoefficients p = evaluate(model, a, re);
        const AeroCoefficients m = evaluate(model, -a, re);
        EXPECT_EQ(p.cd, m.cd) << "alpha " << a << " Re " << re;
        EXPECT_EQ(p.cl, -m.cl) << "alpha " << a << " Re " << re;
      }
    }
  }
}

TEST(Aero, PlateLiftPeaksAt45Degrees) {
  const AeroModel model = default_aero_model();
  double best_cl = -1.0, best_deg = 0.0;
  for (int i = 0; i <= 9000; ++i) {
    const double deg = 0.01 * i;
    const double cl = evaluate(model, deg_to_rad(deg), 1.0e4).cl;
    if (cl > best_cl) best_cl = cl, best_deg = deg;
  }
  EXPECT_NEAR(best_deg, 45.0, kPeakAngleTol_deg);
  EXPECT_NEAR(best_cl, model.plate.cl_max, kExactTol);
  // the published quasi-steady peaks of revolving and flapping plates
  EXPECT_GE(best_cl, 1.6);
  EXPECT_LE(best_cl, 1.8);
}

TEST(Aero, PlatePressureForceIsNormalToThePlate) {
  // Usherwood & Ellington 2002: c_d,pressure = c_l tan(alpha)
  const AeroModel model = default_aero_model();
  for (int deg = 1; deg <= 89; ++deg) {
    const double a = deg_to_rad(deg);
    for (double re : kReynoldsSamples) {
      const AeroCoefficients c = evaluate(model, a, re);
      const double pressure = c.cd - model.plate.friction / std::sqrt(re);
      EXPECT_NEAR(pressure, c.cl * std::tan(a), kExactTol * (1.0 + std::tan(a))) << deg << " deg";
    }
  }
}

TEST(Aero, PlateDragAtZeroIsBlasiusFriction) {
  const AeroModel model = default_aero_model();
  for (double re : kReynoldsSamples) {
    const AeroCoefficients c = evaluate(model, 0.0, re);
    EXPECT_NEAR(c.cd, 2.0 * 1.328 / std::sqrt(re), kExactTol) << "Re " << re;
    EXPECT_EQ(c.cl, 0.0);
    // at half a degree the pressure drag is second order: friction still dominates
    const AeroCoefficients small = evaluate(model, deg_to_rad(0.5), re);
    EXPECT_LT(small.cd - c.cd, 0.05 * c.cd) << "Re " << re;
  }
}

TEST(Aero, PlateFollowsDickinson1999Fit) {
  // Dickinson, Lehmann & Sane 1999: C_L = 0.225 + 1.58 sin(2.13 a - 7.20 deg),
  // C_D = 1.92 - 1.55 cos(2.04 a - 9.82 deg); drag compared where pressure dominates
  const AeroModel model = default_aero_model();
  for (int deg = 5; deg <= 85; ++deg) {
    const double cl = 0.225 + 1.58 * std::sin(deg_to_rad(2.13 * deg - 7.20));
    EXPECT_NEAR(evaluate(model, deg_to_rad(deg), 3.0e4).cl, cl, kDickinsonTol) << deg << " deg";
  }
  for (int deg = 30; deg <= 90; ++deg) {
    const double cd = 1.92 - 1.55 * std::cos(deg_to_rad(2.04 * deg - 9.82));
    EXPECT_NEAR(evaluate(model, deg_to_rad(deg), 3.0e4).cd, cd, kDickinsonTol) << deg << " deg";
  }
}

TEST(Aero, ReynoldsIsClampedToTheValidRange) {
  const AeroModel model = default_aero_model();
  const double a = deg_to_rad(20.0);
  const AeroCoefficients low = evaluate(model, a, model.reynolds_min);
  const AeroCoefficients high = evaluate(model, a, model.reynolds_max);
  for (double re : {0.0, -5.0, 1.0, std::numeric_limits<double>::quiet_NaN()}) {
    EXPECT_EQ(evaluate(model, a, re).cd, low.cd) << "Re " << re;
  }
  for (double re : {1.0e6, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(evaluate(model, a, re).cd, high.cd) << "Re " << re;
  }
}

TEST(Aero, AnglesFoldByHalfTurns) {
  const AeroModel model = default_aero_model();
  EXPECT_EQ(fold_alpha_rad(0.5 * kPi), 0.5 * kPi);
  EXPECT_EQ(fold_alpha_rad(-0.5 * kPi), -0.5 * kPi);
  for (int deg = -89; deg <= 89; deg += 7) {
    const double a = deg_to_rad(deg);
    for (int turns : {-3, -1, 1, 2}) {
      const AeroCoefficients c = evaluate(model, a + turns * kPi, 1.0e4);
      const AeroCoefficients ref = evaluate(model, a, 1.0e4);
      EXPECT_NEAR(c.cd, ref.cd, kExactTol) << deg << " deg, " << turns << " half turns";
      EXPECT_NEAR(c.cl, ref.cl, kExactTol) << deg << " deg, " << turns << " half turns";
    }
  }
}

// ---- the RBF model (paper 5.1) ----

TEST(Aero, RbfMatchesHandComputedValues) {
  // one centre at (30 deg, 1e4) with weights (0.5, 1.2), at (20 deg, 1.2e4):
  // r^2 = (2 (-10 deg))^2 + (1e-4 * 2000)^2, ghost r^2 = (2 (50 deg))^2 + 0.2^2
  AeroModel one = two_center_rbf();
  one.rbf.centers.resize(1);
  const AeroCoefficients c1 = evaluate(one, deg_to_rad(20.0), 1.2e4);
  EXPECT_NEAR(c1.cd, 0.44812386429720946, kHandTol);
  EXPECT_NEAR(c1.cl, 0.9658739879823981, kHandTol);
  // the second centre (-60 deg, 2.5e4) adds (0.021071888797250683, 0.010475352508360332)
  const AeroCoefficients c2 = evaluate(two_center_rbf(), deg_to_rad(20.0), 1.2e4);
  EXPECT_NEAR(c2.cd, 0.46919575309446016, kHandTol);
  EXPECT_NEAR(c2.cl, 0.9763493404907584, kHandTol);
}

TEST(Aero, RbfGhostMakesMirroredCentresEquivalent) {
  // a centre at -alpha_k with lift weight -w is the same function as one at +alpha_k with w
  const AeroModel plus = two_center_rbf();
  AeroModel minus = plus;
  for (RbfCenter& k : minus.rbf.centers) k.alpha_rad = -k.alpha_rad, k.cl_weight = -k.cl_weight;
  AeroModel on_axis = plus;
  on_axis.rbf.centers = {{0.0, 1.5e4, 0.7, 3.0}};
  for (int deg = -90; deg <= 90; deg += 3) {
    for (double re : kReynoldsSamples) {
      const AeroCoefficients p = evaluate(plus, deg_to_rad(deg), re);
      const AeroCoefficients m = evaluate(minus, deg_to_rad(deg), re);
      EXPECT_EQ(p.cd, m.cd) << deg << " deg";
      EXPECT_EQ(p.cl, m.cl) << deg << " deg";
      // a centre on alpha = 0 cancels its own lift
      EXPECT_EQ(evaluate(on_axis, deg_to_rad(deg), re).cl, 0.0) << deg << " deg";
    }
  }
}

// ---- the lookup table ----

// max |table - evaluate| over a sampling that falls between the table's nodes
AeroCoefficients max_table_error(const AeroModel& model, const CoefficientTable& table) {
  AeroCoefficients worst;
  const int na = 1999, nr = 307;  // primes, so the samples drift across the cells
  for (int i = 0; i <= na; ++i) {
    const double a = -0.5 * kPi + kPi * i / na;
    for (int j = 0; j <= nr; ++j) {
      const double re = model.reynolds_min + (model.reynolds_max - model.reynolds_min) * j / nr;
      const AeroCoefficients t = table(a, re);
      const AeroCoefficients e = evaluate(model, a, re);
      worst.cd = std::max(worst.cd, std::fabs(t.cd - e.cd));
      worst.cl = std::max(worst.cl, std::fabs(t.cl - e.cl));
    }
  }
  return worst;
}

TEST(Aero, TableErrorIsWithinItsBound) {
  for (const AeroModel& model : {default_aero_model(), two_center_rbf(), eight_center_rbf()}) {
    const CoefficientTable table(model);
    const AeroCoefficients worst = max_table_error(model, table);
    EXPECT_LE(worst.cd, kCoefficientTableTol) << model.name;
    EXPECT_LE(worst.cl, kCoefficientTableTol) << model.name;
    EXPECT_LE(table.error_estimate(), 0.25 * kCoefficientTableTol) << model.name;
    EXPECT_LE(double(table.alpha_count()) * table.reynolds_count(), double(kMaxTableNodes));
  }
}

TEST(Aero, TableKeepsTheSymmetryExactly) {
  for (const AeroModel& model : {default_aero_model(), eight_center_rbf()}) {
    const CoefficientTable table(model);
    for (int i = 0; i <= 1000; ++i) {
      const double a = 0.5 * kPi * i / 1000.0 + 1e-9 * i;
      for (double re : kReynoldsSamples) {
        EXPECT_EQ(table(a, re).cd, table(-a, re).cd) << a;
        EXPECT_EQ(table(a, re).cl, -table(-a, re).cl) << a;
      }
    }
  }
}

TEST(Aero, TableIsFiniteForAnyInput) {
  const AeroModel model = default_aero_model();
  const CoefficientTable table(model);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (double a : {nan, inf, -inf, 1e300, -7.0, 0.0, 1.0}) {
    for (double re : {nan, inf, -inf, -1.0, 0.0, 1e300, 1.0e4}) {
      const AeroCoefficients c = table(a, re);
      EXPECT_TRUE(std::isfinite(c.cd) && std::isfinite(c.cl)) << "alpha " << a << " Re " << re;
    }
  }
  // Re -> 0 at the hub and at rest reads the clamped end of the range
  EXPECT_NEAR(table(0.0, 0.0).cd, evaluate(model, 0.0, model.reynolds_min).cd,
              kCoefficientTableTol);
  EXPECT_NEAR(table(0.3 + 2.0 * kPi, 1.0e4).cl, table(0.3, 1.0e4).cl, kCoefficientTableTol);
}

// the simulator's batched lookup, given tan(alpha / 2), gives exactly what the lookups one by
// one give for alpha, in batches longer than its chunk, with and without half turns (folded
// before the batch, as the flow never has them), a tangent beyond 1 (the 90 degree end), NaN
// and Re outside the range among them
TEST(Aero, TableLookupOfABatchIsTheLookupsOneByOne) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const AeroModel& model : {default_aero_model(), eight_center_rbf()}) {
    const CoefficientTable table(model);
    for (const bool unusual : {false, true}) {
      std::vector<double> alpha, re;
      for (int i = 0; i < 37; ++i) {
        alpha.push_back(0.5 * kPi * std::sin(0.7 * i));  // both signs, within [-pi/2, pi/2]
        re.push_back(500.0 + 3000.0 * i * i);            // below, inside and above the range
      }
      if (unusual) {
        alpha[3] = 2.5;
        alpha[20] = -7.0;
        alpha[30] = nan;
        re[31] = nan;
      }
      std::vector<double> tangent;
      for (const double a : alpha) tangent.push_back(std::tan(0.5 * fold_alpha_rad(a)));
      const std::size_t n = alpha.size();
      std::vector<double> cd(n), cl(n), cd_a(n), cl_a(n), cd_re(n), cl_re(n);
      const CoefficientTable::SlopeArrays slopes{cd_a.data(), cl_a.data(), cd_re.data(),
                                                 cl_re.data()};
      table.lookup(int(n), tangent.data(), re.data(), cd.data(), cl.data(), &slopes);
      for (std::size_t i = 0; i < n; ++i) {
        const CoefficientTable::Slopes one = table.slopes(alpha[i], re[i]);
        EXPECT_EQ(cd[i], one.value.cd) << i;
        EXPECT_EQ(cl[i], one.value.cl) << i;
        EXPECT_EQ(cd_a[i], one.per_rad.cd) << i;
        EXPECT_EQ(cl_a[i], one.per_rad.cl) << i;
        EXPECT_EQ(cd_re[i], one.per_reynolds.cd) << i;
        EXPECT_EQ(cl_re[i], one.per_reynolds.cl) << i;
      }
      std::vector<double> cd_only(n), cl_only(n);
      table.lookup(int(n), tangent.data(), re.data(), cd_only.data(), cl_only.data());
      EXPECT_EQ(cd_only, cd);
      EXPECT_EQ(cl_only, cl);
    }
    // a tangent beyond 1 is the 90 degree end
    const double ends[2] = {-1.0, -1.5}, re[2] = {2e4, 2e4};
    double cd[2], cl[2];
    table.lookup(2, ends, re, cd, cl);
    EXPECT_EQ(cd[1], cd[0]);
    EXPECT_EQ(cl[1], cl[0]);
  }
}

TEST(Aero, TableOfABrokenModelStaysWithinItsNodeBudget) {
  // models built in code skip the reader's checks: huge or NaN weights must not blow up the grid
  for (double w : {std::numeric_limits<double>::quiet_NaN(), 1e300}) {
    AeroModel model = two_center_rbf();
    model.rbf.centers[0].cl_weight = w;
    const CoefficientTable table(model);
    EXPECT_LE(double(table.alpha_count()) * table.reynolds_count(), double(kMaxTableNodes)) << w;
  }
}

// ---- the file format ----

TEST(Aero, WriteThenReadGivesTheSameModel) {
  expect_same_model(read_aero_json(write_aero_json(default_aero_model())), default_aero_model());
  AeroModel awkward = eight_center_rbf();
  awkward.rbf.centers.push_back({1.0 / 3.0, 12345.678901234, 1.0 / 7.0, -std::sqrt(2.0)});
  awkward.rbf.centers.push_back({-0.5 * kPi, 1.0e3, 1e-17, 0.0});
  awkward.reynolds_min = 512.5;
  awkward.name = "fitted \"8 centres\"";
  expect_same_model(read_aero_json(write_aero_json(awkward)), awkward);
}

Json rbf_json() { return Json::parse(write_aero_json(eight_center_rbf())); }
Json plate_json() { return Json::parse(write_aero_json(default_aero_model())); }

void expect_rejected(const std::string& text, const std::string& message) {
  try {
    read_aero_json(text);
    ADD_FAILURE() << "accepted, expected \"" << message << "\"";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos)
        << "got \"" << e.what() << "\", expected \"" << message << "\"";
  }
}

TEST(Aero, EachRejectionNamesItsField) {
  struct Case {
    Json json;
    std::string message;
  };
  std::vector<Case> cases;
  auto plate = [&](auto edit, const std::string& message) {
    Json j = plate_json();
    edit(j);
    cases.push_back({j, message});
  };
  auto rbf = [&](auto edit, const std::string& message) {
    Json j = rbf_json();
    edit(j);
    cases.push_back({j, message});
  };
  plate([](Json& j) { j["format"] = "bamboo-copter-design"; },
        "format: expected \"bamboo-copter-aero\"");
  plate([](Json& j) { j["version"] = 2; }, "version: unsupported 2");
  plate([](Json& j) { j.erase("name"); }, "name: missing");
  plate([](Json& j) { j["name"] = 5; }, "name: expected a string");
  plate([](Json& j) { j["model"] = "xfoil"; }, "model: unknown kind \"xfoil\"");
  plate([](Json& j) { j.erase("model"); }, "model: missing");
  plate([](Json& j) { j["reynolds_range"] = "1e3..3e4"; }, "reynolds_range: expected [min, max]");
  plate([](Json& j) { j["reynolds_range"] = {3e4, 1e3}; }, "reynolds_range: min must be below max");
  plate([](Json& j) { j["reynolds_range"][0] = 0; }, "reynolds_range[0]: must be positive");
  plate([](Json& j) { j.erase("parameters"); }, "parameters: missing");
  plate([](Json& j) { j["parameters"]["cl_max"] = "big"; }, "parameters.cl_max: not a number");
  plate([](Json& j) { j["parameters"]["friction"] = -1; },
        "parameters.friction: must be within 0..100");
  plate([](Json& j) { j["parameters"].erase("cd_normal"); }, "parameters.cd_normal: missing");
  rbf([](Json& j) { j.erase("distance_weights"); }, "distance_weights: missing");
  rbf([](Json& j) { j["distance_weights"]["reynolds"] = 0; },
      "distance_weights.reynolds: must be positive");
  rbf([](Json& j) { j["distance_weights"]["alpha_per_rad"] = -2; },
      "distance_weights.alpha_per_rad: must be positive");
  rbf([](Json& j) { j["centers"] = Json::array(); }, "centers: at least one centre");
  rbf([](Json& j) { j["centers"] = Json::object(); }, "centers: expected an array");
  rbf([](Json& j) { j["centers"][2]["reynolds"] = -5; }, "centers[2].reynolds: must be positive");
  rbf([](Json& j) { j["centers"][1]["alpha_deg"] = 120; },
      "centers[1].alpha_deg: must be within -90..90");
  rbf([](Json& j) { j["centers"][0].erase("cd_weight"); }, "centers[0].cd_weight: missing");
  rbf([](Json& j) { j["centers"][3]["cl_weight"] = nullptr; },
      "centers[3].cl_weight: not a number, got null");
  rbf([](Json& j) { j["centers"][4] = 7; }, "centers[4]: expected an object");
  rbf(
      [](Json& j) {
        while (j["centers"].size() <= std::size_t(kMaxRbfCenters))
          j["centers"].push_back(j["centers"][0]);
      },
      "centers: 257 centres, at most 256");
  for (const Case& c : cases) {
    SCOPED_TRACE(c.message);
    expect_rejected(c.json.dump(), c.message);
  }
  expect_rejected("{\"format\": ", "json: ");
  expect_rejected("[1, 2]", "aero: expected a JSON object");
  expect_rejected(std::string(kMaxFileBytes + 1, ' '), "file: larger than 1 MiB");
  // an overflowing number never becomes an infinite coefficient
  std::string huge = plate_json().dump();
  const std::string key = "\"cl_max\":1.7";
  huge.replace(huge.find(key), key.size(), "\"cl_max\":1e999");
  expect_rejected(huge, "json: number overflow");
}

TEST(Aero, WriterRefusesNonFiniteNumbers) {
  AeroModel model = default_aero_model();
  model.plate.cl_max = std::numeric_limits<double>::quiet_NaN();
  try {
    write_aero_json(model);
    ADD_FAILURE() << "wrote a NaN";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plate.cl_max: not a finite number"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace bamboo
