// The misfit of paper 5.3 (eq. 8) and what it needs: the initial condition from the first
// snapshot, a replay up to the last snapshot, and the (alpha, Re) the wings met.
//
//   C_diff = sum_{t = t2, t3, ...} w_height (h_sim - h_rec)^2 + w_linear |v_sim - v_rec|^2
//                                + w_angular |omega_sim - omega_rec|^2
// A snapshot records no orientation, so the replay starts with the stick along the measured
// angular velocity (a copter spins about its stick) turned from vertical about the horizontal
// axis perpendicular to it, as paper_launch tilts it; the wings keep their design azimuth.
#include <algorithm>
#include <cmath>

#include "bamboo/fit.h"
#include "fit/replay.h"

namespace bamboo {
namespace {

constexpr double kSpinless_rad_s = 1e-9;   // below this the stick is taken as vertical
constexpr double kSegmentEndTol_s = 1e-9;  // a segment that ends earlier stopped (diverged)

}  // namespace

Launch launch_from_snapshot(const FlightSnapshot& snapshot) {
  Launch launch;
  launch.position_m = Eigen::Vector3d(0.0, snapshot.height_m, 0.0);
  launch.velocity_m_s = snapshot.velocity_m_s;  // unknown components are zero
  launch.omega_rad_s = snapshot.omega_rad_s;
  const double spin = snapshot.omega_rad_s.norm();
  if (spin > kSpinless_rad_s) {
    // the stick points up: along omega, or against it for a copter spun backwards
    Eigen::Vector3d stick = snapshot.omega_rad_s / spin;
    if (stick.y() < 0.0) stick = -stick;
    launch.orientation = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitY(), stick);
  }
  return launch;
}

SimulationSettings replay_simulation(const ReplaySettings& settings, double duration_s) {
  SimulationSettings sim;
  sim.dt_s = settings.dt_s;
  sim.tolerance = settings.tolerance;
  sim.inflow = settings.inflow;
  sim.stop_at_ground = false;
  sim.duration_s = duration_s;
  return sim;
}

ReplayedFlight replay_flight(const RecordedFlight& flight, const FlightModel& model,
                             const CoefficientTable& coefficients, const ReplaySettings& settings) {
  // from snapshot to snapshot (replay_simulation); each segment ends exactly on the next
  // snapshot time
  SimulationSettings sim = replay_simulation(settings, 0.0);

  ReplayedFlight out;
  out.snapshots.push_back(flight.snapshots.front());
  Launch state = launch_from_snapshot(flight.snapshots.front());
  out.tilt_rad.push_back(
      std::acos(std::clamp((state.orientation * Eigen::Vector3d::UnitY()).y(), -1.0, 1.0)));
  for (std::size_t i = 1; i < flight.snapshots.size(); ++i) {
    sim.duration_s = flight.snapshots[i].t_s - flight.snapshots[i - 1].t_s;
    sim.sample_interval_s = sim.duration_s;
    const Flight segment = simulate(model, coefficients, state, sim);
    const FlightSample& end = segment.samples.back();
    if (segment.end_reason == EndReason::Diverged ||
        std::abs(end.t_s - sim.duration_s) > kSegmentEndTol_s)
      break;
    state.position_m = end.position_m;
    state.velocity_m_s = end.velocity_m_s;
    state.orientation = end.orientation;
    state.omega_rad_s = end.omega_rad_s;
    state.wake = Launch::Wake{end.inflow_m_s};
    FlightSnapshot simulated;
    simulated.t_s = flight.snapshots[i].t_s;
    simulated.height_m = end.position_m.y();
    simulated.velocity_m_s = end.velocity_m_s;
    simulated.omega_rad_s = end.omega_rad_s;
    out.snapshots.push_back(simulated);
    out.tilt_rad.push_back(end.tilt_rad);
  }
  return out;
}

double snapshot_misfit(const FlightSnapshot& simulated, const FlightSnapshot& recorded,
                       const MisfitWeights& weights) {
  const double dh = simulated.height_m - recorded.height_m;
  double linear = 0.0;
  double angular = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double dv = simulated.velocity_m_s[i] - recorded.velocity_m_s[i];
    const double dw = simulated.omega_rad_s[i] - recorded.omega_rad_s[i];
    if (recorded.velocity_known[i]) linear += dv * dv;
    if (recorded.omega_known[i]) angular += dw * dw;
  }
  return weights.height_per_m2 * dh * dh + weights.linear_per_m2_s2 * linear +
         weights.angular_s2 * angular;
}

std::vector<FlightMisfit> flight_misfits(const std::vector<RecordedFlight>& flights,
                                         const AeroModel& aero, const FitOptions& options) {
  ReplaySet set(flights, options);
  return set.misfits(CoefficientTable(aero));
}

double total_misfit(const std::vector<FlightMisfit>& misfits) {
  double sum = 0.0;
  for (const FlightMisfit& m : misfits) sum += m.misfit;
  return sum;
}

std::vector<FlowSample> snapshot_flow_samples(const RecordedFlight& flight,
                                              const FlightModel& model, int snapshot,
                                              const CoefficientTable* wake_coefficients) {
  const FlightSnapshot& s = flight.snapshots.at(static_cast<std::size_t>(snapshot));
  const Launch state = launch_from_snapshot(s);
  const Eigen::Matrix3d to_body = state.orientation.toRotationMatrix().transpose();
  // only alpha and Re are wanted: any table will do, an empty RBF is the cheapest
  AeroModel none;
  none.kind = AeroModel::Kind::Rbf;
  const Eigen::Vector3d v = to_body * state.velocity_m_s, w = to_body * state.omega_rad_s;
  const BodyInflow wake =
      wake_coefficients ? equilibrium_inflow(model.elements, model.disk, *wake_coefficients, v, w)
                        : BodyInflow{};
  std::vector<ElementState> states;
  aerodynamic_loads(model.elements, CoefficientTable(none), v, w, wake, &states);
  std::vector<FlowSample> out;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const ElementState& e = states[i];
    if (e.reynolds <= 0.0) continue;  // no air on this element
    // |v| back from Re = rho |v| chord / mu
    const double speed =
        e.reynolds * kAirViscosity_Pa_s / (kAirDensity_kg_m3 * model.elements.chord_m[i]);
    out.push_back({e.alpha_rad, e.reynolds,
                   0.5 * kAirDensity_kg_m3 * speed * speed * model.elements.area_m2[i]});
  }
  return out;
}

}  // namespace bamboo
