// libFuzzer target: the design reader (docs/formats.md). Any input either reads or
// throws InputError; what reads must write and read back to the same design.
#include <cstdlib>
#include <string>

#include "bamboo/io.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto design = bamboo::fuzz::read_or_refuse(
      data, size, [](const std::string& text) { return bamboo::read_design_json(text); });
  if (!design) return 0;
  // a design that was read is valid, so writing it and reading it again must succeed exactly
  const std::string written = bamboo::write_design_json(*design);
  const bamboo::Design again = bamboo::read_design_json(written);
  if (bamboo::write_design_json(again) != written) std::abort();
  return 0;
}
