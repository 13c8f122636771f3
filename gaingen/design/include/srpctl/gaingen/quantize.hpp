// Fixed-point tables for the q31 firmware: scaling, formats, and what quantization costs.
//
// Signals are normalised by the declared ranges (mission [firmware]): z_s = S^-1 z with
// S = diag(state ranges, disturbance ranges), y_s = S_y^-1 y, u_s = S_u^-1 u, and stored as Q30
// (|s| < 2: one bit of headroom above the declared range). The tables become
//   (Phi - I)_s = S^-1 (Phi - I) S,  Gamma_s = S^-1 Gamma S_u,  C_s = S_y^-1 C_z S,
//   L_s = S^-1 L S_y,  K_s = S_u^-1 K_aug S,  Init_s = S^-1 Init S_y,
// each in the Q format with the most fractional bits (at most 31) that holds its largest entry:
// F = floor(log2((2^31 - 1) / max|M|)), rounding to nearest. A matrix that needs F < 0 cannot be met in
// 32 bits and is refused (InfeasibleError).
//
// Costs, reported in design.json:
//   - coefficient error: max |round(M 2^F) 2^-F - M| per matrix (<= 2^-(F+1));
//   - the closed loop (plant + quantized observer/controller, no saturation) with the quantized
//     tables: its eigenvalues and spectral radius, refused when >= 1;
//   - the rounding bound: every step rounds zbar, the innovation, z and u to 0.5 LSB. Driving the
//     quantized loop M with that worst-case injection E w (|w| <= 0.5 LSB) bounds the deviation from
//     the exact-arithmetic loop by sum_t |M^t| |E| 0.5 LSB (element-wise), given in SI units for the
//     plant states [m, m/s] and the command [m/s^2].
#pragma once

#include <Eigen/Dense>
#include <string>

#include "srpctl/gaingen/design.hpp"

namespace srpctl::gaingen {

inline constexpr int kSignalFracBits = 30;

struct QuantizedMatrix {
  std::string name;
  int frac_bits = 0;
  double max_abs = 0.0;     // largest scaled entry
  double max_error = 0.0;   // largest |quantized - scaled|
  Eigen::MatrixXd scaled;   // exact double, stored units
  Eigen::MatrixXd raw;      // integers round(scaled * 2^F), |raw| <= 2^31 - 1
};

struct QuantizedDesign {
  Eigen::VectorXd state_range, measurement_range, command_range;  // S, S_y, S_u diagonals [SI]
  QuantizedMatrix phi_minus_i, gamma, c, l, k, init;
  ComplexList loop_eigenvalues;
  double loop_spectral_radius = 0.0;
  double max_loop_eigenvalue_shift = 0.0;  // max over eigenvalues of |quantized - double|, matched
  bool rounding_bound_converged = false;
  Eigen::VectorXd rounding_bound_state;    // n entries [m, m/s]
  Eigen::VectorXd rounding_bound_command;  // m entries [m/s^2]
  // Boundary conversion (gains.hpp): stored per SI, SI per stored.
  Eigen::VectorXd measurement_scale, command_unit;
  // Limits in stored units, from the mission (actuators, firmware).
  Eigen::VectorXd u_max_raw, y_max_raw, gate_raw;
};

/// Scales and quantizes the design for q31. Preconditions: mission.firmware declares every range.
QuantizedDesign quantize(const Design& design, const mission::Mission& mission);

}  // namespace srpctl::gaingen
