// The recorded-flights formats (README, "Flight data"): *.flights.json and the hand-filled CSV.
// Every rejection names the field, e.g. "flights[3].snapshots[1].height_m: not a number".
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>

#include "bamboo/error.h"
#include "bamboo/flights.h"
#include "bamboo/io.h"
#include "io/json_read.h"
#include "io/text_check.h"

namespace bamboo {

namespace {

using json_read::check_header;
using json_read::check_range;
using json_read::field;
using json_read::Json;
using json_read::number;
using json_read::number_member;
using json_read::required_member;
using json_read::text_member;
using json_read::type_name;

constexpr const char* kFormat = "bamboo-copter-flights";
constexpr int kVersion = 1;

// plausible ranges of measured values: beyond them the numbers are a typo, not a flight
constexpr double kMaxHeight_m = 100.0;
constexpr double kMaxSpeed_m_s = 50.0;
constexpr double kMaxOmega_rad_s = 3000.0;
constexpr double kMaxTime_s = 3600.0;

// [x, y, z] where a null component was not measured
void read_vector(const Json& value, const std::string& path, double bound, Eigen::Vector3d& out,
                 std::array<bool, 3>& known) {
  if (!value.is_array() || value.size() != 3) {
    throw InputError(path + ": expected [x, y, z] (null for a component not measured)");
  }
  for (int i = 0; i < 3; ++i) {
    const std::string item = path + "[" + std::to_string(i) + "]";
    known[i] = !value[i].is_null();
    out[i] = known[i] ? number(value[i], item, -bound, bound) : 0.0;
  }
}

FlightRole parse_role(const std::string& text, const std::string& path) {
  if (text == "training") return FlightRole::Training;
  if (text == "validation") return FlightRole::Validation;
  throw InputError(path + ": expected \"training\" or \"validation\", got \"" + text + "\"");
}

MeasurementUncertainty read_uncertainty(const Json& value, const std::string& path) {
  if (!value.is_object()) throw InputError(path + ": expected an object, got " + type_name(value));
  MeasurementUncertainty u;
  u.given = true;
  u.height_m = number_member(value, "height_m", path, 0.0, kMaxHeight_m);
  u.velocity_m_s = number_member(value, "velocity_m_s", path, 0.0, kMaxSpeed_m_s);
  u.omega_rad_s = number_member(value, "omega_rad_s", path, 0.0, kMaxOmega_rad_s);
  return u;
}

// the checks every flight passes, whichever file it came from
void check_snapshots(const RecordedFlight& flight, const std::string& path) {
  if (flight.snapshots.size() < 2) {
    throw InputError(path + ".snapshots: " + std::to_string(flight.snapshots.size()) +
                     " snapshot(s), need at least 2 (the first is the initial condition)");
  }
  if (flight.snapshots.size() > static_cast<std::size_t>(kMaxSnapshots)) {
    throw InputError(path + ".snapshots: more than " + std::to_string(kMaxSnapshots));
  }
  for (std::size_t i = 1; i < flight.snapshots.size(); ++i) {
    if (flight.snapshots[i].t_s <= flight.snapshots[i - 1].t_s) {
      throw InputError(path + ".snapshots[" + std::to_string(i) +
                       "].t_s: " + format_number(flight.snapshots[i].t_s) +
                       " s is not after the previous snapshot (" +
                       format_number(flight.snapshots[i - 1].t_s) + " s)");
    }
  }
  const double span = flight.snapshots.back().t_s - flight.snapshots.front().t_s;
  if (span > kMaxFlightSpan_s) {
    throw InputError(path + ".snapshots: span " + format_number(span) + " s, at most " +
                     format_number(kMaxFlightSpan_s) + " s");
  }
}

// designs read once per path; errors name the flight's design field
class DesignCache {
 public:
  explicit DesignCache(const DesignResolver& resolve) : resolve_(resolve) {}

  const Design& by_path(const std::string& file_path, const std::string& field) {
    auto it = designs_.find(file_path);
    if (it != designs_.end()) return it->second;
    if (!resolve_)
      throw InputError(field + ": design paths cannot be opened here; embed the design");
    std::string text;
    try {
      text = resolve_(file_path);
    } catch (const InputError& e) {
      throw InputError(field + ": " + e.what());
    }
    return designs_
        .emplace(file_path, json_read::nested_design(text, field + " (" + file_path + ")"))
        .first->second;
  }

 private:
  const DesignResolver& resolve_;
  std::map<std::string, Design> designs_;
};

FlightSnapshot read_snapshot(const Json& value, const std::string& path) {
  if (!value.is_object()) throw InputError(path + ": expected an object, got " + type_name(value));
  FlightSnapshot s;
  s.t_s = number_member(value, "t_s", path, -kMaxTime_s, kMaxTime_s);
  s.height_m = number_member(value, "height_m", path, 0.0, kMaxHeight_m);
  read_vector(required_member(value, "velocity_m_s", path), path + ".velocity_m_s", kMaxSpeed_m_s,
              s.velocity_m_s, s.velocity_known);
  read_vector(required_member(value, "omega_rad_s", path), path + ".omega_rad_s", kMaxOmega_rad_s,
              s.omega_rad_s, s.omega_known);
  return s;
}

RecordedFlight read_flight(const Json& value, const std::string& path, DesignCache& designs,
                           const MeasurementUncertainty& file_uncertainty, std::size_t index) {
  if (!value.is_object()) throw InputError(path + ": expected an object, got " + type_name(value));
  RecordedFlight flight;
  flight.name = text_member(value, "name", path, "flight " + std::to_string(index + 1));
  flight.role = parse_role(text_member(value, "role", path, "training"), path + ".role");

  const Json& design = required_member(value, "design", path);
  if (design.is_string()) {
    flight.design_path = design.get<std::string>();
    flight.design = designs.by_path(flight.design_path, path + ".design");
  } else if (design.is_object()) {
    flight.design = json_read::nested_design(design.dump(), path + ".design");
  } else {
    throw InputError(path + ".design: expected a path or an embedded design, got " +
                     type_name(design));
  }

  const Json& snapshots = required_member(value, "snapshots", path);
  if (!snapshots.is_array())
    throw InputError(path + ".snapshots: expected an array, got " + type_name(snapshots));
  if (snapshots.size() > static_cast<std::size_t>(kMaxSnapshots)) {
    throw InputError(path + ".snapshots: more than " + std::to_string(kMaxSnapshots));
  }
  for (std::size_t i = 0; i < snapshots.size(); ++i) {
    flight.snapshots.push_back(
        read_snapshot(snapshots[i], path + ".snapshots[" + std::to_string(i) + "]"));
  }
  check_snapshots(flight, path);

  flight.uncertainty = value.contains("uncertainty")
                           ? read_uncertainty(value["uncertainty"], path + ".uncertainty")
                           : file_uncertainty;
  return flight;
}

Json vector_json(const Eigen::Vector3d& v, const std::array<bool, 3>& known) {
  Json out = Json::array();
  for (int i = 0; i < 3; ++i) out.push_back(known[i] ? Json(v[i]) : Json(nullptr));
  return out;
}

// indented JSON with arrays of numbers (points, vectors) kept on one line
void pretty(const Json& value, const std::string& pad, std::ostringstream& out) {
  const auto primitive = [](const Json& v) { return v.is_primitive(); };
  const bool flat_array =
      value.is_array() && std::all_of(value.begin(), value.end(), [&](const Json& v) {
        return v.is_primitive() || (v.is_array() && std::all_of(v.begin(), v.end(), primitive));
      });
  if (!value.is_structured() || value.empty() || flat_array) {
    out << value.dump();
    return;
  }
  const std::string inner = pad + "  ";
  out << (value.is_object() ? "{\n" : "[\n");
  bool first = true;
  for (auto it = value.begin(); it != value.end(); ++it) {
    out << (first ? "" : ",\n") << inner;
    if (value.is_object()) out << Json(it.key()).dump() << ": ";
    pretty(*it, inner, out);
    first = false;
  }
  out << "\n" << pad << (value.is_object() ? "}" : "]");
}

// ---- CSV ----

std::vector<std::string> split_csv_line(const std::string& line, int line_number) {
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (quoted) {
      if (ch == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else if (ch == '"') {
        quoted = false;
      } else {
        cells.back() += ch;
      }
    } else if (ch == '"') {
      quoted = true;
    } else if (ch == ',') {
      cells.emplace_back();
    } else {
      cells.back() += ch;
    }
  }
  if (quoted) throw InputError("line " + std::to_string(line_number) + ": unterminated quote");
  for (std::string& cell : cells) {
    const auto first = cell.find_first_not_of(" \t");
    const auto last = cell.find_last_not_of(" \t");
    cell = first == std::string::npos ? "" : cell.substr(first, last - first + 1);
  }
  return cells;
}

// A plain decimal number ("-1.5", "2e-3"); strtod alone would also take hex ("0x1p3"),
// "inf" and "nan". Returns "" or why the cell is not one.
std::string parse_decimal(const std::string& text, double& out) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  if (text.compare(i, 2, "0x") == 0 || text.compare(i, 2, "0X") == 0) {
    return "hex numbers are not accepted; write it in decimal";
  }
  const auto digits = [&] {
    const std::size_t from = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i - from;
  };
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  bool ok = mantissa > 0;
  if (ok && i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    ok = digits() > 0;
  }
  if (!ok || i != text.size()) return "not a number";
  out = std::strtod(text.c_str(), nullptr);
  return std::isfinite(out) ? "" : "not a finite number";
}

// Line ends as any editor saves them: "\r\n", "\n", or a lone "\r" (old Mac, some
// spreadsheet exports), all made "\n".
std::string unix_line_ends(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '\r') {
      out += text[i];
    } else if (i + 1 >= text.size() || text[i + 1] != '\n') {
      out += '\n';
    }
  }
  return out;
}

const char* const kCsvVelocity[3] = {"vx_m_s", "vy_m_s", "vz_m_s"};
const char* const kCsvOmega[3] = {"wx_rad_s", "wy_rad_s", "wz_rad_s"};

}  // namespace

const char* role_name(FlightRole role) {
  return role == FlightRole::Training ? "training" : "validation";
}

FlightSet read_flights_json(const std::string& text, const DesignResolver& resolve) {
  const Json root = json_read::parse(text);
  check_header(root, kFormat, "flights file");

  FlightSet set;
  set.name = text_member(root, "name", "", "");
  set.source = text_member(root, "source", "", "", 4000);
  const auto synthetic = root.find("synthetic");
  if (synthetic != root.end()) {
    if (!synthetic->is_boolean())
      throw InputError("synthetic: expected true or false, got " +
                       std::string(type_name(*synthetic)));
    set.synthetic = synthetic->get<bool>();
  }
  const MeasurementUncertainty file_uncertainty =
      root.contains("uncertainty") ? read_uncertainty(root["uncertainty"], "uncertainty")
                                   : MeasurementUncertainty{};

  const auto flights = root.find("flights");
  if (flights == root.end()) throw InputError("flights: missing");
  if (!flights->is_array())
    throw InputError("flights: expected an array, got " + std::string(type_name(*flights)));
  if (flights->empty()) throw InputError("flights: empty");
  if (flights->size() > static_cast<std::size_t>(kMaxFlights)) {
    throw InputError("flights: more than " + std::to_string(kMaxFlights));
  }
  DesignCache designs(resolve);
  for (std::size_t i = 0; i < flights->size(); ++i) {
    set.flights.push_back(read_flight((*flights)[i], "flights[" + std::to_string(i) + "]", designs,
                                      file_uncertainty, i));
  }
  return set;
}

std::string write_flights_json(const FlightSet& set) {
  // hand-assembled so that each snapshot reads as one line
  std::ostringstream out;
  out << "{\n  \"format\": \"" << kFormat << "\",\n  \"version\": " << kVersion << ",\n";
  out << "  \"name\": " << Json(set.name).dump() << ",\n";
  out << "  \"synthetic\": " << (set.synthetic ? "true" : "false") << ",\n";
  out << "  \"source\": " << Json(set.source).dump() << ",\n";
  out << "  \"flights\": [";
  for (std::size_t f = 0; f < set.flights.size(); ++f) {
    const RecordedFlight& flight = set.flights[f];
    out << (f ? ",\n" : "\n") << "    {\n";
    out << "      \"name\": " << Json(flight.name).dump() << ",\n";
    out << "      \"role\": \"" << role_name(flight.role) << "\",\n";
    if (flight.uncertainty.given) {
      const Json u = {{"height_m", flight.uncertainty.height_m},
                      {"velocity_m_s", flight.uncertainty.velocity_m_s},
                      {"omega_rad_s", flight.uncertainty.omega_rad_s}};
      out << "      \"uncertainty\": " << u.dump() << ",\n";
    }
    if (!flight.design_path.empty())
      out << "      \"design_file\": " << Json(flight.design_path).dump() << ",\n";
    const Json design = Json::parse(write_design_json(flight.design));
    out << "      \"design\": ";
    pretty(design, "      ", out);
    out << ",\n";
    out << "      \"snapshots\": [";
    for (std::size_t i = 0; i < flight.snapshots.size(); ++i) {
      const FlightSnapshot& s = flight.snapshots[i];
      const Json row = {{"t_s", s.t_s},
                        {"height_m", s.height_m},
                        {"velocity_m_s", vector_json(s.velocity_m_s, s.velocity_known)},
                        {"omega_rad_s", vector_json(s.omega_rad_s, s.omega_known)}};
      out << (i ? ",\n" : "\n") << "        " << row.dump();
    }
    out << "\n      ]\n    }";
  }
  out << "\n  ]\n}";
  return out.str();
}

namespace {

// the header line: column name -> index; the columns every file needs are there
std::map<std::string, int> csv_columns(const std::vector<std::string>& cells,
                                       const std::string& where) {
  std::map<std::string, int> column;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (column.count(cells[i])) throw InputError(where + ": column " + cells[i] + " appears twice");
    column[cells[i]] = static_cast<int>(i);
  }
  if (cells.size() == 1 && cells[0].find(';') != std::string::npos) {
    throw InputError(where +
                     ": the columns are separated by ';'; save the file as CSV with commas");
  }
  for (const char* required : {"flight", "design", "t_s", "height_m"}) {
    if (!column.count(required))
      throw InputError(where + ": missing column " + std::string(required));
  }
  return column;
}

// a flight's first row: its role and design
RecordedFlight csv_flight(const std::string& name, const std::string& role_text,
                          const std::string& design_path, DesignCache& designs,
                          const std::string& where) {
  RecordedFlight flight;
  flight.name = name;
  flight.role = parse_role(role_text, where + ", column role");
  if (design_path.empty()) throw InputError(where + ", column design: empty");
  flight.design_path = design_path;
  flight.design = designs.by_path(design_path, where + ", column design");
  return flight;
}

}  // namespace

FlightSet read_flights_csv(const std::string& text, const DesignResolver& resolve) {
  if (text.size() > kMaxFileBytes) throw InputError("file: larger than 1 MiB");
  text_check::check_utf8_text(text);
  std::istringstream stream(unix_line_ends(text));
  std::string line;
  int line_number = 0;
  std::map<std::string, int> column;  // header name -> index
  std::vector<std::string> header;
  FlightSet set;
  std::map<std::string, std::size_t> flight_index;
  DesignCache designs(resolve);

  while (std::getline(stream, line)) {
    ++line_number;
    if (line_number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line = line.substr(3);  // BOM
    if (line.find_first_not_of(" \t,") == std::string::npos ||
        line[line.find_first_not_of(" \t")] == '#')
      continue;
    const std::vector<std::string> cells = split_csv_line(line, line_number);
    const std::string where = "line " + std::to_string(line_number);

    if (header.empty()) {
      header = cells;
      column = csv_columns(cells, where);
      continue;
    }
    if (cells.size() > header.size()) {
      throw InputError(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                       std::to_string(header.size()));
    }
    auto cell = [&](const std::string& name) -> std::string {
      const auto it = column.find(name);
      if (it == column.end() || it->second >= static_cast<int>(cells.size())) return "";
      return cells[static_cast<std::size_t>(it->second)];
    };
    // an empty cell is an unmeasured value; anything else must be a number
    auto value = [&](const std::string& name, double lo, double hi, bool& known) {
      const std::string raw = cell(name);
      known = !raw.empty();
      if (!known) return 0.0;
      double x = 0.0;
      const std::string problem = parse_decimal(raw, x);
      if (!problem.empty())
        throw InputError(where + ", column " + name + ": " + problem + ": '" + raw + "'");
      check_range(x, lo, hi, where + ", column " + name);
      return x;
    };

    const std::string name = cell("flight");
    if (name.empty()) throw InputError(where + ", column flight: empty");
    const std::string design_path = cell("design");
    const std::string role_text = cell("role").empty() ? "training" : cell("role");
    auto found = flight_index.find(name);
    if (found == flight_index.end()) {
      if (set.flights.size() >= static_cast<std::size_t>(kMaxFlights))
        throw InputError(where + ": more than 1000 flights");
      found = flight_index.emplace(name, set.flights.size()).first;
      set.flights.push_back(csv_flight(name, role_text, design_path, designs, where));
    }
    RecordedFlight& flight = set.flights[found->second];
    if (!design_path.empty() && design_path != flight.design_path) {
      throw InputError(where + ", column design: flight " + name + " already flew " +
                       flight.design_path);
    }
    if (flight.snapshots.size() >= static_cast<std::size_t>(kMaxSnapshots)) {
      throw InputError(where + ": flight " + name + " has more than " +
                       std::to_string(kMaxSnapshots) + " snapshots");
    }

    FlightSnapshot s;
    bool known = false;
    s.t_s = value("t_s", -kMaxTime_s, kMaxTime_s, known);
    if (!known) throw InputError(where + ", column t_s: empty");
    s.height_m = value("height_m", 0.0, kMaxHeight_m, known);
    if (!known) throw InputError(where + ", column height_m: empty");
    for (int i = 0; i < 3; ++i) {
      s.velocity_m_s[i] =
          value(kCsvVelocity[i], -kMaxSpeed_m_s, kMaxSpeed_m_s, s.velocity_known[i]);
      s.omega_rad_s[i] = value(kCsvOmega[i], -kMaxOmega_rad_s, kMaxOmega_rad_s, s.omega_known[i]);
    }
    flight.snapshots.push_back(s);
  }
  if (header.empty()) throw InputError("csv: no header line");
  if (set.flights.empty()) throw InputError("csv: no flights");
  for (const RecordedFlight& flight : set.flights) check_snapshots(flight, "flight " + flight.name);
  return set;
}

FlightSet read_flights_file(const std::string& path, bool allow_outside_paths) {
  namespace fs = std::filesystem;
  const std::string text = read_text_file(path);
  std::error_code error;
  const fs::path folder = fs::weakly_canonical(fs::absolute(fs::path(path)).parent_path(), error);
  const DesignResolver resolve = [&folder, allow_outside_paths](const std::string& design_path) {
    std::error_code ec;
    const fs::path file = fs::weakly_canonical(folder / fs::path(design_path), ec);
    if (ec) throw InputError(design_path + ": cannot open (" + ec.message() + ")");
    const bool inside =
        std::mismatch(folder.begin(), folder.end(), file.begin(), file.end()).first == folder.end();
    if (!allow_outside_paths && !inside) {
      throw InputError(design_path +
                       ": outside the flights file's folder; put the design beside it "
                       "(bamboo fit --allow-outside-paths reads it anyway)");
    }
    // a FIFO or a device would block or never end
    if (fs::exists(file, ec) && !fs::is_regular_file(file, ec))
      throw InputError(design_path + ": not a regular file");
    return read_text_file(file.string());
  };
  const bool csv = path.size() >= 4 && path.compare(path.size() - 4, 4, ".csv") == 0;
  try {
    return csv ? read_flights_csv(text, resolve) : read_flights_json(text, resolve);
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
}

std::vector<RecordedFlight> flights_with_role(const FlightSet& set, FlightRole role) {
  std::vector<RecordedFlight> out;
  for (const RecordedFlight& flight : set.flights) {
    if (flight.role == role) out.push_back(flight);
  }
  return out;
}

}  // namespace bamboo
