// `bamboo synth-flights PLAN -o OUT.flights.json [--noise-free]`: the synthetic flight data set
// of data/flights/ (README there): the plan's launches simulated with its reference model and
// sampled at three snapshots with measurement noise. A summary per flight goes to stderr.
#include <cstdio>
#include <iostream>

#include "bamboo/error.h"
#include "bamboo/fit.h"
#include "bamboo/io.h"
#include "command.h"

namespace bamboo::cli {
namespace {

int run(const Args& args) {
  args.allow_only({"noise-free"});
  const std::string path = args.input("PLAN");
  const auto slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "" : path.substr(0, slash + 1);
  SyntheticPlan plan;
  try {
    plan = read_synthetic_plan_json(read_text_file(path), [&folder](const std::string& p) {
      return read_text_file(!p.empty() && p[0] == '/' ? p : folder + p);
    });
  } catch (const InputError& e) {
    throw InputError(path + ": " + e.what());
  }
  if (args.has("noise-free")) {
    plan.noise = MeasurementUncertainty{};
    plan.name += " (noise-free)";
  }
  const FlightSet set = synthesize_flights(plan);
  for (const RecordedFlight& f : set.flights) {
    std::fprintf(stderr, "%-28s %-10s", f.name.c_str(), role_name(f.role));
    for (const FlightSnapshot& s : f.snapshots) {
      std::fprintf(stderr, "  t %.3f h %.3f vy %+.2f spin %6.1f", s.t_s, s.height_m,
                   s.velocity_m_s.y(), s.omega_rad_s.norm());
    }
    std::fputc('\n', stderr);
  }
  emit(args, write_flights_json(set));
  return 0;
}

const Registration kSynthFlights{{"synth-flights",
                                  "synth-flights PLAN -o OUT.flights.json [--noise-free]",
                                  "Generates SYNTHETIC recorded flights: the plan's designs "
                                  "launched and simulated with its reference "
                                  "coefficient model, sampled at three snapshots with Gaussian "
                                  "measurement noise (data/flights/README.md).",
                                  {"noise-free"},
                                  run}};

}  // namespace
}  // namespace bamboo::cli
