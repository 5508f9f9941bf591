// Errors that cross every boundary (CLI, wasm, worker) as one readable line.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace bamboo {

/// Bad input from a user or a file; the message names the field and the problem,
/// e.g. "wings[1].outline_mm: self-intersecting at points 3-4".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A number as messages quote it: "%.10g" by default (fewer digits where a message speaks of
/// lengths the user drew, so that 1.5 mm is not 1.499999999 mm).
inline std::string format_number(double x, int significant_digits = 10) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant_digits, x);
  return buffer;
}

}  // namespace bamboo
