// Flight simulation speed: ms per simulated 4-second flight (median), with the element and
// step counts, how the cost grows with the element count, and the time-step convergence of
// the peak height. Prints tables; never fails on a timing. Run pinned: taskset -c 0.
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

constexpr int kWarmup = 5;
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
    const std::clock_t c0 = std::clock();
    const auto start = std::chrono::steady_clock::now();
    t.flight = simulate(model, table, paper_launch(), s);
    const auto stop = std::chrono::steady_clock::now();
    const std::clock_t c1 = std::clock();
    if (k < kWarmup) continue;
    wall.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
    cpu.push_back(1000.0 * double(c1 - c0) / CLOCKS_PER_SEC);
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

}  // namespace

int main() {
  const CoefficientTable table(default_aero_model());

  // the same flights with the rotor's wake (the default) and without (the paper's still air)
  SimulationSettings still_air;
  still_air.inflow = false;
  std::printf("## Default flight (to the ground), native, median of %d\n\n", kRepeats);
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

  // past the spin decay the copter tumbles and falls through the ground: the hardest stretch
  // for the step control, and outside the model (paper 8), so an upper bound on the cost
  std::printf("\n## 4 seconds of simulated flight (no ground stop), native\n\n");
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

  std::printf(
      "\n## Element count, four-blade, default flight\n\n| per wing | elements | wall ms | cpu ms "
      "|\n|---|---|---|---|\n");
  const Design four = load("four-blade");
  for (int n : {5, 10, 20, 40}) {
    const FlightModel model = make_flight_model(four, n);
    const Timing t = time_flights(model, table, SimulationSettings{});
    std::printf("| %d | %zu | %.3f | %.3f |\n", n, model.elements.area_m2.size(), t.wall_ms,
                t.cpu_ms);
  }

  std::printf("\n## Step convergence of the peak height (max step / 2^k, tolerance / 16^k)\n\n");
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
  return 0;
}
