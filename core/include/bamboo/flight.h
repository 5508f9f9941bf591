// Rigid-body flight (paper eqs. 5-6) integrated with RK4.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "bamboo/aero.h"
#include "bamboo/design.h"
#include "bamboo/forces.h"
#include "bamboo/inflow.h"
#include "bamboo/mass.h"

namespace bamboo {

constexpr double kGravity_m_s2 = 9.81;
constexpr double kFailureTilt_rad = deg_to_rad(30.0);  // paper 3: the red X

/// Everything the integrator reads, precomputed once per design.
struct FlightModel {
  MassProperties mass;
  Eigen::Matrix3d inertia_inverse_kg_m2 = Eigen::Matrix3d::Identity();  // body frame
  ElementSet elements;
  RotorDisk disk;                              // swept by the wings, for the wake
  std::vector<Eigen::Vector3d> hull_points_m;  // body frame: stick ends and wing corners
};

FlightModel make_flight_model(const Design& design,
                              int elements_per_wing = kDefaultElementsPerWing);

/// The initial state. World frame: +Y up, ground at y = 0.
struct Launch {
  Eigen::Vector3d position_m = Eigen::Vector3d(0.0, 1.5, 0.0);  // centre of mass
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // body -> world
  Eigen::Vector3d omega_rad_s = Eigen::Vector3d(0.0, 160.0, 0.0);   // world frame
  /// The wake's uniform state at the start (a flight continued from a sample; its gradient is
  /// quasi-steady); absent: in equilibrium with the launch state, as for a copter spun up
  /// before release.
  struct Wake {
    double uniform_m_s = 0.0;
  };
  std::optional<Wake> wake;
};

/// The paper's hand launch (paper 3): spin about the stick, stick tilted about world Z.
Launch paper_launch(double spin_rad_s = 160.0, double tilt_rad = deg_to_rad(5.0),
                    double height_m = 1.5);

/// The hand launch `settings` describe (the paper's by default).
Launch hand_launch(const LaunchSettings& settings);

/// The launch a design asks for: its own `launch` when it has one, else the paper's.
Launch launch_of(const Design& design);

struct SimulationSettings {
  double duration_s = 10.0;         // time limit
  double dt_s = 0.02;               // largest RK4 step; steps shrink to meet `tolerance`
  double tolerance = 1e-5;          // local error per step (m, m/s, rad, share of |L| at launch)
  double sample_interval_s = 0.01;  // trajectory output spacing, read off each step's cubic
  bool aerodynamics = true;
  bool gravity = true;
  bool inflow = true;  // the rotor's wake; false: the paper's still air
  bool stop_at_ground = true;
  double valid_spin_fraction = 0.1;  // below this share of the launch spin the model is rough
};

/// The accepted range of a setting, inclusive.
struct Range {
  double min = 0.0;
  double max = 0.0;
};

/// Every simulation and launch setting's range, stated once: the CLI, the wasm binding and
/// the app ask the core for these and `validate` checks them.
struct SimulationLimits {
  Range duration_s{1e-3, 600.0};
  Range dt_s{1e-6, 0.05};
  Range tolerance{1e-12, 1e-2};
  Range sample_interval_s{1e-6, 600.0};
  Range valid_spin_fraction{0.0, 1.0};
  Range spin_rad_s{-1e4, 1e4};
  Range height_m{0.0, 1000.0};
  Range tilt_deg{-89.0, 89.0};
  Range elements_per_wing{1.0, 200.0};
  double max_steps = 1e7;    // duration / dt: keeps a run under a minute or so
  double max_samples = 1e6;  // duration / sample interval: keeps the output under ~500 MB
};

/// Throws InputError naming the field ("duration_s: must be within 0.001..600, got 1000").
void validate(const SimulationSettings& settings);

struct FlightSample {
  double t_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // centre of mass, world
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_rad_s = Eigen::Vector3d::Zero();       // world
  Eigen::Vector3d angular_momentum = Eigen::Vector3d::Zero();  // world, about the COM
  double spin_rad_s = 0.0;                                     // omega along the stick
  double tilt_rad = 0.0;                                       // stick from vertical
  double kinetic_energy_J = 0.0;
  double inflow_m_s = 0.0;  // the wake's uniform inflow v0, down the stick
  double height_m() const { return position_m.y(); }
};

/// How a flight ended.
enum class EndReason { TimeLimit, Landed, Diverged };
/// Why the quasi-steady model stops being trustworthy (paper 8), if it does.
enum class ModelLimit { None, SpinDecayed, FastDescent };

/// The words of the JSON output: "time limit", "landed", "diverged".
const char* name(EndReason reason);
/// "none", "spin decayed" (below valid_spin_fraction of the launch spin, or reversed) or
/// "fast descent" (falling faster than the blade tips move).
const char* name(ModelLimit limit);

struct Flight {
  std::vector<FlightSample> samples;
  bool failed = false;  // the stick tilted past 30 degrees while the model held
  double failure_time_s = -1.0;
  double flight_time_s = 0.0;  // until the flight ended: the time to the ground when landed
  double max_height_m = 0.0;   // of the centre of mass
  bool landed = false;         // the lowest point reached the ground
  EndReason end_reason = EndReason::TimeLimit;
  double model_valid_until_s = 0.0;  // <= flight_time_s; past it the model is rough
  ModelLimit model_limit = ModelLimit::None;
  int steps = 0;           // accepted RK4 steps
  int rejected_steps = 0;  // steps retried with a shorter step
};

/// The loads `bamboo forces` reports: the copter at rest in the design frame (the body frame's
/// axes) moving steadily with centre-of-mass velocity v and angular velocity omega, with the
/// wake in equilibrium with them when `inflow` (else the paper's still air).
struct SteadyLoads {
  AeroLoads loads;
  BodyInflow wake;
  std::vector<WingElement> elements;  // the simulator's cut, in the design frame
  std::vector<ElementState> states;   // one per element
  Eigen::Vector3d center_of_mass_m = Eigen::Vector3d::Zero();  // design frame
};
SteadyLoads steady_loads(const Design& design, const CoefficientTable& coefficients,
                         const Eigen::Vector3d& velocity_m_s, const Eigen::Vector3d& omega_rad_s,
                         int elements_per_wing, bool inflow);

/// A pure function of model, coefficients, launch and settings.
Flight simulate(const FlightModel& model, const CoefficientTable& coefficients,
                const Launch& launch, const SimulationSettings& settings = {});

}  // namespace bamboo
