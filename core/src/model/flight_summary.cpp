// One simulated flight in four numbers; see bamboo/flight_summary.h.
#include "bamboo/flight_summary.h"

namespace bamboo {

FlightSummary summarize(const Flight& flight) {
  FlightSummary s;
  s.flight_time_s = flight.flight_time_s;
  s.max_height_m = flight.max_height_m;
  s.failed = flight.failed;
  s.failure_time_s = flight.failure_time_s;
  return s;
}

}  // namespace bamboo
