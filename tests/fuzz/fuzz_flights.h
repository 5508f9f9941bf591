// What the two flights-reader fuzz targets share: design paths resolve to one shipped design
// (as if every named file were it), and a set that reads must write and read back the same.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "bamboo/flights.h"

namespace bamboo::fuzz {

inline std::string any_design(const std::string&) {
  static const std::string text = [] {
    std::ifstream in(std::string(BAMBOO_DATA_DIR) +
                     "/flights/designs/train-classic-20.bamboo.json");
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  }();
  return text;
}

// A set that was read is valid: written (designs embedded) it must read back to the same
// text. The design's file name is written only as a note ("design_file") that the reader
// does not keep, so it is left out here.
inline void check_round_trip(FlightSet set) {
  for (RecordedFlight& flight : set.flights) flight.design_path.clear();
  const std::string written = write_flights_json(set);
  if (write_flights_json(read_flights_json(written)) != written) std::abort();
}

}  // namespace bamboo::fuzz
