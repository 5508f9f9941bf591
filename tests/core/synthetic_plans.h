// The shipped synthetic flight plan (data/flights/) for the fit tests, whole or cut down.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "bamboo/fit.h"
#include "bamboo/io.h"

namespace bamboo::test {

inline const std::string kFlightsDir = std::string(BAMBOO_DATA_DIR) + "/flights/";

/// A file of data/flights/ by its path there (the plan's and flights' design resolver).
inline std::string from_flights_dir(const std::string& path) {
  return read_text_file(kFlightsDir + path);
}

inline SyntheticPlan shipped_plan() {
  return read_synthetic_plan_json(from_flights_dir("synthetic-plan.json"), from_flights_dir);
}

/// The shipped plan with only the named flights, with its noise or without.
inline SyntheticPlan plan_of(const std::vector<std::string>& names, bool noise) {
  SyntheticPlan plan = shipped_plan();
  std::vector<SyntheticFlightPlan> kept;
  for (const std::string& name : names) {
    for (const SyntheticFlightPlan& f : plan.flights) {
      if (f.name == name) kept.push_back(f);
    }
  }
  EXPECT_EQ(kept.size(), names.size());
  plan.flights = kept;
  if (!noise) plan.noise = MeasurementUncertainty{};
  return plan;
}

}  // namespace bamboo::test
