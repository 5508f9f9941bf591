// The shortest file value (core/src/io/json_read.cpp) that a design file writes for each
// number, against counting the digits up one by one, for values typed by hand and values
// with every digit used, through the file's unit conversions (mm, degrees).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "bamboo/design.h"
#include "io/json_read.h"

namespace bamboo {
namespace {

double mm_to_m(double mm) { return mm / 1000.0; }
double m_to_mm(double m) { return m * 1000.0; }
double same(double x) { return x; }

struct Conversion {
  const char* name;
  double (*to_file)(double);
  double (*to_si)(double);
};
constexpr Conversion kConversions[] = {
    {"mm", m_to_mm, mm_to_m}, {"deg", rad_to_deg, deg_to_rad}, {"plain", same, same}};

// the fewest digits by counting up, as the writer once did
double counting_up(double si, const Conversion& c) {
  const double x = c.to_file(si);
  for (int digits = 1; digits <= 17; ++digits) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
    const double candidate = std::strtod(buffer, nullptr);
    if (c.to_si(candidate) == si) return candidate;
  }
  return NAN;  // the writer's neighbour search; not reached by these values
}

TEST(ShortestValueTest, SameAsCountingUpForTypedAndFullPrecisionValues) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> full(-300.0, 300.0);
  std::uniform_int_distribution<int> digits(1, 12), whole(-99999, 99999);
  int compared = 0;
  for (const Conversion& c : kConversions) {
    for (int trial = 0; trial < 20000; ++trial) {
      double file_value = full(rng);
      if (trial % 2) {  // as typed: a few digits
        const double scale = std::pow(10.0, digits(rng) % 6);
        file_value = whole(rng) / scale;
      }
      const double si = c.to_si(file_value);
      const double expected = counting_up(si, c);
      if (std::isnan(expected)) continue;
      ASSERT_EQ(json_read::shortest_file_value(si, c.to_file, c.to_si), expected)
          << c.name << " " << file_value;
      ++compared;
    }
  }
  EXPECT_GT(compared, 59000);  // nearly every value has a decimal that gives it back
}

TEST(ShortestValueTest, TypedValuesComeBackAsTyped) {
  EXPECT_EQ(json_read::shortest_file_value(mm_to_m(85.0), m_to_mm, mm_to_m), 85.0);
  EXPECT_EQ(json_read::shortest_file_value(deg_to_rad(12.5), rad_to_deg, deg_to_rad), 12.5);
  EXPECT_EQ(json_read::shortest_file_value(mm_to_m(0.1), m_to_mm, mm_to_m), 0.1);
}

}  // namespace
}  // namespace bamboo
