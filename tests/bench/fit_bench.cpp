// Benchmark of the coefficient fit (paper 5.3) on the shipped synthetic data set: the cost of
// one evaluation (28 flights) on one and on all cores, the coefficient table per centre count,
// the full greedy fit with the misfit (training and held out) and the wall and CPU time after
// each centre, the noise level (the reference model's own misfit on the noisy data), and the
// held-out predictions against the synthetic measurements.
// usage: fit_bench [--centers K] [--flights FILE] [--reference F.aero.json]
//                  [--evaluations-per-weight N] [--threads N] [--alpha-weight A] [--reynolds-weight
//                  B]
//                  [--from-zero] [--zero-start]
// --from-zero fits c from zero as the paper does (no prior); --zero-start starts each stage's
// new weights at zero instead of from the residuals. No test fails on a timing.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <thread>
#include <vector>

#include "bamboo/error.h"
#include "bamboo/fit.h"
#include "bamboo/io.h"

using namespace bamboo;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}
double cpu_seconds() {
  return double(std::clock()) / CLOCKS_PER_SEC;
}  // all threads of the process

template <class F>
double median_ms(int repeats, F&& f) {
  f();  // warm up
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto start = Clock::now();
    f();
    ms.push_back(1e3 * seconds_since(start));
  }
  std::sort(ms.begin(), ms.end());
  return ms[ms.size() / 2];
}

// records when each stage ends, in wall and CPU time
class StageClock final : public ProgressSink {
 public:
  bool report(const Progress& p) override {
    if (p.stage != stage_) {
      if (!stage_.empty()) mark();
      stage_ = p.stage;
    }
    return true;
  }
  void mark() {
    ends_s.push_back(seconds_since(start_));
    cpu_ends_s.push_back(cpu_seconds() - cpu_start_);
  }
  std::vector<double> ends_s, cpu_ends_s;
  Clock::time_point start_ = Clock::now();
  double cpu_start_ = cpu_seconds();

 private:
  std::string stage_;
};

AeroModel rbf_with(int centers) {
  AeroModel m;
  m.kind = AeroModel::Kind::Rbf;
  m.reynolds_min = 60.0;
  m.reynolds_max = 32000.0;
  for (int k = 0; k < centers; ++k)
    m.rbf.centers.push_back({0.15 * k - 0.2, 1500.0 + 3500.0 * k, 0.3, 0.8});
  return m;
}

std::string file_beside(const std::string& path, const std::string& name) {
  const auto slash = path.find_last_of('/');
  return (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + name;
}

}  // namespace

int main(int argc, char** argv) {
  FitOptions options;
  std::string path = std::string(BAMBOO_DATA_DIR) + "/flights/synthetic.flights.json";
  std::string reference_path;
  for (int i = 1; i < argc; ++i) {
    const bool value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--from-zero"))
      options.correct_prior = false;
    else if (!std::strcmp(argv[i], "--zero-start"))
      options.residual_start = false;
    else if (value && !std::strcmp(argv[i], "--centers"))
      options.centers = std::atoi(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--flights"))
      path = argv[++i];
    else if (value && !std::strcmp(argv[i], "--reference"))
      reference_path = argv[++i];
    else if (value && !std::strcmp(argv[i], "--threads"))
      options.threads = std::atoi(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--alpha-weight"))
      options.alpha_weight_per_rad = std::atof(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--reynolds-weight"))
      options.reynolds_weight = std::atof(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--evaluations-per-weight"))
      options.evaluations_per_weight = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "fit_bench: unknown argument %s\n", argv[i]);
      return 2;
    }
  }
  if (reference_path.empty()) reference_path = file_beside(path, "reference.aero.json");
  const FlightSet set = read_flights_file(path);
  const auto training = flights_with_role(set, FlightRole::Training);
  const auto validation = flights_with_role(set, FlightRole::Validation);
  double simulated_s = 0.0;
  for (const auto& f : training) simulated_s += f.snapshots.back().t_s - f.snapshots.front().t_s;
  std::printf(
      "fit benchmark: %s%s\n%zu training flights (%.2f s simulated per evaluation), %zu held out, "
      "%u hardware threads\n",
      path.c_str(), set.synthetic ? " (SYNTHETIC)" : "", training.size(), simulated_s,
      validation.size(), std::thread::hardware_concurrency());
  std::printf(
      "fit: %s, %s, %d evaluations per weight per stage, distance weights %g per rad and %g\n\n",
      options.correct_prior ? "correction on the default revolving-plate prior"
                            : "c from zero (paper)",
      options.residual_start ? "stages start from a Gauss-Newton step on the residuals"
                             : "new weights start at zero",
      options.evaluations_per_weight, options.alpha_weight_per_rad, options.reynolds_weight);

  std::printf("| what | median ms |\n|---|---|\n");
  for (const int k : {1, 4, 8, 16}) {
    const AeroModel m = rbf_with(k);
    std::printf("| coefficient table, %d centres | %.2f |\n", k,
                median_ms(9, [&] { CoefficientTable t(m); }));
  }
  const AeroModel eight = rbf_with(8);
  for (const int threads : {1, 2}) {
    FitOptions o;
    o.threads = threads;
    std::printf("| one cost evaluation (%zu flights, 8 centres), %d thread%s | %.1f |\n",
                training.size(), threads, threads > 1 ? "s" : "",
                median_ms(5, [&] { flight_misfits(training, eight, o); }));
  }

  // what the data allow: the default model, and the model that made them (the noise level)
  const double default_training =
      total_misfit(flight_misfits(training, default_aero_model(), options));
  const double default_validation =
      total_misfit(flight_misfits(validation, default_aero_model(), options));
  std::printf("\nshipped default model: training misfit %.5f, held-out misfit %.5f\n",
              default_training, default_validation);
  bool have_reference = false;
  AeroModel reference;
  try {
    reference = read_aero_json(read_text_file(reference_path));
    have_reference = true;
    std::printf("reference model (noise level): training misfit %.5f, held-out misfit %.5f  (%s)\n",
                total_misfit(flight_misfits(training, reference, options)),
                total_misfit(flight_misfits(validation, reference, options)),
                reference_path.c_str());
  } catch (const InputError&) {
    std::printf("no reference model at %s: noise level unknown\n", reference_path.c_str());
  }
  double stated_noise = 0.0;
  for (const FlightMisfit& m : flight_misfits(validation, default_aero_model(), options))
    stated_noise += m.noise_level;
  std::printf(
      "stated uncertainty at the compared held-out snapshots alone: %.5f (the noise at t1 adds "
      "about as much)\n\n",
      stated_noise);

  StageClock clock;
  const FitResult fit = fit_aero(training, options, clock, validation);
  clock.mark();
  const double total_s = clock.ends_s.back();
  const double total_cpu_s = clock.cpu_ends_s.back();

  std::printf(
      "| centres | training misfit | held-out misfit | evaluations | stage s | stage CPU s | total "
      "s | total CPU s |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  double previous_s = 0.0, previous_cpu_s = 0.0;
  int previous_evaluations = 0;
  for (std::size_t k = 0; k < fit.stages.size(); ++k) {
    const FitStage& s = fit.stages[k];
    const double end_s = k < clock.ends_s.size() ? clock.ends_s[k] : total_s;
    const double end_cpu_s = k < clock.cpu_ends_s.size() ? clock.cpu_ends_s[k] : total_cpu_s;
    std::printf("| %d | %.5f | %.5f | %d (+%d) | %.1f | %.1f | %.1f | %.1f |\n", s.centers,
                s.training_misfit, s.validation_misfit, s.evaluations,
                s.evaluations - previous_evaluations, end_s - previous_s,
                end_cpu_s - previous_cpu_s, end_s, end_cpu_s);
    previous_s = end_s;
    previous_cpu_s = end_cpu_s;
    previous_evaluations = s.evaluations;
  }
  std::printf(
      "\n%d centres on %zu flights in %.1f s wall, %.1f s CPU (%d evaluations, %.1f ms wall "
      "each)\n\n",
      int(fit.model.rbf.centers.size()), training.size(), total_s, total_cpu_s, fit.evaluations,
      1e3 * total_s / std::max(1, fit.evaluations));

  // held-out predictions against the synthetic measurements
  std::printf("held-out snapshots: measured (synthetic, noisy) | fitted | default%s\n",
              have_reference ? " | reference" : "");
  std::printf("| flight | t s | height m | vy m/s | spin rad/s |\n|---|---|---|---|---|\n");
  const CoefficientTable fitted(fit.model), standard(default_aero_model());
  const CoefficientTable truth(have_reference ? reference : default_aero_model());
  for (const RecordedFlight& f : validation) {
    const FlightModel model = make_flight_model(f.design, options.replay.elements_per_wing);
    const ReplayedFlight a = replay_flight(f, model, fitted, options.replay);
    const ReplayedFlight b = replay_flight(f, model, standard, options.replay);
    const ReplayedFlight c = replay_flight(f, model, truth, options.replay);
    for (std::size_t i = 1; i < f.snapshots.size(); ++i) {
      const FlightSnapshot& m = f.snapshots[i];
      auto at = [i](const ReplayedFlight& r) {
        return i < r.snapshots.size() ? r.snapshots[i] : FlightSnapshot{};
      };
      const FlightSnapshot sa = at(a), sb = at(b), sc = at(c);
      if (have_reference) {
        std::printf(
            "| %s | %.3f | %.3f / %.3f / %.3f / %.3f | %.2f / %.2f / %.2f / %.2f | %.1f / %.1f / "
            "%.1f / %.1f |\n",
            f.name.c_str(), m.t_s, m.height_m, sa.height_m, sb.height_m, sc.height_m,
            m.velocity_m_s.y(), sa.velocity_m_s.y(), sb.velocity_m_s.y(), sc.velocity_m_s.y(),
            m.omega_rad_s.y(), sa.omega_rad_s.y(), sb.omega_rad_s.y(), sc.omega_rad_s.y());
      } else {
        std::printf(
            "| %s | %.3f | %.3f / %.3f / %.3f | %.2f / %.2f / %.2f | %.1f / %.1f / %.1f |\n",
            f.name.c_str(), m.t_s, m.height_m, sa.height_m, sb.height_m, m.velocity_m_s.y(),
            sa.velocity_m_s.y(), sb.velocity_m_s.y(), m.omega_rad_s.y(), sa.omega_rad_s.y(),
            sb.omega_rad_s.y());
      }
    }
  }

  // the coefficients where the data are (load-weighted, most of it is at 0-20 degrees, Re 4e3-2e4)
  std::printf("\ncoefficients c_d / c_l: fitted | default%s\n",
              have_reference ? " | reference" : "");
  std::printf("| alpha deg | Re | c_d | c_l |\n|---|---|---|---|\n");
  for (const double re : {5000.0, 12000.0, 20000.0}) {
    for (const double deg : {0.0, 5.0, 10.0, 15.0, 20.0, 30.0}) {
      const AeroCoefficients a = evaluate(fit.model, deg_to_rad(deg), re);
      const AeroCoefficients b = evaluate(default_aero_model(), deg_to_rad(deg), re);
      const AeroCoefficients c =
          evaluate(have_reference ? reference : default_aero_model(), deg_to_rad(deg), re);
      std::printf("| %.0f | %.0f | %.3f / %.3f / %.3f | %.3f / %.3f / %.3f |\n", deg, re, a.cd,
                  b.cd, c.cd, a.cl, b.cl, c.cl);
    }
  }
  return 0;
}
