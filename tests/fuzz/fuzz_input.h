// The fuzz targets' shared first step: the input bytes as text, through a reader that either
// returns a value or refuses the text with InputError (which is not a finding).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "bamboo/error.h"

namespace bamboo::fuzz {

template <typename Read>
auto read_or_refuse(const std::uint8_t* data, std::size_t size, Read read)
    -> std::optional<decltype(read(std::string()))> {
  try {
    return read(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace bamboo::fuzz
