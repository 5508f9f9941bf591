// Fitting the aerodynamic coefficients c(alpha, Re) to recorded flights (paper 5.3).
//
// Misfit of one flight (eq. 8), simulated from its first snapshot t1:
//   C_diff = sum_{t in t2, t3, ...} w_height |h_sim - h_rec|^2 + w_linear |v_sim - v_rec|^2
//                                  + w_angular |omega_sim - omega_rec|^2
// Objective (eq. 7): the sum of C_diff over the training flights, minimised over the weights of
// Gaussian RBF centres (aero.h) added greedily: the first at the mean (alpha, Re) of all wing
// elements over all snapshots, each next one at a wing element of the worst-fitted snapshot;
// all weights are re-optimised with COBYLA after each addition. By default the RBF is fitted as a
// correction on top of a revolving-plate prior (FitOptions::correct_prior), not from zero.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "bamboo/aero.h"
#include "bamboo/flight.h"
#include "bamboo/flights.h"
#include "bamboo/progress.h"

namespace bamboo {

/// The weights of eq. 8 (paper 5.3).
struct MisfitWeights {
  double height_per_m2 = 1.0;      // w_height
  double linear_per_m2_s2 = 1e-3;  // w_linear
  double angular_s2 = 1e-5;        // w_angular (per (rad/s)^2)
};

/// How flights are simulated for the misfit: the simulator's own discretisation, so that the
/// fitted coefficients suit it.
struct ReplaySettings {
  int elements_per_wing = kDefaultElementsPerWing;
  double dt_s = SimulationSettings{}.dt_s;            // largest step
  double tolerance = SimulationSettings{}.tolerance;  // local error per step
  bool inflow = SimulationSettings{}.inflow;          // the rotor's wake; false: the paper's model
};

struct FitOptions {
  int centers = 8;  // K, the RBF centres to place
  MisfitWeights weights;
  ReplaySettings replay;
  double alpha_weight_per_rad = 2.0;  // weighted distance of paper 5.1: 1/e at 29 degrees...
  double reynolds_weight = 0.5e-4;    // ...and at Re 2e4 apart (1e-4 left the held-out misfit
                                      // 3% higher and falling less steadily: tests/bench/fit_bench)
  double weight_bound = 6.0;          // 0 <= cd_weight <= bound, |cl_weight| <= bound (COBYLA box)
  double initial_step = 0.4;          // COBYLA's first trust radius on the weights
  double tolerance = 1e-4;            // relative change of the objective that ends a stage
  int evaluations_per_weight = 40;    // a stage's budget: this many per optimised weight...
  int min_evaluations_per_stage = 60;  // ...but at least this many
  int threads = 0;  // flights run in parallel; 0 = all cores (1 in a single-threaded wasm build)
  // Beyond the paper, which fits c from zero: the RBF is fitted as a correction on top of a
  // physically sound prior (a revolving plate, written as the file's "prior"), and the fit's
  // Re range is the prior's. A few snapshots per flight pin down the flights, not every
  // coefficient; the prior keeps the coefficients sound where the data say little.
  bool correct_prior = true;
  AeroModel prior = default_aero_model();  // must be a revolving plate
  // each stage starts from a damped Gauss-Newton step on the current residuals (new centre's
  // weights from what the model so far leaves unexplained) before COBYLA; false: from zero
  bool residual_start = true;
};

/// The misfit of one flight under one coefficient model.
struct FlightMisfit {
  std::string name;
  double misfit = 0.0;                  // C_diff, eq. 8
  std::vector<double> snapshot_misfit;  // per compared snapshot (the 2nd onward)
  double noise_level = 0.0;  // expected misfit from the stated uncertainty alone (0 if none)
};

/// The simulated counterpart of each recorded snapshot (the first is the initial condition).
struct ReplayedFlight {
  std::vector<FlightSnapshot> snapshots;
  std::vector<double> tilt_rad;  // stick from vertical at each snapshot
};

/// The initial condition from the first snapshot: stick along the measured angular velocity
/// (a spinning copter turns about its stick), wings at their design azimuth.
Launch launch_from_snapshot(const FlightSnapshot& snapshot);

/// Simulates `flight` from its first snapshot up to its last one.
ReplayedFlight replay_flight(const RecordedFlight& flight, const FlightModel& model,
                             const CoefficientTable& coefficients, const ReplaySettings& settings);

/// Eq. 8 term of one snapshot; unknown components are left out.
double snapshot_misfit(const FlightSnapshot& simulated, const FlightSnapshot& recorded,
                       const MisfitWeights& weights);

/// Misfit of every flight under `aero` (flights run in parallel).
std::vector<FlightMisfit> flight_misfits(const std::vector<RecordedFlight>& flights,
                                         const AeroModel& aero, const FitOptions& options = {});

/// Sum of misfits.
double total_misfit(const std::vector<FlightMisfit>& misfits);

/// One step of the greedy fit: the model with `centers` centres after COBYLA.
struct FitStage {
  int centers = 0;
  double training_misfit = 0.0;     // eq. 7 over the training flights
  double validation_misfit = -1.0;  // over the held-out flights, -1 when none were given
  int evaluations = 0;              // cost evaluations so far
  AeroModel model;
};

struct FitResult {
  AeroModel model;               // the best model found (the last completed stage, or better)
  std::vector<FitStage> stages;  // in order of the number of centres
  int evaluations = 0;
  bool cancelled = false;  // progress asked to stop; `model` is the best so far
};

/// The greedy RBF fit of paper 5.3 over `training`. When `validation` flights are given, each
/// stage also reports their misfit. Progress stages read "centre k of K"; returning false from
/// the sink stops the fit and returns the best model so far.
FitResult fit_aero(const std::vector<RecordedFlight>& training, const FitOptions& options,
                   ProgressSink& progress, const std::vector<RecordedFlight>& validation = {});

/// Checks the options a caller may set (InputError naming the field): centers 1..64,
/// threads 0..256.
void validate(const FitOptions& options);

// The fit as the CLI and the app report it (core/src/fit/report.cpp, docs/fit.md).

/// Where a fitted model came from, for its name and source text and for refusals.
struct FitProvenance {
  std::string fitted_by;      // "by `bamboo fit`", "in the browser"
  std::string flights_name;   // the flights as the model's name calls them
  std::string flights_where;  // the flights as its source text calls them
  std::string input;          // what a refusal names: the flights file's path, or "flights"
};

/// The flights of one role, each one's misfit under the comparison model and under the fit.
struct RoleComparison {
  FlightRole role = FlightRole::Training;
  std::vector<RecordedFlight> flights;
  std::vector<FlightMisfit> before, after;  // under the comparison model, under the fit
  double total_before = 0.0, total_after = 0.0;
};

struct FitReport {
  FitResult result;                   // result.model named and described from the provenance
  std::vector<RoleComparison> roles;  // training, then validation when the set has any
};

/// Checks the options, fits the training flights of `set` (the validation flights reported at
/// every stage), names the model and compares every flight under `comparison` and the fit.
/// Refuses a set without training flights and a fit stopped before its first evaluation.
FitReport fit_report(const FlightSet& set, const FitOptions& options, const AeroModel& comparison,
                     const FitProvenance& provenance, ProgressSink& progress);

/// One recorded flight flown again under the comparison model and under the fit: the snapshots
/// (as replay_flight) and the whole flight from the first snapshot to the last, for drawing.
struct FlightReplays {
  ReplayedFlight before, after;
  Flight curve_before, curve_after;  // sampled every curve_interval_s
};
FlightReplays replay_both(const RecordedFlight& flight, const CoefficientTable& before,
                          const CoefficientTable& after, const ReplaySettings& settings,
                          double curve_interval_s);

/// (alpha, Re) of every wing element at every snapshot of `flights`, from the measured
/// velocities with the stick along the measured angular velocity, in the wake that
/// `wake_coefficients` put in equilibrium (null: the paper's still air).
struct FlowSample {
  double alpha_rad = 0.0;
  double reynolds = 0.0;
  double load_N = 0.0;  // 1/2 rho |v|^2 A: the element's force per unit coefficient
};
std::vector<FlowSample> snapshot_flow_samples(const RecordedFlight& flight,
                                              const FlightModel& model, int snapshot,
                                              const CoefficientTable* wake_coefficients);

// Synthetic flights (data/flights/README.md): simulate designs with a reference coefficient
// model and add Gaussian measurement noise of the stated size.

/// One planned synthetic flight.
struct SyntheticFlightPlan {
  std::string name;
  FlightRole role = FlightRole::Training;
  std::string design_path;  // kept for provenance; the design is embedded in the output
  Design design;
  double spin_rad_s = 160.0;  // launch spin about the stick
  double tilt_rad = deg_to_rad(5.0);
  double height_m = 1.5;
  double up_velocity_m_s = 0.0;  // thrown upward (hand launch of flat-winged copters)
  std::vector<double> times_s;   // snapshot times since release; empty = chosen automatically
};

struct SyntheticPlan {
  std::string name;
  std::string reference_aero_path;
  AeroModel reference;
  MeasurementUncertainty noise;  // one-sigma Gaussian noise added to every measured value
  std::uint64_t seed = 1;
  double frame_interval_s = 1.0 / 30.0;  // snapshot times fall on the side camera's frames
  std::vector<SyntheticFlightPlan> flights;
};

/// Parses a plan (data/flights/synthetic-plan.json); paths go through `resolve`, which also
/// reads the reference *.aero.json.
SyntheticPlan read_synthetic_plan_json(const std::string& text, const DesignResolver& resolve);

/// Simulates every planned flight with the reference model and samples its snapshots with
/// noise (none when `plan.noise.given` is false). Deterministic for a given seed.
FlightSet synthesize_flights(const SyntheticPlan& plan, const ReplaySettings& settings = {});

}  // namespace bamboo
