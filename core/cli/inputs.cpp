// Inputs of the `bamboo` command: every message names the file or the option it is about.
#include "inputs.h"

#include <cmath>

#include "bamboo/error.h"
#include "bamboo/io.h"

namespace bamboo::cli {
namespace {

// the reader names the field; the command adds the file
template <typename Read>
auto read_named(const std::string& path, Read read) {
  const std::string text = read_text_file(path);  // its errors already start with the path
  try {
    return read(text);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace

Design load_design(const std::string& path) { return read_named(path, read_design_json); }

AeroModel load_aero(const Args& args) {
  if (!args.has("aero")) return default_aero_model();
  return read_named(args.text("aero"), read_aero_json);
}

double number_within(const Args& args, const std::string& name, double fallback, double min,
                     double max) {
  const double x = args.number(name, fallback);
  if (x < min || x > max) {
    throw InputError("--" + name + ": must be within " + format_number(min) + ".." +
                     format_number(max) + ", got " + format_number(x));
  }
  return x;
}

int integer_within(const Args& args, const std::string& name, int fallback, int min, int max) {
  const double x = number_within(args, name, fallback, min, max);
  if (x != std::floor(x))
    throw InputError("--" + name + ": expected a whole number, got " + format_number(x));
  return static_cast<int>(x);
}

}  // namespace bamboo::cli
