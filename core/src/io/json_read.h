// JSON reading shared by the file readers (designs, coefficients, flights): parsing with the
// size and nesting limits, and lookups whose errors name the field ("path: reason").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "bamboo/design.h"

namespace bamboo::json_read {

using Json = nlohmann::ordered_json;

/// "number" for any numeric kind, else nlohmann's type name ("string", "null", ...).
const char* type_name(const Json& value);

/// The shortest decimal file value whose conversion `to_si` gives back `si` exactly, so that
/// read(write(x)) == x and a file that said 85 says 85 again (not 85.00000000000001).
double shortest_file_value(double si, double (*to_file)(double), double (*to_si)(double));

/// Parses `text`, refusing files over 1 MiB and nesting deeper than 64 levels (nlohmann copies
/// and dumps recursively); syntax errors and overflowing numbers keep nlohmann's position.
Json parse(const std::string& text);

/// object[key], or InputError "path: missing".
const Json& member(const Json& object, const std::string& key, const std::string& path);

/// object[key], or InputError "path.key: missing"; `path` is the object's own path, like the
/// field readers below.
const Json& required_member(const Json& object, const std::string& key, const std::string& path);

/// object[key] that must be an object.
const Json& object_member(const Json& object, const std::string& key, const std::string& path);

// Field readers that take the path of the object holding the field ("" at the top level) and
// name the field in their errors: "flights[3].snapshots[1].height_m: not a number, got string".

/// "path.key", or "key" at the top level.
std::string field(const std::string& path, const std::string& key);

/// Checks that `root` is an object with this "format" and "version" 1; `what` names the file
/// kind when root is not an object.
void check_header(const Json& root, const std::string& format, const std::string& what);

/// InputError "path: ..." unless x is finite and within [lo, hi].
void check_range(double x, double lo, double hi, const std::string& path);

/// A number within [lo, hi]; `path` is the value's own path.
double number(const Json& value, const std::string& path, double lo, double hi);

/// object[key] as a number within [lo, hi]: required, or `fallback` when absent.
double number_member(const Json& object, const std::string& key, const std::string& path, double lo,
                     double hi);
double optional_number(const Json& object, const std::string& key, const std::string& path,
                       double lo, double hi, double fallback);

/// object[key] as a string of at most max_bytes, or `fallback` when absent.
std::string text_member(const Json& object, const std::string& key, const std::string& path,
                        const std::string& fallback, std::size_t max_bytes = 200);

/// A design file's text read and validated (validate_design), for a file that names or embeds
/// designs; errors start with `path`, the field that holds it.
Design nested_design(const std::string& text, const std::string& path);

}  // namespace bamboo::json_read
