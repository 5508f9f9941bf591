// Design optimisation (paper 6, Figure 11): spin-axis alignment, then one of two goals.
//
//   1. translational alignment (6.1.1): COBYLA over mounting directions Phi^j and scales s^j
//   2. angular alignment (6.1.2): breadth-first search over stick length l and wing height h
//   3. the goal, over l, h / l, Phi^j, Theta^j (and, in the flight goal, one scale for all
//      wings; the outlines stay):
//      flight (default): the simulated flight itself, longer and higher (BOBYQA);
//      paper: spin and flight quality (6.2, eqs. 11-15), gradient descent (h/l fixed)
//   4. a final check: one simulated flight of the design before and after
// Every stage keeps the best design it has seen; a cancel (ProgressSink::report returning
// false) returns the best design so far, which always passes validate_design.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "bamboo/aero.h"
#include "bamboo/design.h"
#include "bamboo/elements.h"
#include "bamboo/flight.h"
#include "bamboo/mass.h"
#include "bamboo/progress.h"

namespace bamboo {

/// The paper's weights (6.1.1, eqs. 11, 14, 15).
struct OptimizeWeights {
  double center_per_m = 1000.0;   // w_center, eqs. 10 and 14
  double preserve_scale = 1.0;    // w_preserve, eq. 10
  double angle_per_rad = 0.1;     // w_angle, eq. 14
  double stability = 1.0;         // w_stability, eq. 14
  double up_per_N2 = 5.3;         // w_up, eq. 15
  double drag_per_N2m2 = 6000.0;  // w_drag, eq. 15
  double spin = 1.0;              // w_spin, eq. 11
  double flight = 1.0;            // w_flight, eq. 11
  double preserve_length = 0.4;   // w'_preserve, eq. 11
};

/// What keeps an optimised design buildable. Each range is widened to include the user's
/// own value, so the starting design is always inside.
struct OptimizeBounds {
  double scale_min = 0.5, scale_max = 1.5;  // s^j (1: as drawn)
  // l / l_orig: wide, because 6.1.2 may need a much longer or shorter stick
  double stick_ratio_min = 0.5, stick_ratio_max = 5.0;
  double stick_length_min_m = 0.05, stick_length_max_m = 0.40;  // absolute l
  double mounting_angle_min_rad = deg_to_rad(2.0);              // Theta^j
  double mounting_angle_max_rad = deg_to_rad(45.0);
  double joint_radius_m = 0.006;  // wings may meet only inside the joint's hub
  double mounting_direction_change_max_rad = deg_to_rad(90.0);  // |Phi^j - Phi^j_orig|
  double wing_end_margin_m = 0.005;  // wing height kept this far from either stick end (6.1.2)
};

/// What the third stage aims for.
enum class OptimizeGoal {
  kFlight,  // the simulated flight: time aloft and climb, tilting past 30 degrees excluded
  kPaper,   // spin and flight quality, paper 6.2 eqs. 11-15
};

/// "flight" or "paper", as `bamboo optimize --goal` spells them.
const char* goal_name(OptimizeGoal goal);

/// The goal named `name`; InputError naming the choices for anything else.
OptimizeGoal goal_from_name(const std::string& name);

/// How the flight goal searches. BOBYQA is the default: on the examples it reached the best
/// flights with the fewest simulations (README, "Optimising the flight").
enum class FlightSearch { kBobyqa, kCobyla, kDescent };

/// "bobyqa", "cobyla" or "descent".
const char* search_name(FlightSearch search);

/// The flight goal (optimize/flight_goal.cpp explains the cost and why it is smooth).
struct FlightGoalSettings {
  double prefer_height = 0.5;  // 0: longest time aloft, 1: highest climb (the app's slider)
  double time_unit_s = 1.0;    // these two are worth the same to the cost
  double climb_unit_m = 0.25;
  double tilt_penalty_start_rad = deg_to_rad(20.0);  // the smooth tilt penalty starts here...
  double tilt_penalty_at_failure = 4.0;              // ...and is this much at 30 degrees
  double center_unit_m = 1e-4;  // balance kept: COM this far from the stick costs 1
  // a design that flies changes little: at most this far from the stage's start (a design
  // that fails may move anywhere within the buildable bounds)
  double mounting_angle_change_max_rad = deg_to_rad(10.0);
  double mounting_direction_change_max_rad = deg_to_rad(20.0);
  double stick_change_max = 0.25;               // share of the stick length
  double scale_change_max = 0.25;               // share of every wing's scale, all together
  double wing_height_ratio_change_max = 0.1;    // h / l
  double axis_tolerance_rad = deg_to_rad(0.5);  // stick to the spin axis, or the start's if more
  FlightSearch search = FlightSearch::kBobyqa;
  // two searches: a wide one on coarse flights, then a close one on the goal's own flight
  // from the coarse best (the flight's accuracy is the second's; the first only finds where)
  int coarse_evaluations = 90;        // simulated flights of the coarse search (0: none)
  int max_evaluations = 30;           // simulated flights of the search on the goal's own flight
  double fixed_step_s = 0.005;        // every flight of that search takes this step, never another
  double coarse_step_s = 0.01;        // the coarse search's flights: this fixed step...
  int coarse_elements_per_wing = 10;  // ...and this many elements per wing
  double coarse_first_step = 2.0;     // first trust-region radius of each search, scaled variables
  double first_step = 0.5;
  double descent_difference_step = 1e-3;      // kDescent only: in the scaled variables
  bool inflow = SimulationSettings{}.inflow;  // the rotor's wake; false: the paper's still air
};

/// Checks every field; InputError naming the field (e.g. "prefer_height: must be within 0..1").
void validate(const FlightGoalSettings& settings);

struct OptimizeSettings {
  OptimizeGoal goal = OptimizeGoal::kFlight;
  FlightGoalSettings flight_goal;
  OptimizeWeights weights;
  OptimizeBounds bounds;
  int elements_per_wing = kDefaultElementsPerWing;
  int translational_max_evaluations = 1500;  // COBYLA budget over all restarts, 6.1.1
  int translational_restarts = 6;            // COBYLA runs, each from the best so far
  int angular_max_nodes = 4000;              // breadth-first search budget, 6.1.2
  double angular_step_m = 0.005;             // grid step of l and h, 6.1.2
  double angular_moment_margin = 0.1;        // 6.1.2 target: I_a >= 1.1 I_b, or I_b >= 1.1 I_c
  int descent_max_iterations = 60;           // gradient descent, 6.2
  double descent_difference_step = 1e-5;     // central differences, in the scaled variables
  double descent_tolerance = 1e-9;           // stop when a step gains less than this
  SimulationSettings check_flight;           // the final check (the design's launch)
};

/// One linear and angular velocity sample s = {v, omega} of eq. 15, in the body frame, and
/// the world's up direction seen from the body (for F_up).
struct FlightStateSample {
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d omega_rad_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
};

/// The fixed sample set S of eq. 15 (see optimize/quality.cpp for the choice): 28 x 3 = 84
/// states around the paper's launch, the same count as the paper's captured snapshots.
std::vector<FlightStateSample> flight_quality_samples();

/// Every term of the cost functions, for reports and tests.
struct CostTerms {
  double center_m = 0.0;         // C_center: centre of mass to the stick axis
  double scale_preserve = 0.0;   // C_preserve = sum_j (1 - s^j / s^j_user)^2, eq. 9
  double alignment = 0.0;        // eq. 10: w_center C_center + w_preserve C_preserve
  int spin_axis = 2;             // principal axis used by eq. 14: 0 largest, 2 smallest
  int nearest_axis = 2;          // principal axis nearest the stick (1 = intermediate, 6.1.2)
  double angle_rad = 0.0;        // C_angle: stick to the spin axis
  double stability = 0.0;        // f_large (eq. 12) or f_small (eq. 13)
  double spin = 0.0;             // C_spin, eq. 14
  double up = 0.0;               // sum over S of F_up |F_up|, N^2 (signed, see .cpp)
  double drag = 0.0;             // sum over S of T_drag^2, (N m)^2
  double flight = 0.0;           // C_flight, eq. 15
  double length_preserve = 0.0;  // C'_preserve = (1 - l / l_orig)^2
  double total = 0.0;            // C_total, eq. 11
};

/// Eq. 10, the cost of 6.1.1: w_center C_center + w_preserve sum_j (1 - s^j / s^j_user)^2, the
/// user's scales s^j_user from `original` (the paper's s^j = 1: the wings as the user drew them).
double translational_alignment_cost(const Design& design, const Design& original,
                                    const OptimizeWeights& weights);

/// "largest", "intermediate" or "smallest" for a principal axis index 0, 1, 2.
const char* principal_axis_name(int index);

/// All cost terms of `design`; `reference` gives l_orig of C'_preserve.
CostTerms cost_terms(const Design& design, const Design& reference, const CoefficientTable& table,
                     const OptimizeSettings& settings = {});

/// The best cost after each iteration of one stage (non-increasing by construction).
struct StageRecord {
  std::string stage;
  std::vector<double> costs;  // costs[0] is the stage's starting cost
  int evaluations = 0;
  bool changed = false;  // the stage changed the design
};

/// One flight as the flight goal sees it.
struct FlightOutcome {
  double time_aloft_s = 0.0;  // launch to touchdown (or the time limit)
  double climb_m = 0.0;       // peak height of the centre of mass above the launch
  double max_height_m = 0.0;
  double max_tilt_rad = 0.0;  // the stick's largest tilt from vertical while the model holds
  bool failed = false;        // tilted past 30 degrees while the model holds
  double center_m = 0.0;      // centre of mass to the stick axis
};

/// The goal's view of a flight already simulated (`model` is the design's, `launch` its start).
FlightOutcome outcome_of(const Flight& flight, const FlightModel& model, const Launch& launch);

/// The flight the goal scores: the design's launch (the file's own, else the paper's), to the
/// ground with the fixed step of `goal`.
FlightOutcome fly_for_goal(const Design& design, const CoefficientTable& table,
                           const FlightGoalSettings& goal,
                           int elements_per_wing = kDefaultElementsPerWing);

/// The flight goal's cost (lower is better) of `flight`; with a `reference`, flying worse than
/// it in time aloft or climb is penalised (none when the user's design fails).
double flight_goal_cost(const FlightOutcome& flight, const std::optional<FlightOutcome>& reference,
                        const FlightGoalSettings& goal);

struct OptimizeResult {
  Design design;  // the improved design (validate_design passes)
  CostTerms before, after;
  std::vector<StageRecord> stages;
  Flight flight_before, flight_after;  // the final check, the user's design's launch
  OptimizeGoal goal = OptimizeGoal::kFlight;
  int flights_simulated = 0;  // by the goal's search and the final check
  bool cancelled = false;
};

/// The whole workflow of Figure 11.
OptimizeResult optimize_design(const Design& design, const CoefficientTable& table,
                               const OptimizeSettings& settings = {},
                               ProgressSink* progress = nullptr);

// The stages, each also usable alone. `original` is the user's design (s = 1, l_orig);
// each returns its best design and appends its record. They return early, with the best
// design so far, when `progress` cancels; `*cancelled` is then set.

/// 6.1.1: min over Phi^j, s^j of w_center C_center + w_preserve C_preserve (COBYLA).
Design align_translation(const Design& design, const OptimizeSettings& settings,
                         ProgressSink& progress, StageRecord& record, bool* cancelled);

/// 6.1.2: breadth-first search over (l, h) until the stick is nearest the largest or the
/// smallest principal axis, clear of I_b by angular_moment_margin. Unchanged when the stick
/// is not nearest the intermediate axis to begin with.
Design align_angular(const Design& design, const OptimizeSettings& settings, ProgressSink& progress,
                     StageRecord& record, bool* cancelled);

/// 6.2: gradient descent on C_total over l, Phi^j, Theta^j with h/l fixed; l_orig of
/// C'_preserve is the stage's starting length (after 6.1.2), the bounds are `original`'s.
Design optimize_quality(const Design& design, const Design& original, const CoefficientTable& table,
                        const OptimizeSettings& settings, ProgressSink& progress,
                        StageRecord& record, bool* cancelled);

/// The flight goal: min of flight_goal_cost over l, h / l, one scale for all wings, Phi^j and
/// Theta^j within the trust box of `settings.flight_goal` (none when `original` fails) and the
/// buildable bounds of `original`, with the balance and the spin axis of 6.1 kept; a result
/// never flies worse in time aloft or climb than the user's design, when that flies.
Design optimize_flight(const Design& design, const Design& original, const CoefficientTable& table,
                       const OptimizeSettings& settings, ProgressSink& progress,
                       StageRecord& record, bool* cancelled);

/// The bounds check shared by the stages: true when `design` is buildable under `bounds`
/// relative to the user's `original` (ranges, wing clearance, wing height on the stick).
bool within_bounds(const Design& design, const Design& original, const OptimizeBounds& bounds);

}  // namespace bamboo
