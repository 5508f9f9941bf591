// Synthetic recorded flights (data/flights/README.md): each planned launch (the plan is read
// by io/plan_io.cpp) is simulated with a reference coefficient model and sampled at three
// moments, as the paper's cameras would (paper 5.2), with Gaussian measurement noise of a
// stated size added to every value:
//   h_rec = h(t) + N(0, sigma_h^2),  v_rec = v(t) + N(0, sigma_v^2 I),  w_rec = w(t) + N(0,
//   sigma_w^2 I)
// Snapshot times fall on the 30 fps side camera's frames. Without given times: t1 = release,
// t3 the last frame before 80% of the reference flight's time aloft (at most 2.5 s), t2 the
// frame half way. The random numbers come from std::mt19937_64 and our own Box-Muller
// transform, so a seed gives the same data set on every platform.
#include <cmath>
#include <random>

#include "bamboo/error.h"
#include "bamboo/fit.h"

namespace bamboo {
namespace {

constexpr double kAloftShare = 0.8;  // t3 before this share of the time aloft
constexpr double kMaxLastSnapshot_s = 2.5;
// recorded values are rounded far below the noise, like numbers read off a video
constexpr double kHeightResolution_m = 1e-4;
constexpr double kVelocityResolution_m_s = 1e-4;
constexpr double kOmegaResolution_rad_s = 1e-3;

double round_to(double x, double resolution) { return std::round(x / resolution) * resolution; }

class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()(double sigma) {
    if (sigma <= 0.0) return 0.0;
    if (has_spare_) {
      has_spare_ = false;
      return sigma * spare_;
    }
    const double u1 = uniform_open();
    const double u2 = uniform_open();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * kPi * u2);
    has_spare_ = true;
    return sigma * r * std::cos(2.0 * kPi * u2);
  }

 private:
  double uniform_open() { return (double(engine_() >> 11) + 0.5) * 0x1.0p-53; }  // in (0, 1)
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// the reference flight's snapshot times, on camera frames
std::vector<double> automatic_times(const SyntheticPlan& plan, const SyntheticFlightPlan& f,
                                    const FlightModel& model, const CoefficientTable& table,
                                    const Launch& launch, const ReplaySettings& settings) {
  SimulationSettings sim;
  sim.dt_s = settings.dt_s;
  sim.tolerance = settings.tolerance;
  sim.inflow = settings.inflow;
  sim.sample_interval_s = 0.05;
  const Flight flight = simulate(model, table, launch, sim);
  const double frame = plan.frame_interval_s;
  // only where the quasi-steady model holds: filmed while it spins, as in paper 5.2
  const double last =
      frame *
      std::floor(std::min(kAloftShare * flight.model_valid_until_s, kMaxLastSnapshot_s) / frame);
  if (last < 2.0 * frame) {
    throw InputError(f.name + ": stays aloft only " + format_number(flight.flight_time_s) +
                     " s, too short for three snapshots");
  }
  return {0.0, frame * std::round(0.5 * last / frame), last};
}

}  // namespace

FlightSet synthesize_flights(const SyntheticPlan& plan, const ReplaySettings& settings) {
  const CoefficientTable table(plan.reference);
  Gaussian noise(plan.seed);
  const MeasurementUncertainty& sigma = plan.noise;

  FlightSet set;
  set.name = plan.name;
  set.synthetic = true;
  set.source =
      "SYNTHETIC, not measured: simulated by `bamboo synth-flights` with the reference model '" +
      plan.reference.name + "'" +
      (plan.reference_aero_path.empty() ? "" : " (" + plan.reference_aero_path + ")") +
      (sigma.given
           ? ", Gaussian noise sigma height " + format_number(sigma.height_m) + " m, velocity " +
                 format_number(sigma.velocity_m_s) + " m/s, angular velocity " +
                 format_number(sigma.omega_rad_s) + " rad/s per component"
           : ", no noise") +
      ", seed " + std::to_string(plan.seed) + ". See data/flights/README.md.";

  for (const SyntheticFlightPlan& f : plan.flights) {
    const FlightModel model = make_flight_model(f.design, settings.elements_per_wing);
    Launch launch = paper_launch(f.spin_rad_s, f.tilt_rad, f.height_m);
    launch.velocity_m_s = Eigen::Vector3d(0.0, f.up_velocity_m_s, 0.0);
    const std::vector<double> times =
        f.times_s.empty() ? automatic_times(plan, f, model, table, launch, settings) : f.times_s;

    // the true state at each time: a replay from the exact release state
    RecordedFlight flight;
    flight.name = f.name;
    flight.role = f.role;
    flight.design_path = f.design_path;
    flight.design = f.design;
    flight.uncertainty = sigma;
    FlightSnapshot release;
    release.height_m = launch.position_m.y();
    release.velocity_m_s = launch.velocity_m_s;
    release.omega_rad_s = launch.omega_rad_s;
    for (const double t : times) {
      release.t_s = t;
      flight.snapshots.push_back(release);
    }
    const ReplayedFlight truth = replay_flight(flight, model, table, settings);
    if (truth.snapshots.size() != times.size())
      throw InputError(f.name + ": the reference flight diverged");

    // what the cameras would read
    for (std::size_t i = 0; i < times.size(); ++i) {
      FlightSnapshot& s = flight.snapshots[i];
      const FlightSnapshot& exact = i == 0 ? release : truth.snapshots[i];
      s.t_s = times[i] - times[0];
      s.height_m =
          std::max(0.0, round_to(exact.height_m + noise(sigma.height_m), kHeightResolution_m));
      for (int c = 0; c < 3; ++c) {
        s.velocity_m_s[c] =
            round_to(exact.velocity_m_s[c] + noise(sigma.velocity_m_s), kVelocityResolution_m_s);
        s.omega_rad_s[c] =
            round_to(exact.omega_rad_s[c] + noise(sigma.omega_rad_s), kOmegaResolution_rad_s);
      }
    }
    set.flights.push_back(std::move(flight));
  }
  return set;
}

}  // namespace bamboo
