// The truth model of one mission run: initial state, reference arc, plant, SRP, sensors and thrusters.
//
// State: the deviation from the reference (docs/design.md 2.2's x), carried as a 6-vector `y`:
//   physical plants  y = [δr; δv] in 3D [m, m/s] (z = 0 for planar missions), δ = true − reference arc;
//   paper/explicit   y = [x; 0] with x the model's n ≤ 6 states.
// Truth dynamics between two samples, the command u held constant (zero-order hold, docs/design.md 4):
//   plant.model = "gravity-gradient" or "clohessy-wiltshire": the nonlinear two-body orbit + SRP, integrated
//       in Encke form about the reference Lambert arc (astro::integrate_encke, Dormand–Prince 5(4) with error
//       control); y stays inertial for both;
//   plant.model = "paper" or "explicit": the linear model x' = A x + B u + G w the paper simulates
//       (docs/design.md 6.6). With a constant w (the paper's constant SRP, no SRP, explicit plants' vector) the
//       step over one sample is the exact zero-order-hold transition, in increment form
//         x_{k+1} = x_k + ((Φ − I) x_k + Γ u_k + Γ_w w),  Φ − I = A Ψ,  Γ = Ψ B,  Γ_w = Ψ G,
//         Ψ = ∫_0^T e^{As} ds  (the input block of the exponential of the augmented matrix [[A, I], [0, 0]] T:
//       control::c2d_zoh; C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE TAC
//       23(3), 1978), computed once per scenario. Exact up to rounding, and no right-hand sides per sample.
//       The increment form matters: Φ = I + O(T) rounded to double errs by half an ulp of 1 in the same
//       direction every sample (40 000 samples: 2e-12 relative on the paper's saddle), Φ − I = A Ψ does not.
//       With an SRP model that varies along the arc (cannonball, flat plate, shadow), w = SRP at the true
//       position ρ(t) + δr, integrated by Dormand–Prince 5(4).
// Forces ([forces], docs/force-models.md): with the section the nonlinear truth's perturbing acceleration is
//   a_p(t, x) = u + a_forces(t, x) − ΔGM r/r³,   ΔGM = GM_file − mission.mu,
// a_forces the astro::ForceModel of the listed models (its SRP: the Sun from the ephemeris at epoch + t, the mission's
// shadow model) and ΔGM the central term's difference when a gravity file is used (the Encke reference and the
// Lambert arc keep mission.mu); t is TT seconds since mission.epoch (MECO). Without it, u + the SRP above.
// Guidance under [forces] (guidance.reference): "kepler" keeps the Lambert arc as the reference the controller
// follows, so it fights every force the arc does not have (the disturbance states estimate them); "corrected"
// replaces the arc's initial velocity by astro::correct_transfer_velocity's (single shooting under the truth's forces,
// u = 0, to the target at the time of flight) and the reference by that perturbed arc, sampled once
// (astro::sample_reference_arc). The Encke reference is then the Kepler arc through the corrected initial state, and
// the guidance arc's deviation from it at each sample, Scenario::guidance_offset, is subtracted from y to give what
// the firmware sees: x = y − guidance_offset[k] (tracking_deviation). Both report the miss of the reference itself,
// flown without errors or commands under the forces (Scenario::guidance).
// Reference arc: the Lambert arc (astro::solve_lambert) from scenario.meco_position to guidance.target_position
// in guidance.time_of_flight with the requested revolutions/branch; ρ(t) = propagate_kepler(r1, v1, t).
// Initial deviation: δr = injection_position_error, δv = (meco_velocity − v1) + injection_velocity_error;
// explicit plants: scenario.initial_state.
// The Hill frame (plant.model = "clohessy-wiltshire", Scenario::hill; docs/design.md 7.1): the model state x the
// firmware sees and the trace records is y in the Hill (LVLH) frame of the reference arc ρ(t), v_ρ(t):
//   x̂ = ρ̂, ẑ = ĥ = ρ×v_ρ / |ρ×v_ρ|, ŷ = ẑ × x̂;  R_HN = [x̂ ŷ ẑ]ᵀ,  ω_H = (0, 0, |h| / |ρ|²)
//   δr_H = R_HN δr_N,  δv_H = R_HN δv_N − ω_H × δr_H   (planar: the first two components),
// the frame's own rotation removed from the velocity (ĥ is fixed on a Keplerian arc, so the frame turns about
// ẑ alone, at |h|/|ρ|², which is n only on a circular arc). The command is in the Hill frame: delay,
// saturation and the thrust map act on it there (thrusters fixed in an LVLH-held body), and the truth gets
// u_N = R_HN(t_k)ᵀ u_H, held over the sample (the frame turns |h|/|ρ|² T in one sample, 1e-4 rad at 0.1 s in LEO).
// The injection errors are Hill-frame vectors at t = 0, converted by the inverse transform
//   δr_N = R_HNᵀ δr_H,  δv_N = R_HNᵀ (δv_H + ω_H × δr_H),
// then added to the MECO-vs-arc velocity difference (inertial). Sensor bias, noise and the actuator limits act
// on Hill-frame components; the quantization rounds the absolute position in the Hill frame, (|ρ|, 0, 0) + δr_H;
// the Sun direction stays inertial. The arc is sampled once per scenario (Scenario::guidance_samples).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "srpctl/astro/dopri5.hpp"
#include "srpctl/astro/force_model.hpp"
#include "srpctl/astro/srp.hpp"
#include "srpctl/astro/state.hpp"
#include "srpctl/mission/exit_status.hpp"
#include "srpctl/mission/guidance_arc.hpp"
#include "srpctl/mission/mission.hpp"
#include "srpctl/mission/plant.hpp"

namespace srpctl::hostsim {

using astro::Vector6d;

enum class TruthModel { linear, encke };

/// A valid mission that hostsim cannot run (dimensions or arithmetic not compiled in); exit status 2.
class Unsupported : public std::runtime_error {
 public:
  explicit Unsupported(const std::string& what) : std::runtime_error(what) {}
};

/// A fault injected into the measurement delivered to the firmware at steps first..last (inclusive), after
/// the sensor model (`hostsim run --sensor-faults`, docs/hostsim.md): every component, or only `axis`.
struct SensorFault {
  enum class Kind { nan, inf, minus_inf, drop, offset, set };
  long first = 0, last = 0;  // steps k
  Kind kind = Kind::nan;
  double value_m = 0.0;  // offset: added [m]; set: the value delivered [m]
  int axis = -1;         // -1: every component
};

/// Parses SPEC = FAULT{,FAULT}, FAULT = K[-K2]:KIND[@AXIS], KIND = nan | inf | -inf | drop | offset=V | set=V
/// (V a finite number [m]). Throws std::invalid_argument saying what is wrong and what is expected.
std::vector<SensorFault> parse_sensor_faults(const std::string& spec);

struct Scenario {
  const mission::Mission* mission = nullptr;  // the mission it was built from (outlives the Scenario)
  TruthModel truth = TruthModel::linear;
  bool hill = false;     // plant.model = "clohessy-wiltshire": x, measurements and commands in the Hill frame (above)
  bool physical = true;  // positions and velocities in m, m/s (not an explicit plant)
  int dimension = 2;     // physical plants: 2 or 3
  Eigen::Index n = 0, nu = 0, ny = 0, nq = 0;  // model states, inputs, outputs, disturbances
  mission::LinearPlant plant;                  // the continuous model (linear truth; C for the sensor)
  Eigen::Matrix<double, 6, 6> A6;              // plant.A, B, G padded with zeros (linear truth)
  Eigen::Matrix<double, 6, 3> B6, G6;
  double mu = 0.0;
  astro::CartesianState reference_t0;  // the arc at t = 0 (physical plants)
  astro::SrpModel srp;                 // physical plants without [forces]
  // [forces] (header comment): the model (shared by the copies of a scenario) and ΔGM [m³/s²]; null without.
  std::shared_ptr<const astro::ForceModel> forces;
  double central_gm_difference_m3_s2 = 0.0;
  // guidance.reference = "corrected" (header comment): the guidance arc − the Kepler arc through reference_t0 at
  // t = kT, k = 0 .. samples (shared by a scenario's copies); empty for the Kepler reference, whose arcs coincide.
  std::shared_ptr<const std::vector<Vector6d>> guidance_offset;
  mission::GuidanceCheck guidance;  // [forces]: the reference arc flown under the forces (guidance_arc.hpp)
  // Physical plants: the guidance arc at every sample k = 0 .. samples (guidance_at), computed once and shared by a
  // scenario's copies and a campaign's runs: the sensor's raw measurement needs it at every sample (fly.hpp). Null
  // for arcs of 2^20 samples or more, which guidance_at propagates at each sample.
  std::shared_ptr<const std::vector<astro::CartesianState>> guidance_samples;
  Eigen::VectorXd disturbance;  // explicit plants: the constant w (nq entries)
  Vector6d initial;             // y(0)
  double sample_time_s = 0.0;
  long samples = 0;  // horizon / sample time, rounded to the nearest integer
  astro::Dopri5Options integrator;
  // The exact step (header comment): Φ − I, Γ and Γ_w w padded to 6 states and 3 inputs with zeros.
  bool exact_step = false;
  Eigen::Matrix<double, 6, 6> PhiMinusI6 = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 3> Gamma6 = Eigen::Matrix<double, 6, 3>::Zero();
  Vector6d disturbance_step6 = Vector6d::Zero();
  Eigen::Matrix<double, 6, 6> C6 = Eigen::Matrix<double, 6, 6>::Zero();  // plant.C padded (the sensor, e = C x)
  // Thrusters: the applied acceleration is thrust_map * sat(command) (upper-left nu x nu block);
  // identity by default, a scaled rotation about z for a Monte Carlo run's thrust dispersions.
  Eigen::Matrix3d thrust_map = Eigen::Matrix3d::Identity();
  // false: no trace is recorded (rows 0, every vector empty); the metrics are accumulated sample by sample
  // (MetricsAccumulator, the same numbers). Monte Carlo: storing per-sample rows was a fifth of a run's time
  // (bench/hostsim/montecarlo_bench.py).
  bool record_trace = true;
  // The trace holds samples k = 0, trace_every, 2 trace_every, ... and always the last (hostsim run --every):
  // the metrics still see every sample, and the rows not written are neither stored nor formatted.
  long trace_every = 1;
  std::vector<SensorFault> sensor_faults;  // applied in order at each step (empty: none)
  bool record_firmware_io = false;         // Trace::io (golden traces)
  // withheld[k]: sample k's measurement is not given to the firmware (it steps with valid = false), though the sensor
  // delivered it and the trace records it as delivered: what a board-clocked HIL flight's board did with the
  // measurements that came after their release, replayed in SIL (hil.hpp). Empty or shorter: none withheld.
  std::vector<bool> withheld;
};

using mission::astro_force;
using mission::ForcesError;

/// Builds the scenario of a validated mission. Throws astro::LambertError / AstroError (bad geometry),
/// Unsupported for explicit plants beyond 6 states or 3 inputs/disturbances, ForcesError (above).
/// `guidance`: a scenario of the nominal mission whose guidance (reference arc, corrected offsets, their check) is
/// taken instead of being solved again: a Monte Carlo run follows the nominal guidance, not one designed for its
/// dispersed forces (and the correction is not paid per run). Its samples must cover this scenario's.
Scenario build_scenario(const mission::Mission& mission, const Scenario* guidance = nullptr);

/// How the CLIs report Unsupported (exit status 2): `FILE: error: WHAT`; the guidance arc's errors as
/// srpctl/mission/guidance_arc.hpp says (no_reference_arc_error, forces_error, reentry_error).
mission::ErrorKind unsupported_error(std::string_view file);
using mission::forces_error;
using mission::no_reference_arc_error;
using mission::reentry_error;

/// `--steps N` of hostsim run and hil: fly only the first N samples (k = 0 .. N-1, the horizon (N-1) T).
/// Throws std::invalid_argument (the message says what is expected) unless 1 <= N <= samples + 1.
/// kWholeHorizon (no --steps given) leaves the scenario as it is.
inline constexpr long kWholeHorizon = std::numeric_limits<long>::min();
void limit_samples(Scenario& scenario, long n);

/// The model state x from y: the first n entries, zeros after (inline: once per sample).
inline Vector6d model_state(const Scenario& s, const Vector6d& y) {
  if (s.truth == TruthModel::linear) return y;  // y = [x; 0]
  Vector6d x = Vector6d::Zero();
  const int d = s.dimension;
  x.head(d) = y.head(d);
  x.segment(d, d) = y.segment(3, d);
  return x;
}

/// The reference arc at time t (physical plants): the Kepler arc the Encke truth's y is a deviation from.
astro::CartesianState reference_at(const Scenario& s, double t);

/// The guidance arc the controller follows at sample k (t = kT): reference_at, plus guidance_offset[k] (corrected);
/// from guidance_samples when it holds k (the same bits).
astro::CartesianState guidance_at(const Scenario& s, long k);

/// y's deviation from the guidance arc at sample k (header comment): y − guidance_offset[k], or y.
inline Vector6d tracking_deviation(const Scenario& s, long k, const Vector6d& y) {
  if (!s.guidance_offset) return y;
  return y - (*s.guidance_offset)[static_cast<std::size_t>(k)];
}

/// The Hill (LVLH) frame of a reference state (header comment): R_HN's rows are x̂, ŷ, ẑ in frame N,
/// rate_rad_s = |h| / |r|², radius_m = |r|. Throws astro::AstroError when r × v = 0 (no orbital plane).
struct HillFrame {
  Eigen::Matrix3d R_HN = Eigen::Matrix3d::Identity();
  double rate_rad_s = 0.0;
  double radius_m = 0.0;
};
HillFrame hill_frame(const astro::CartesianState& reference);

/// The model state x (Hill frame, the layout of model_state) of the inertial deviation y = [δr_N; δv_N].
Vector6d hill_state(const Scenario& s, const HillFrame& f, const Vector6d& y);

/// The inertial deviation [δr_N; δv_N] of a Hill-frame deviation (δr_H, δv_H): hill_state's inverse.
Vector6d inertial_deviation(const HillFrame& f, const Eigen::Vector3d& dr_H, const Eigen::Vector3d& dv_H);

/// y(t1) from y(t0) under the command u (the first nu entries, zeros after; held over [t0, t1]), integrated
/// by Dormand–Prince 5(4) (Encke form for the nonlinear truth). Accumulates integrator stats.
Vector6d advance(const Scenario& s, double t0, double t1, const Vector6d& y, const Eigen::Vector3d& u,
                 astro::Dopri5Stats* total = nullptr);

/// y(t_{k+1}) from y(t_k), t_k = k T, u held: the exact step when s.exact_step, else advance(s, t_k, t_{k+1}).
/// The one truth step of `hostsim run` and `hostsim montecarlo`.
Vector6d advance_sample(const Scenario& s, long k, const Vector6d& y, const Eigen::Vector3d& u,
                        astro::Dopri5Stats* total = nullptr);

}  // namespace srpctl::hostsim
