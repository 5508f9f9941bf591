// One simulated flight in four numbers: how long, how high, and whether and when it failed
// (paper 3, the red X).
#pragma once

#include "bamboo/flight.h"

namespace bamboo {

struct FlightSummary {
  double flight_time_s = 0.0;
  double max_height_m = 0.0;
  bool failed = false;
  double failure_time_s = -1.0;
};

FlightSummary summarize(const Flight& flight);

}  // namespace bamboo
