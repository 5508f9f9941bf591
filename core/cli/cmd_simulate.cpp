// `bamboo simulate DESIGN [...]` (docs/cli.md): the flight of paper eqs. 5-6 to the ground from
// the design's launch or the paper's hand launch (paper 3: 160 rad/s about the stick, tilted 5
// degrees, centre of mass 1.5 m above the ground, at rest), sampled for plotting.
#include <algorithm>
#include <string>
#include <utility>

#include "bamboo/error.h"
#include "bamboo/flight.h"
#include "command.h"
#include "inputs.h"
#include "json_out.h"

namespace bamboo::cli {
namespace {

// the core names a refused setting by its field; the user typed an option
const std::pair<const char*, const char*> kOptionOfField[] = {
    {"duration_s", "--duration"},     {"dt_s", "--dt"},
    {"tolerance", "--tolerance"},     {"sample_interval_s", "--sample-interval"},
    {"launch.spin_rad_s", "--omega"}, {"launch.tilt_deg", "--tilt-deg"},
    {"launch.height_m", "--height"}};

template <typename Check>
void check_naming_options(const Check& check) {
  try {
    check();
  } catch (const InputError& e) {
    std::string message = e.what();
    for (const auto& [field, option] : kOptionOfField) {
      const std::string prefix = std::string(field) + ":";
      if (message.rfind(prefix, 0) == 0)
        message = option + message.substr(std::string(field).size());
    }
    throw InputError(message);
  }
}

Json sample_json(const FlightSample& s) {
  Json j;
  j["t"] = s.t_s;
  j["height_m"] = s.height_m();
  j["position_m"] = to_json(s.position_m);
  j["velocity_m_s"] = to_json(s.velocity_m_s);
  j["omega_rad_s"] = to_json(s.omega_rad_s);
  j["spin_rad_s"] = s.spin_rad_s;
  j["tilt_deg"] = rad_to_deg(s.tilt_rad);
  j["kinetic_energy_J"] = s.kinetic_energy_J;
  j["angular_momentum"] = to_json(s.angular_momentum);
  j["inflow_m_s"] = s.inflow_m_s;
  return j;
}

int run(const Args& args) {
  args.allow_only({"aero", "duration", "dt", "tolerance", "omega", "tilt-deg", "height", "no-aero",
                   "no-gravity", "no-inflow", "elements", "sample-interval"});
  const Design design = load_design(args.input("DESIGN"));
  const CoefficientTable table(load_aero(args));

  // the ranges are the core's (validate); the options only fill the fields
  SimulationSettings settings;
  settings.duration_s = args.number("duration", settings.duration_s);
  settings.dt_s = args.number("dt", settings.dt_s);
  settings.tolerance = args.number("tolerance", settings.tolerance);
  // the default spacing shrinks to a shorter flight; a given one must fit inside it
  settings.sample_interval_s =
      args.number("sample-interval", std::min(settings.sample_interval_s, settings.duration_s));
  settings.aerodynamics = !args.has("no-aero");
  settings.gravity = !args.has("no-gravity");
  settings.inflow = !args.has("no-inflow");
  check_naming_options([&] { validate(settings); });
  const SimulationLimits limits;
  const int per_wing =
      integer_within(args, "elements", kDefaultElementsPerWing, int(limits.elements_per_wing.min),
                     int(limits.elements_per_wing.max));

  // the design's own launch, where the options do not say otherwise
  LaunchSettings launch = design.launch.value_or(LaunchSettings{});
  launch.spin_rad_s = args.number("omega", launch.spin_rad_s);
  launch.tilt_rad = deg_to_rad(args.number("tilt-deg", rad_to_deg(launch.tilt_rad)));
  launch.height_m = args.number("height", launch.height_m);
  check_naming_options([&] { validate(launch, "launch"); });
  const Flight flight =
      simulate(make_flight_model(design, per_wing), table, hand_launch(launch), settings);

  Json out;
  out["failed"] = flight.failed;
  out["failure_time_s"] = flight.failed ? Json(flight.failure_time_s) : Json(nullptr);
  out["flight_time_s"] = flight.flight_time_s;
  out["max_height_m"] = flight.max_height_m;
  out["landed"] = flight.landed;
  out["end_reason"] = name(flight.end_reason);
  out["model_valid_until_s"] = flight.model_valid_until_s;
  out["model_limit"] = name(flight.model_limit);
  Json trajectory = Json::array();
  for (const FlightSample& s : flight.samples) trajectory.push_back(sample_json(s));
  out["trajectory"] = std::move(trajectory);
  emit(args, to_text(out));
  return 0;
}

const Registration kSimulate{
    {"simulate",
     "simulate DESIGN [--aero F] [--duration 10] [--dt 0.02] [--tolerance 1e-5] [--omega 160] "
     "[--tilt-deg 5] [--height 1.5] [--no-aero] [--no-gravity] [--no-inflow] [--elements 10] "
     "[--sample-interval 0.01]",
     "The flight to the ground from a hand launch: the design's own \"launch\" or the paper's "
     "(spin --omega rad/s about the stick, tilted --tilt-deg, centre of mass --height m above "
     "the ground, at rest), with the rotor's wake (--no-inflow: the paper's still air); RK4 "
     "steps of at most --dt s, shrunk to keep the local error under --tolerance; a trajectory "
     "sample every --sample-interval s; ends on landing or at --duration s.",
     {"no-aero", "no-gravity", "no-inflow"},
     run}};

}  // namespace
}  // namespace bamboo::cli
