// A mission file, loaded and validated: every section of docs/mission-format.md as plain data in SI units
// (m, s, m/s, m/s^2, kg, m^2, W/m^2, rad; orbital elements, given in degrees, are converted to Cartesian
// states). The contract keys are docs/design.md 2.2.
//
// Every key is checked when the file is loaded: an unknown key, a wrong type, a value out of range, NaN or
// infinity, matrices of the wrong shape, Q not symmetric positive semidefinite, R not symmetric positive
// definite, poles outside the open left half plane or not in conjugate pairs all throw InputError
// (FILE:LINE:COL: error: KEY: ...). A Mission returned by load_mission is therefore consistent: every
// vector and matrix has the size the plant dimensions below say it has.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "srpctl/mission/input_error.hpp"
#include "srpctl/mission/names.hpp"  // the enumerations and their keywords

namespace srpctl::mission {

// Files above this size are rejected before they are read (a mission file is a few kilobytes).
inline constexpr std::uintmax_t kMaxMissionFileBytes = 1024 * 1024;

// Sizes of the linear plant x' = A x + B u + G w, y = C x (n states, m inputs, p outputs, q disturbances).
struct PlantDimensions {
  Eigen::Index states = 0;
  Eigen::Index inputs = 0;
  Eigen::Index outputs = 0;
  Eigen::Index disturbances = 0;
};

struct MissionSection {
  std::string name;
  double mu_m3_s2 = 3.986004418e14;  // gravitational parameter of the central body [m^3/s^2]
  // UTC at MECO (t = 0), ISO 8601 "YYYY-MM-DDThh:mm:ss[.f]Z" inside the leap-second table (srpctl::astro's
  // Epoch::parse checks it); required by [forces].
  std::optional<std::string> epoch_utc;
};

struct PlantSection {
  PlantModel model = PlantModel::gravity_gradient;
  int dimension = 2;  // 2 (orbital plane) or 3 for the physical models; 0 for explicit
  // model = explicit only (empty otherwise); G defaults to B.
  Eigen::MatrixXd A, B, C, G;
};

struct ControllerSection {
  double sample_time_s = 0.1;
  ControllerDesign design = ControllerDesign::lqr;
  Eigen::MatrixXd Q;                        // n x n, symmetric positive semidefinite (default identity)
  Eigen::MatrixXd R;                        // m x m, symmetric positive definite (default identity)
  std::vector<std::complex<double>> poles;  // continuous-time, n of them; required for design = place
  double gamma_backoff = 1.1;               // H-infinity: design gamma = gamma_backoff * gamma_min, > 1
};

struct ObserverSection {
  ObserverDesign design = ObserverDesign::place;
  // Continuous-time, mapped to z = exp(s T). n poles, or n + q when disturbance = true: the first n are the
  // plant-state poles (the non-augmented observer uses them), the last q those of the disturbance states.
  std::vector<std::complex<double>> poles;
  bool disturbance = true;  // augment with constant disturbance states entering through G
  // True when the file gave only the n plant-state poles and the q disturbance poles were derived
  // (0.8 Re of the slowest given pole, spread by 5 %; docs/mission-format.md).
  bool disturbance_poles_derived = false;
};

// Discrete-time noise model for observer.design = kalman (what MATLAB's kalman(sys_d, Qn, Rn) takes):
// x+ = A_d x + B_d u + G_d w, y = C x + v, E[w w'] = process_noise, E[v v'] = measurement_noise, and the
// disturbance states (if any) a random walk d+ = d + e with E[e e'] = disturbance_noise.
struct KalmanSection {
  Eigen::MatrixXd process_noise;      // q x q [(m/s^2)^2], symmetric positive semidefinite
  Eigen::MatrixXd measurement_noise;  // p x p [m^2], symmetric positive definite
  Eigen::MatrixXd disturbance_noise;  // q x q [(m/s^2)^2] when observer.disturbance, else empty; PSD
};

struct SrpSection {
  SrpModel model = SrpModel::constant;
  // constant: the acceleration vector itself [m/s^2] in the inertial frame (q entries for explicit plants).
  // Given as `acceleration_vector`, or as the paper's magnitude w and incidence theta0 (Section V):
  // a = w * [cos^2 theta0, sin theta0 cos theta0 (, 0)].
  Eigen::VectorXd constant_acceleration_m_s2;
  std::optional<double> constant_magnitude_m_s2;  // w, when given that way
  // theta0 (constant), or the flat plate's incidence: its normal is the Sun direction turned by this angle
  // about the z axis (the orbit normal of planar missions).
  double incidence_rad = 0.0;
  double area_m2 = 0.0;             // cannonball, flat-plate
  double mass_kg = 0.0;             // cannonball, flat-plate
  double cr = 0.0;                  // cannonball radiation-pressure coefficient, [1, 2]
  double reflectivity = 0.0;        // flat-plate specular reflectivity eps_s, [0, 1]
  double diffuse = 0.0;             // flat-plate diffuse reflectivity eps_d, eps_s + eps_d <= 1
  double solar_flux_W_m2 = 1361.0;  // at 1 AU
  // Unit vector Earth -> Sun, inertial frame (physical plants): as given, or with [forces] the ephemeris' Sun at
  // the epoch (the truth then moves it along the arc; the design's model holds it).
  Eigen::VectorXd sun_direction;
  bool sun_direction_given = false;  // the file gave sun_direction
  ShadowModel shadow = ShadowModel::none;
};

// [forces]: what the truth adds to two-body gravity (docs/force-models.md), physical 3D plants with an epoch
// only. Without the section the truth is two-body gravity plus [srp] as before (a fixed Sun, no epoch).
struct ForcesSection {
  std::vector<ForceName> models;       // in the file's order; "srp" iff there is an [srp] section
  std::filesystem::path gravity_file;  // j2, zonal, field; empty: the shipped GGM03S to degree 20 (hostsim's data)
  int degree = 20;                     // field: N <= 20
  int order = 20;                      // field: M <= N
  AtmosphereName atmosphere = AtmosphereName::harris_priester;  // drag
  double harris_priester_exponent = 2.0;                        // drag, Harris-Priester: n in [2, 6]
  double drag_coefficient = 2.2;                                // drag: C_D
  double drag_area_m2 = 0.0;                                    // drag: A normal to the relative wind
  double mass_kg = 0.0;      // drag: m, [srp] mass when the SRP model has one (one spacecraft, one mass)
  bool moon_shadow = false;  // srp: the Moon occults the Sun too
  bool uses(ForceName name) const;
  bool uses_gravity_file() const;  // j2, zonal or field
};

struct GuidanceSection {
  Eigen::VectorXd target_position_m;  // end of the Lambert arc, inertial frame (or from target_elements)
  double time_of_flight_s = 0.0;
  int revolutions = 0;
  bool retrograde = false;
  LambertBranch branch = LambertBranch::low;                // which multi-revolution solution (revolutions > 0)
  GuidanceReference reference = GuidanceReference::kepler;  // corrected: needs [forces]
  // The firmware solves Lambert again once, this long after MECO [s], from its estimate to the target (kepler only).
  std::optional<double> retarget_at_s;
};

struct ScenarioSection {
  // Physical plants: state at MECO; the linearization point of the plant and the start of the Lambert arc.
  // Given as meco_position (and meco_velocity), or as meco_elements, which sets both (orbital_elements.hpp).
  Eigen::VectorXd meco_position_m;
  std::optional<Eigen::VectorXd> meco_velocity_m_s;  // absent: exactly the Lambert arc's initial velocity
  Eigen::VectorXd injection_position_error_m;        // added to the MECO state (default zero)
  Eigen::VectorXd injection_velocity_error_m_s;
  // Explicit plants: the initial state deviation (n entries, default zero).
  Eigen::VectorXd initial_state;
  double horizon_s = 0.0;  // physical plants: defaults to guidance.time_of_flight
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-9;  // [m, m/s] on the deviation from the reference arc
};

struct SensorsSection {
  Eigen::VectorXd position_noise_m;  // p entries, 1-sigma white noise per axis
  Eigen::VectorXd bias_m;            // p entries
  double dropout_probability = 0.0;  // [0, 1)
  double quantization_m = 0.0;       // 0: none
  std::uint64_t seed = 1;
};

struct ActuatorsSection {
  std::optional<Eigen::VectorXd> max_acceleration_m_s2;  // m entries, per-axis saturation; absent: unbounded
  std::optional<double> max_norm_m_s2;                   // saturation of |u|; absent: unbounded
  int delay_samples = 0;
};

// Declared signal ranges: the largest magnitude each signal may reach, per component; the fixed-point
// formats are chosen from them. Required when q31 is emitted.
struct FirmwareSection {
  std::vector<Arithmetic> arithmetics{Arithmetic::float64,
                                      Arithmetic::float32};  // q31 only on request: it needs ranges
  std::optional<Eigen::VectorXd> state_error_range;          // n entries [m..., m/s...]
  std::optional<Eigen::VectorXd> output_error_range;         // p entries [m]
  std::optional<Eigen::VectorXd> command_range;              // m entries [m/s^2]
  std::optional<Eigen::VectorXd> disturbance_range;          // q entries [m/s^2]
  std::optional<double> innovation_gate_m;                   // reject y when any |y - C x_hat| exceeds it
  int max_consecutive_rejections = 10;                       // only with innovation_gate
};

// 1-sigma dispersions of a Monte Carlo campaign; relative ones are fractions of the nominal value.
struct MonteCarloSection {
  bool declared = false;  // the file has a [montecarlo] section (hostsim ranges flies a campaign then)
  int runs = 100;
  std::uint64_t seed = 1;
  double injection_position_sigma_m = 0.0;    // per axis
  double injection_velocity_sigma_m_s = 0.0;  // per axis
  double srp_area_sigma = 0.0;                // relative
  double srp_mass_sigma = 0.0;                // relative
  double srp_reflectivity_sigma = 0.0;        // relative, of cr or rho
  double srp_incidence_sigma_rad = 0.0;
  double sensor_noise_sigma = 0.0;   // relative, of sensors.position_noise
  double sensor_bias_sigma_m = 0.0;  // per axis, added to sensors.bias
  double thrust_scale_sigma = 0.0;   // relative
  double thrust_misalignment_sigma_rad = 0.0;
  double drag_coefficient_sigma = 0.0;  // relative, of forces.drag_coefficient
  double drag_area_sigma = 0.0;         // relative, of forces.drag_area
};

struct Mission {
  MissionSection mission;
  PlantSection plant;
  PlantDimensions dimensions;
  ControllerSection controller;
  ObserverSection observer;
  std::optional<KalmanSection> kalman;      // present iff the file has [kalman]; required for observer kalman
  std::optional<SrpSection> srp;            // absent: no SRP
  std::optional<ForcesSection> forces;      // absent: two-body gravity (+ [srp])
  std::optional<GuidanceSection> guidance;  // present iff the plant is physical
  ScenarioSection scenario;
  SensorsSection sensors;
  ActuatorsSection actuators;
  FirmwareSection firmware;
  MonteCarloSection montecarlo;
};

// Reads a mission file's bytes, refusing files above kMaxMissionFileBytes before reading them
// (InputError at 0:0 with key `<file>` for a missing, unreadable or too large file). The CLI hashes these
// bytes for the gains banner, so that the hash is of exactly what was parsed.
std::string read_mission_file(const std::filesystem::path& file);

// Parses and validates a mission from its TOML text; `file` names it in error messages.
Mission parse_mission(std::string_view toml_text, const std::filesystem::path& file);

// parse_mission with command-line overrides (`--set KEY=VALUE`, docs/mission-format.md "Overriding keys"):
// each entry of `overrides` is KEY=VALUE, KEY a dotted path of bare keys (`controller.sample_time`), VALUE
// a TOML value. Each is parsed as the one-line TOML document KEY=VALUE and replaces or adds that key in the
// parsed file before the section readers run, in order (a later one wins), so every check of the file
// applies to it. A malformed override throws InputError(`--set 'KEY=VALUE'`, {1, COL}, "<--set>", ...); an
// error the readers find in an overridden key is reported as `<--set KEY>:1:COL: error: KEY: ...`, COL a
// column of the KEY=VALUE argument.
Mission parse_mission(std::string_view toml_text, const std::filesystem::path& file,
                      const std::vector<std::string>& overrides);

// read_mission_file + parse_mission.
Mission load_mission(const std::filesystem::path& file);

// Where `dotted_key` ("controller.gamma_backoff") is in a mission's TOML text: the position of its value,
// or, when the key is absent (a default was used), of the nearest enclosing table that is present, else
// 1:1. For messages about a valid mission whose design fails (the CLI's exit-3 errors).
SourcePosition locate_key(std::string_view toml_text, std::string_view dotted_key);

}  // namespace srpctl::mission
