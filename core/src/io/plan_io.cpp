// The synthetic flights' plan (data/flights/README.md, *-plan.json): which designs to launch
// how, with which reference coefficients and noise. fit/synthetic.cpp flies it. Every
// rejection is an InputError "field.path: reason".
#include <string>

#include "bamboo/error.h"
#include "bamboo/fit.h"
#include "bamboo/io.h"
#include "io/json_read.h"

namespace bamboo {
namespace {

using json_read::check_header;
using json_read::Json;
using json_read::number;
using json_read::number_member;
using json_read::optional_number;
using json_read::required_member;
using json_read::text_member;
using json_read::type_name;

constexpr const char* kPlanFormat = "bamboo-copter-synthetic-plan";

Design read_plan_design(const Json& value, const std::string& path, const DesignResolver& resolve,
                        std::string& design_path) {
  std::string text;
  if (value.is_string()) {
    design_path = value.get<std::string>();
    try {
      text = resolve(design_path);
    } catch (const InputError& e) {
      throw InputError(path + ": " + e.what());
    }
  } else if (value.is_object()) {
    text = value.dump();
  } else {
    throw InputError(path + ": expected a path or an embedded design, got " + type_name(value));
  }
  return json_read::nested_design(text, path);
}

AeroModel read_reference_aero(const Json& root, const DesignResolver& resolve,
                              std::string& aero_path) {
  const Json& aero = required_member(root, "reference_aero", "");
  try {
    if (!aero.is_string()) return read_aero_json(aero.dump());
    aero_path = aero.get<std::string>();
    return read_aero_json(resolve(aero_path));
  } catch (const InputError& e) {
    throw InputError(std::string("reference_aero: ") + e.what());
  }
}

void read_noise(const Json& root, SyntheticPlan& plan) {
  if (!root.contains("noise")) return;
  const Json& noise = root["noise"];
  if (!noise.is_object())
    throw InputError("noise: expected an object, got " + std::string(type_name(noise)));
  plan.noise.given = true;
  plan.noise.height_m = number_member(noise, "height_m", "noise", 0.0, 10.0);
  plan.noise.velocity_m_s = number_member(noise, "velocity_m_s", "noise", 0.0, 10.0);
  plan.noise.omega_rad_s = number_member(noise, "omega_rad_s", "noise", 0.0, 100.0);
}

// the snapshot times a flight states (else synthesize_flights picks them)
std::vector<double> read_times(const Json& times, const std::string& path) {
  if (!times.is_array() || times.size() < 2) throw InputError(path + ": expected at least 2 times");
  std::vector<double> times_s;
  for (std::size_t k = 0; k < times.size(); ++k) {
    const std::string where = path + "[" + std::to_string(k) + "]";
    times_s.push_back(number(times[k], where, 0.0, kMaxFlightSpan_s));
    if (k > 0 && times_s[k] <= times_s[k - 1])
      throw InputError(where + ": not after the previous time");
  }
  return times_s;
}

SyntheticFlightPlan read_planned_flight(const Json& value, std::size_t i,
                                        const DesignResolver& resolve) {
  const std::string path = "flights[" + std::to_string(i) + "]";
  if (!value.is_object()) throw InputError(path + ": expected an object, got " + type_name(value));
  SyntheticFlightPlan f;
  f.name = text_member(value, "name", path, "flight " + std::to_string(i + 1));
  const std::string role = text_member(value, "role", path, "training");
  if (role != "training" && role != "validation") {
    throw InputError(path + ".role: expected \"training\" or \"validation\", got \"" + role + "\"");
  }
  f.role = role == "training" ? FlightRole::Training : FlightRole::Validation;
  f.design = read_plan_design(required_member(value, "design", path), path + ".design", resolve,
                              f.design_path);
  f.spin_rad_s = optional_number(value, "spin_rad_s", path, 1.0, 1000.0, f.spin_rad_s);
  f.tilt_rad =
      deg_to_rad(optional_number(value, "tilt_deg", path, 0.0, 30.0, rad_to_deg(f.tilt_rad)));
  f.height_m = optional_number(value, "height_m", path, 0.1, 10.0, f.height_m);
  f.up_velocity_m_s =
      optional_number(value, "up_velocity_m_s", path, -10.0, 10.0, f.up_velocity_m_s);
  if (value.contains("times_s")) f.times_s = read_times(value["times_s"], path + ".times_s");
  return f;
}

}  // namespace

SyntheticPlan read_synthetic_plan_json(const std::string& text, const DesignResolver& resolve) {
  const Json root = json_read::parse(text);
  check_header(root, kPlanFormat, "plan");
  SyntheticPlan plan;
  plan.name = text_member(root, "name", "", "synthetic flights");
  plan.reference = read_reference_aero(root, resolve, plan.reference_aero_path);
  read_noise(root, plan);
  plan.seed = static_cast<std::uint64_t>(optional_number(root, "seed", "", 0.0, 9.0e15, 1.0));
  plan.frame_interval_s =
      optional_number(root, "frame_interval_s", "", 1e-4, 1.0, plan.frame_interval_s);

  const Json& flights = required_member(root, "flights", "");
  if (!flights.is_array() || flights.empty())
    throw InputError("flights: expected a non-empty array");
  if (flights.size() > static_cast<std::size_t>(kMaxFlights))
    throw InputError("flights: more than 1000");
  for (std::size_t i = 0; i < flights.size(); ++i)
    plan.flights.push_back(read_planned_flight(flights[i], i, resolve));
  return plan;
}

}  // namespace bamboo
