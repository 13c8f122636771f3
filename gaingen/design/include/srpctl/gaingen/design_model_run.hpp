// The design model's nominal run (`gaingen check`, docs/mission-format.md "[firmware]"): the discrete closed
// loop gaingen designed, flown from the mission's initial deviation without noise, and the largest magnitude
// each signal the [firmware] ranges bound reaches. gaingen has no truth model (hostsim's is the truth:
// `hostsim ranges` proposes the ranges from it, docs/hostsim.md "Proposing fixed-point ranges"); this is the
// model the gains were designed on, so that a gains-only build can say which declared range it exceeds.
//
// The loop (design.hpp's matrices, SI units; d the mission's constant disturbance, below):
//   plant       x_{k+1} = A_d x_k + B_d u_k + G_d d,     y_k = C x_k        (no noise, bias, dropout or delay)
//   observer    k = 0:  z_0 = Init y_0                                     (the firmware's first valid sample)
//               k >= 1: zbar_k = Phi z_{k-1} + Gamma u_{k-1},  z_k = zbar_k + L (y_k - C_z zbar_k)
//               (the current form the firmware flies, controller.hpp; Gamma = [B_d; 0], z = [x_hat; d_hat])
//   command     c = -K_aug z_k; per axis c_j <- min(max(c_j, -u_max_j), u_max_j) (actuators.max_acceleration);
//               then, when ||c||_2 > max_norm (actuators.max_norm), c <- c max_norm / ||c||_2; u_k = c,
//               applied at once and held over the sample (the firmware's limits; the prediction uses u_k)
//   samples     k = 0 .. N, N = round(horizon / T), t_k = k T (hostsim's count).
// Every matrix-vector product is summed in index order, one rounding per operation (no library kernel), so
// the run is reproducible bit for bit by the reference (tests/reference/gaingen/design_model_run.py).
//
// Tracked, per component, the largest magnitude and the first sample where it was reached (a strictly
// larger value replaces): the plant part of z (x_hat), the measurement y, the command u after the limits,
// and the disturbance part of z (d_hat). A value that is not finite is reported (finite = false).
//
// The mission's run (design_model_run):
//   initial state  explicit plants: scenario.initial_state. Physical plants: the injection errors
//                  [injection_position_error; injection_velocity_error] (Hill-frame vectors for
//                  clohessy-wiltshire, as hostsim reads them). The MECO-vs-arc velocity difference
//                  (scenario.meco_velocity - the Lambert arc's v1) is NOT included: gaingen has no Lambert
//                  solver (hostsim's astro library does); `meco_velocity_omitted` says when the mission gives
//                  one, and the run then starts from the injection errors alone.
//   disturbance    explicit plants: srp.acceleration_vector (0 without [srp]). Physical plants: the SRP
//                  acceleration at the MECO position, held constant: `constant` its vector; `cannonball`
//                  -Cr (A/m) P s_hat; `flat-plate` -P (A/m) cos(th) [(1 - e_s) s_hat + 2 (e_s cos(th) + e_d/3) n_hat]
//                  (srpctl::astro's models, docs/mission-format.md [srp]), P = solar_flux / c; 0 when the
//                  cylindrical shadow covers MECO (r.s < 0 and |r - (r.s) s| < R_E = 6378137 m). For
//                  clohessy-wiltshire the vector is turned into the Hill frame at MECO: x = r_hat, z = the
//                  reference arc's orbit normal, +-(r1 x r2)/|r1 x r2| with the sign of the arc's sense
//                  (prograde: z component >= 0; planar missions: +-z), y = z x x. Planar missions take x, y.
//
// check_ranges compares each declared [firmware] range with the run: position_error_range (physical) bounds
// x_hat's positions and y, velocity_error_range x_hat's velocities, state_error_range (explicit) x_hat,
// output_error_range (explicit) y, command_range u, disturbance_range d_hat. A range holds when it is >= the
// largest magnitude reached (and the run is finite).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "srpctl/gaingen/design.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::gaingen {

/// The discrete loop of the header, every matrix in SI units.
struct DesignLoop {
  Eigen::MatrixXd Ad, Bd, Gd, C;         // plant: n x n, n x m, n x q, p x n
  Eigen::MatrixXd phi, gamma, cz, L, K;  // observer model (nz x nz, nz x m, p x nz), gain nz x p, K_aug m x nz
  Eigen::MatrixXd init;                  // nz x p
  Eigen::VectorXd x0;                    // n
  Eigen::VectorXd d;                     // q, the constant disturbance through G_d
  std::optional<Eigen::VectorXd> u_max;  // m entries > 0; absent: no per-axis limit
  std::optional<double> max_norm;        // > 0; absent: no norm limit
  double sample_time_s = 0.0;
  long samples = 0;  // N: samples k = 0 .. N
};

/// The largest magnitude of one component and where it was first reached.
struct SignalPeak {
  double value = 0.0;
  long sample = 0;
  double t_s = 0.0;
};

struct LoopPeaks {
  std::vector<SignalPeak> estimate;     // x_hat, n entries
  std::vector<SignalPeak> output;       // y, p entries
  std::vector<SignalPeak> command;      // u after the limits, m entries
  std::vector<SignalPeak> disturbance;  // d_hat, nz - n entries
  bool finite = true;
};

/// Flies the loop of the header. Preconditions: consistent dimensions (phi, cz, L, K, init with nz >= n rows
/// or columns as stated), samples >= 0; std::invalid_argument otherwise.
LoopPeaks simulate_loop(const DesignLoop& loop);

struct DesignModelRun {
  DesignLoop loop;
  LoopPeaks peaks;
  bool meco_velocity_omitted = false;  // physical: scenario.meco_velocity given, its difference to v1 left out
  std::string disturbance_source;      // how d was obtained, for the report
};

/// The mission's run of the header. Preconditions: `design` is design(mission).
DesignModelRun design_model_run(const Design& design, const mission::Mission& mission);

/// One axis of a [firmware] range against the run.
struct RangeCheck {
  std::string key;     // "position_error_range", ...
  std::string axis;    // "x", "vx", "1", ... (as hostsim ranges names them)
  std::string unit;    // "m", "m/s", "m/s^2", "" (explicit plants' model units)
  std::string signal;  // which signal reached the value: "estimate", "measurement", "command", ...
  std::optional<double> declared;
  SignalPeak reached;
  bool finite = true;
  bool holds() const { return finite && declared.has_value() && reached.value <= *declared; }
};

/// Every axis of every range key the mission's plant has (declared or not), in the order of the
/// [firmware] table of docs/mission-format.md.
std::vector<RangeCheck> check_ranges(const DesignModelRun& run, const mission::Mission& mission);

}  // namespace srpctl::gaingen
