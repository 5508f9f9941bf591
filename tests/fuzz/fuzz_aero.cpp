// libFuzzer target: the coefficient reader (*.aero.json). Any input either reads or throws
// InputError; what reads must evaluate to finite coefficients and survive a write and read.
#include <cmath>
#include <cstdlib>
#include <string>

#include "bamboo/io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto model = bamboo::fuzz::read_or_refuse(
      data, size, [](const std::string& text) { return bamboo::read_aero_json(text); });
  if (!model) return 0;
  for (const double alpha_deg : {-90.0, -20.0, 0.0, 7.0, 45.0, 90.0, 200.0}) {
    for (const double reynolds : {0.0, 500.0, 5000.0, 1e5}) {
      const bamboo::AeroCoefficients c =
          bamboo::evaluate(*model, bamboo::deg_to_rad(alpha_deg), reynolds);
      if (!std::isfinite(c.cd) || !std::isfinite(c.cl)) std::abort();
    }
  }
  bamboo::read_aero_json(bamboo::write_aero_json(*model));  // throws, and so fails, if it cannot
  return 0;
}
