// Flight simulation speed: ms per simulated 4-second flight (median), with the element and
// step counts, how the cost grows with the element count, and the time-step convergence of
// the peak height. Prints tables; never fails on a timing. Run pinned: taskset -c 0.
// Usage: flight_bench [default] [4s] [elements] [convergence]: the tables named, or all.
// The same source is built to wasm (tests/bench/CMakeLists.txt), so that Node and Chromium
// time the same flights with the same code (tests/bench/wasm_vs_native.mjs, browser_drag.mjs).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "bamboo/flight.h"
#include "bamboo/io.h"

namespace {

using namespace bamboo;

// what differs between the two builds
#ifdef __EMSCRIPTEN__
constexpr const char* kBuild = "wasm";
// V8 runs a hot wasm function in its baseline tier until the optimising one, compiled in the
// background, replaces it: 5 warm-ups left the median 10-15 % slow
constexpr int kWarmup = 60;
// a page has no process CPU clock (std::clock counts whole ms there): the wall clock
double cpu_clock_ms() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
#else
constexpr const char* kBuild = "native";
constexpr int kWarmup = 5;
// process CPU time, robust when other work shares the core
double cpu_clock_ms() { return 1000.0 * double(std::clock()) / CLOCKS_PER_SEC; }
#endif
constexpr int kRepeats = 31;

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Timing {
  double wall_ms = 0.0;  // median elapsed time
  double cpu_ms = 0.0;   // median process CPU time: robust when other work shares the core
  Flight flight;
};

Timing time_flights(const FlightModel& model, const CoefficientTable& table,
                    const SimulationSettings& s) {
  std::vector<double> wall, cpu;
  Timing t;
  for (int k = 0; k < kWarmup + kRepeats; ++k) {
    const double c0 = cpu_clock_ms();
    const auto start = std::chrono::steady_clock::now();
    t.flight = simulate(model, table, paper_launch(), s);
    const auto stop = std::chrono::steady_clock::now();
    const double c1 = cpu_clock_ms();
    if (k < kWarmup) continue;
    wall.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    cpu.push_back(c1 - c0);
  }
  t.wall_ms = median(wall);
  t.cpu_ms = median(cpu);
  return t;
}

// every RK4 attempt, accepted or not, evaluates the loads four times (k2, k3, k4 and the end's
// k5, the next step's k1): the element loop's throughput in flight, integrator included
double element_evaluations_per_us(const FlightModel& model, const Timing& t) {
  const double attempts = t.flight.steps + t.flight.rejected_steps;
  return attempts * 4.0 * double(model.elements.area_m2.size()) / (1000.0 * t.cpu_ms);
}

Design load(const std::string& name) {
  return read_design_json(
      read_text_file(std::string(BAMBOO_DATA_DIR) + "/designs/" + name + ".bamboo.json"));
}

// 4 s of simulated time whatever happens: the cost of a flight that stays aloft 4 s
SimulationSettings four_seconds() {
  SimulationSettings s;
  s.duration_s = 4.0;
  s.stop_at_ground = false;
  return s;
}

// the same flights with the rotor's wake (the default) and without (the paper's still air)
void default_flights(const CoefficientTable& table) {
  SimulationSettings still_air;
  still_air.inflow = false;
  std::printf("## Default flight (to the ground), %s, median of %d\n\n", kBuild, kRepeats);
  std::printf(
      "| design | wake | elements | simulated s | model valid s | steps (rejected) | wall ms | cpu "
      "ms | cpu ms per 4 s at this rate | M element evaluations per cpu s "
      "|\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const char* name : {"classic-two-blade", "three-blade", "four-blade", "freeform-asymmetric",
                           "intermediate-axis"}) {
    const FlightModel model = make_flight_model(load(name));
    for (const SimulationSettings& s : {SimulationSettings{}, still_air}) {
      const Timing t = time_flights(model, table, s);
      std::printf("| %s | %s | %zu | %.2f | %.2f | %d (%d) | %.3f | %.3f | %.2f | %.1f |\n", name,
                  s.inflow ? "on" : "off", model.elements.area_m2.size(), t.flight.flight_time_s,
                  t.flight.model_valid_until_s, t.flight.steps, t.flight.rejected_steps, t.wall_ms,
                  t.cpu_ms, 4.0 * t.cpu_ms / t.flight.flight_time_s,
                  element_evaluations_per_us(model, t));
    }
  }
}

// past the spin decay the copter tumbles and falls through the ground: the hardest stretch
// for the step control, and outside the model (paper 8), so an upper bound on the cost
void four_second_flights(const CoefficientTable& table) {
  std::printf("## 4 seconds of simulated flight (no ground stop), %s\n\n", kBuild);
  std::printf(
      "| design | wake | elements | steps (rejected) | wall ms | cpu ms "
      "|\n|---|---|---|---|---|---|\n");
  for (const char* name : {"classic-two-blade", "three-blade", "four-blade"}) {
    const FlightModel model = make_flight_model(load(name));
    for (const bool inflow : {true, false}) {
      SimulationSettings s = four_seconds();
      s.inflow = inflow;
      const Timing t = time_flights(model, table, s);
      std::printf("| %s | %s | %zu | %d (%d) | %.3f | %.3f |\n", name, inflow ? "on" : "off",
                  model.elements.area_m2.size(), t.flight.steps, t.flight.rejected_steps, t.wall_ms,
                  t.cpu_ms);
    }
  }
}

void element_counts(const CoefficientTable& table) {
  std::printf(
      "## Element count, four-blade, default flight, %s\n\n| per wing | elements | wall ms | cpu "
      "ms |\n|---|---|---|---|\n",
      kBuild);
  const Design four = load("four-blade");
  for (int n : {5, 10, 20, 40}) {
    const FlightModel model = make_flight_model(four, n);
    const Timing t = time_flights(model, table, SimulationSettings{});
    std::printf("| %d | %zu | %.3f | %.3f |\n", n, model.elements.area_m2.size(), t.wall_ms,
                t.cpu_ms);
  }
}

void step_convergence(const CoefficientTable& table) {
  std::printf("## Step convergence of the peak height (max step / 2^k, tolerance / 16^k)\n\n");
  std::printf("| design | k | max height m | change from k = 3, mm |\n|---|---|---|---|\n");
  for (const char* name : {"classic-two-blade", "four-blade", "intermediate-axis"}) {
    const FlightModel model = make_flight_model(load(name));
    std::vector<double> peaks;
    for (int k = 0; k <= 3; ++k) {
      SimulationSettings c;
      c.dt_s /= 1 << k;
      c.tolerance /= std::pow(16.0, k);
      peaks.push_back(simulate(model, table, paper_launch(), c).max_height_m);
    }
    for (int k = 0; k <= 3; ++k) {
      std::printf("| %s | %d | %.6f | %.3f |\n", name, k, peaks[k], 1000.0 * (peaks[k] - peaks[3]));
    }
  }
}

struct Table {
  const char* name;
  void (*print)(const CoefficientTable&);
};
constexpr Table kTables[] = {{"default", default_flights},
                             {"4s", four_second_flights},
                             {"elements", element_counts},
                             {"convergence", step_convergence}};

}  // namespace

int main(int argc, char** argv) {
  std::vector<const Table*> chosen;
  for (int i = 1; i < argc; ++i) {
    const auto t = std::find_if(std::begin(kTables), std::end(kTables),
                                [&](const Table& x) { return std::string(argv[i]) == x.name; });
    if (t == std::end(kTables)) {
      std::fprintf(stderr, "flight_bench: no table '%s' (default, 4s, elements, convergence)\n",
                   argv[i]);
      return 2;
    }
    chosen.push_back(t);
  }
  if (chosen.empty())
    for (const Table& t : kTables) chosen.push_back(&t);
  const CoefficientTable table(default_aero_model());
  for (const Table* t : chosen) {
    if (t != chosen.front()) std::printf("\n");
    t->print(table);
  }
  return 0;
}
