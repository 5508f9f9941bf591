// Coefficient lookup speed: ns per CoefficientTable lookup against ns per direct `evaluate`,
// for the default model and an 8-centre RBF, with the table's size, build time and measured
// max error. Prints a table; never fails on a timing. Run pinned: taskset -c 0.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "bamboo/aero.h"

namespace {

using namespace bamboo;

constexpr int kWarmup = 3;
constexpr int kRepeats = 21;
constexpr int kInputs = 4096;  // about what 40 elements see over 25 RK4 steps

struct Input {
  double alpha_rad, reynolds;
};

// a small LCG: the same inputs every run
double uniform(unsigned& state) {
  state = state * 1664525u + 1013904223u;
  return (state >> 8) * (1.0 / 16777216.0);
}

// worst case for the cache: alpha anywhere in +-90 deg, Re over and beyond the valid range
std::vector<Input> scattered_inputs() {
  std::vector<Input> in(kInputs);
  unsigned state = 12345u;
  for (Input& x : in) x = {kPi * (uniform(state) - 0.5), 4.0e4 * uniform(state)};
  return in;
}

// like a flight: 40 elements, each drifting slowly about its own (alpha, Re) from step to step
std::vector<Input> flight_like_inputs() {
  constexpr int kElements = 40;
  std::vector<Input> base(kElements), in;
  unsigned state = 777u;
  for (Input& b : base) b = {0.6 * uniform(state), 2.0e3 + 2.5e4 * uniform(state)};
  for (int step = 0; in.size() < std::size_t(kInputs); ++step) {
    for (const Input& b : base)
      in.push_back({b.alpha_rad + 1e-3 * step, b.reynolds * (1.0 - 1e-3 * step)});
  }
  in.resize(kInputs);
  return in;
}

template <class F>
double median_ns(const std::vector<Input>& in, F&& f) {
  std::vector<double> ns;
  volatile double sink = 0.0;  // keeps the lookups from being optimised away
  for (int k = 0; k < kWarmup + kRepeats; ++k) {
    double sum = 0.0;
    const auto start = std::chrono::steady_clock::now();
    for (const Input& x : in) {
      const AeroCoefficients c = f(x.alpha_rad, x.reynolds);
      sum += c.cd + c.cl;
    }
    const auto stop = std::chrono::steady_clock::now();
    sink = sink + sum;
    if (k >= kWarmup)
      ns.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / in.size());
  }
  std::nth_element(ns.begin(), ns.begin() + ns.size() / 2, ns.end());
  return ns[ns.size() / 2];
}

double max_error(const AeroModel& model, const CoefficientTable& table) {
  double worst = 0.0;
  for (int i = 0; i <= 1999; ++i) {
    const double a = -0.5 * kPi + kPi * i / 1999.0;
    for (int j = 0; j <= 307; ++j) {
      const double re = model.reynolds_min + (model.reynolds_max - model.reynolds_min) * j / 307.0;
      const AeroCoefficients t = table(a, re), e = evaluate(model, a, re);
      worst = std::max({worst, std::fabs(t.cd - e.cd), std::fabs(t.cl - e.cl)});
    }
  }
  return worst;
}

AeroModel eight_center_rbf() {
  AeroModel m;
  m.kind = AeroModel::Kind::Rbf;
  m.name = "rbf, 8 centres";
  for (int k = 0; k < 8; ++k) {
    m.rbf.centers.push_back(
        {deg_to_rad(5.0 + 10.0 * k), 3.0e3 + 3.5e3 * k, 0.3 * k, 1.2 - 0.1 * k});
  }
  return m;
}

}  // namespace

int main() {
  const std::vector<Input> flight = flight_like_inputs();
  const std::vector<Input> scattered = scattered_inputs();
  std::printf("## Coefficient lookup, native (median of %d passes over %d inputs)\n\n", kRepeats,
              kInputs);
  std::printf(
      "| model | table nodes | build ms | max error | ns per lookup (flight-like) | "
      "ns per lookup (scattered) | ns per evaluate |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const AeroModel& model : {default_aero_model(), eight_center_rbf()}) {
    const auto start = std::chrono::steady_clock::now();
    const CoefficientTable table(model);
    const auto stop = std::chrono::steady_clock::now();
    const auto lookup = [&](double a, double re) { return table(a, re); };
    const double local = median_ns(flight, lookup);
    const double spread = median_ns(scattered, lookup);
    const double direct =
        median_ns(flight, [&](double a, double re) { return evaluate(model, a, re); });
    std::printf("| %s | %d x %d | %.2f | %.2e | %.2f | %.2f | %.2f |\n", model.name.c_str(),
                table.alpha_count(), table.reynolds_count(),
                std::chrono::duration<double, std::milli>(stop - start).count(),
                max_error(model, table), local, spread, direct);
  }
  return 0;
}
