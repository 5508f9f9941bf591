// A 1-D slice of the flight goal's cost (core/src/optimize/flight_goal.cpp) against the mounting
// angle of every wing of one design, as the README shows it: the flight with the goal's fixed
// step, and the same cost from the step-size-controlled flight the graph shows, to see what
// the fixed step buys. Then the roughness of both over a fine sweep: the largest second
// difference of the cost, which a smooth cost keeps near zero.
// Usage: flight_cost_slice_bench [DESIGN.bamboo.json] [FROM_DEG TO_DEG STEP_DEG]
//        (default: the classic two-blade, 2 to 16 degrees every 1 degree)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bamboo/io.h"
#include "bamboo/optimize.h"

namespace {

bamboo::Design with_angle(bamboo::Design d, double deg) {
  for (bamboo::Wing& w : d.wings) w.mounting_angle_rad = bamboo::deg_to_rad(deg);
  return d;
}

// the cost from a step-size-controlled flight (the graph's integrator), flown to the ground
bamboo::FlightOutcome adaptive_outcome(const bamboo::Design& d,
                                       const bamboo::CoefficientTable& table) {
  const bamboo::Launch launch = bamboo::paper_launch();
  const bamboo::FlightModel model = bamboo::make_flight_model(d);
  bamboo::SimulationSettings settings;
  return bamboo::outcome_of(bamboo::simulate(model, table, launch, settings), model, launch);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path =
      argc > 1 ? argv[1] : std::string(BAMBOO_DATA_DIR) + "/designs/classic-two-blade.bamboo.json";
  const double from = argc > 4 ? std::atof(argv[2]) : 2.0;
  const double to = argc > 4 ? std::atof(argv[3]) : 16.0;
  const double step = argc > 4 ? std::atof(argv[4]) : 1.0;
  const bamboo::Design design = bamboo::read_design_json(bamboo::read_text_file(path));
  const bamboo::CoefficientTable table(bamboo::default_aero_model());
  const bamboo::FlightGoalSettings goal;
  const bamboo::FlightOutcome start = bamboo::fly_for_goal(design, table, goal);

  std::printf("%s, every wing's mounting angle; cost against the design's own flight\n\n",
              path.c_str());
  std::printf(
      "| mounting angle deg | aloft s | climb m | largest tilt deg | cost (fixed step) | "
      "cost (step control) |\n|---|---|---|---|---|---|\n");
  for (double deg = from; deg <= to + 1e-9; deg += step) {
    const bamboo::Design d = with_angle(design, deg);
    const bamboo::FlightOutcome f = bamboo::fly_for_goal(d, table, goal);
    const bamboo::FlightOutcome a = adaptive_outcome(d, table);
    std::printf("| %.2f | %.3f | %.3f | %.1f | %.4f | %.4f |\n", deg, f.time_aloft_s, f.climb_m,
                bamboo::rad_to_deg(f.max_tilt_rad), bamboo::flight_goal_cost(f, start, goal),
                bamboo::flight_goal_cost(a, start, goal));
  }

  // roughness: the largest |C(x - h) - 2 C(x) + C(x + h)| over a fine sweep near the design
  const double centre = bamboo::rad_to_deg(design.wings.front().mounting_angle_rad);
  const double h = 0.02;
  double rough_fixed = 0.0, rough_adaptive = 0.0;
  double f0 = 0, f1 = 0, a0 = 0, a1 = 0;
  for (int k = 0; k <= 100; ++k) {
    const bamboo::Design d = with_angle(design, centre - 1.0 + k * h);
    const double f2 = bamboo::flight_goal_cost(bamboo::fly_for_goal(d, table, goal), start, goal);
    const double a2 = bamboo::flight_goal_cost(adaptive_outcome(d, table), start, goal);
    if (k >= 2) {
      rough_fixed = std::max(rough_fixed, std::abs(f0 - 2 * f1 + f2));
      rough_adaptive = std::max(rough_adaptive, std::abs(a0 - 2 * a1 + a2));
    }
    f0 = f1, f1 = f2, a0 = a1, a1 = a2;
  }
  std::printf(
      "\nlargest second difference over %.1f +- 1 deg, every %.2f deg: fixed step %.2e, "
      "step control %.2e\n",
      centre, h, rough_fixed, rough_adaptive);
  return 0;
}
