// JSON reading shared by the file readers; see io/json_read.h.
#include "io/json_read.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "bamboo/error.h"
#include "bamboo/io.h"
#include "io/text_check.h"

namespace bamboo::json_read {
namespace {

constexpr int kMaxNesting = 64;

// nlohmann's parser is iterative, but copying and dumping are recursive: refuse deep nesting
// before parsing, with the line where it happens
void check_nesting(const std::string& text) {
  int depth = 0;
  int line = 1;
  bool in_string = false;
  bool escaped = false;
  for (const char ch : text) {
    if (ch == '\n') ++line;
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (ch == '\\') {
        escaped = true;
      } else if (ch == '"') {
        in_string = false;
      }
    } else if (ch == '"') {
      in_string = true;
    } else if (ch == '[' || ch == '{') {
      if (++depth > kMaxNesting) {
        throw InputError("json: nested deeper than " + std::to_string(kMaxNesting) +
                         " levels at line " + std::to_string(line));
      }
    } else if (ch == ']' || ch == '}') {
      --depth;
    }
  }
}

}  // namespace

const char* type_name(const Json& value) {
  return value.is_number() ? "number" : value.type_name();
}

// Most file values have a few decimals (typed, or drawn on the app's 0.001 mm grid): k / 10^p
// is then the double strtod gives for that decimal (one correctly rounded division), found
// without formatting; counting digits with snprintf and strtod, the rest, cost a large
// design 32 000 of those per edit.
double shortest_file_value(double si, double (*to_file)(double), double (*to_si)(double)) {
  const double x = to_file(si);
  const auto gives_back = [&](double candidate) { return to_si(candidate) == si; };
  constexpr double kExactInteger = 9007199254740992.0;  // 2^53
  double power = 1.0;
  for (int decimals = 0; decimals <= 6; ++decimals, power *= 10.0) {
    const double scaled = std::nearbyint(x * power);
    if (!(std::abs(scaled) < kExactInteger)) break;
    const double candidate = scaled / power;
    if (gives_back(candidate)) return candidate;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    char buffer[40];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
    const double candidate = std::strtod(buffer, nullptr);
    if (gives_back(candidate)) return candidate;
  }
  // the conversion is off by an ulp: try the neighbours of x
  double below = x, above = x;
  for (int step = 0; step < 4; ++step) {
    below = std::nextafter(below, -HUGE_VAL);
    above = std::nextafter(above, HUGE_VAL);
    if (gives_back(below)) return below;
    if (gives_back(above)) return above;
  }
  return x;
}

Json parse(const std::string& text) {
  if (text.size() > kMaxFileBytes) {
    throw InputError("file: larger than 1 MiB (" + std::to_string(text.size()) + " bytes)");
  }
  text_check::check_utf8_text(text);
  check_nesting(text);
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    // drop nlohmann's "[json.exception.parse_error.101] " prefix, keep "line L, column C";
    // a number too large for a double ("1e400") arrives here as out_of_range, quoting only
    // that number. A syntax error's "; last read: '...'" would quote the file, which may be
    // any file a flights file names: dropped.
    std::string message = e.what();
    const auto bracket = message.find("] ");
    if (bracket != std::string::npos) message = message.substr(bracket + 2);
    const auto quote = message.find("; last read");
    if (quote != std::string::npos) message = message.substr(0, quote);
    throw InputError("json: " + message);
  }
}

const Json& member(const Json& object, const std::string& key, const std::string& path) {
  const auto it = object.find(key);
  if (it == object.end()) throw InputError(path + ": missing");
  return *it;
}

const Json& required_member(const Json& object, const std::string& key, const std::string& path) {
  return member(object, key, field(path, key));
}

const Json& object_member(const Json& object, const std::string& key, const std::string& path) {
  const Json& value = member(object, key, path);
  if (!value.is_object()) throw InputError(path + ": expected an object, got " + type_name(value));
  return value;
}

std::string field(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

void check_header(const Json& root, const std::string& format, const std::string& what) {
  if (!root.is_object())
    throw InputError(what + ": expected a JSON object, got " + type_name(root));
  const Json& given = member(root, "format", "format");
  if (!given.is_string() || given.get<std::string>() != format) {
    throw InputError("format: expected \"" + format + "\"");
  }
  const Json& version = member(root, "version", "version");
  if (!version.is_number())
    throw InputError(std::string("version: not a number, got ") + type_name(version));
  if (!version.is_number_integer() || version.get<long long>() != 1) {
    throw InputError("version: unsupported " + version.dump() + " (this reader knows version 1)");
  }
}

void check_range(double x, double lo, double hi, const std::string& path) {
  if (!std::isfinite(x)) throw InputError(path + ": not a finite number");
  if (x < lo || x > hi) {
    throw InputError(path + ": " + format_number(x) + " is outside " + format_number(lo) + ".." +
                     format_number(hi));
  }
}

double number(const Json& value, const std::string& path, double lo, double hi) {
  if (!value.is_number()) throw InputError(path + ": not a number, got " + type_name(value));
  const double x = value.get<double>();
  check_range(x, lo, hi, path);
  return x;
}

double number_member(const Json& object, const std::string& key, const std::string& path, double lo,
                     double hi) {
  const std::string where = field(path, key);
  return number(member(object, key, where), where, lo, hi);
}

double optional_number(const Json& object, const std::string& key, const std::string& path,
                       double lo, double hi, double fallback) {
  return object.contains(key) ? number_member(object, key, path, lo, hi) : fallback;
}

std::string text_member(const Json& object, const std::string& key, const std::string& path,
                        const std::string& fallback, std::size_t max_bytes) {
  const auto it = object.find(key);
  if (it == object.end()) return fallback;
  const std::string where = field(path, key);
  if (!it->is_string()) throw InputError(where + ": expected a string, got " + type_name(*it));
  std::string value = it->get<std::string>();
  if (value.size() > max_bytes)
    throw InputError(where + ": longer than " + std::to_string(max_bytes) + " bytes");
  return value;
}

Design nested_design(const std::string& text, const std::string& path) {
  try {
    Design design = read_design_json(text);
    validate_design(design);
    return design;
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace bamboo::json_read
