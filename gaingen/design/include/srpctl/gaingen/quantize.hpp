// Fixed-point tables for the q31 firmware: scaling, formats, and what quantization costs.
//
// Signals are normalised by the declared ranges (mission [firmware]): z_s = S^-1 z with
// S = diag(state ranges, disturbance ranges), y_s = S_y^-1 y, u_s = S_u^-1 u, and stored as Q29 (the
// estimate: |z_s| < 4) and Q30 (measurements and commands: |s| < 2, one bit of headroom above the
// declared range). The estimate's format is one bit coarser so that the correction z + L e, with
// |L_s| < 1 in Q31, lands on the 32-bit word like the prediction (below). The tables become
//   (Phi - I)_s = S^-1 (Phi - I) S,  Gamma_s = S^-1 Gamma S_u,  C_s = S_y^-1 C_z S,
//   L_s = S^-1 L S_y,  K_s = S_u^-1 K_aug S,  Init_s = S^-1 Init S_y,
// (full matrices here and in design.json; the firmware tables store the plant rows of (Phi - I)_s and
// Gamma_s and the plant columns of C_s, table_layout.hpp: the rest is zero and changes no format)
// each in the Q format with the most fractional bits that holds its largest entry,
// F = floor(log2((2^31 - 1) / max|M|)), rounding to nearest, but at most F_w = 32 + F_out - F_x (F_out
// the format of the sum's result, F_x of the signal the matrix multiplies) and at most 32: at F_w the
// sum's binary point is the int64's word boundary (result shift 32), whose finish is two instructions
// and whose value term stays out of the int64 (fixed_point.hpp, QHeadroomAccumulator); a finer
// coefficient would only add bits below the result's rounding. Phi - I and Gamma (|.| < 1/2 and < 1 in
// delta form, Middleton & Goodwin 1986) and L (< 1) meet F_w when the ranges are declared as intended.
// A matrix that needs F < 0 cannot be met in 32 bits and is refused (InfeasibleError).
//
// int64 headroom (the firmware's sums are int64, fixed_point.hpp QHeadroomAccumulator): every sum the
// step forms, at its scale F_acc = max(F_out, F_M + F_x over its products), must satisfy
//   2^31 * (2^(F_acc - F_v) [value term, if any] + sum_c |M_rc raw| 2^(F_acc - F_M - F_x)) <= 2^63 - 1 - 2^(s-1)
// with s = F_acc - F_out (no value term when s = 32: it stays out of the int64), for every row r: the bound with every
// signal at its most negative raw value -2^31 (the largest magnitude any int32 signal takes). The sums: prediction
// (value z, Phi - I and Gamma in one sum), innovation (value y, C), correction (value zbar, L), start (Init), command
// (K). When a row fails, the coefficient matrix of that sum with the most fractional bits loses one (its raws halve)
// and the check repeats; a matrix at F = 0 that still fails is refused (InfeasibleError). The firmware checks the same
// bound on the emitted raws (fw::check_tables in table_checks.hpp, static_assert in gains.hpp).
//
// Norm limit (mission actuators.max_norm, optional): in stored units the command is u_s = S_u^-1 u, so
// ||u_SI|| = S_ref ||W u_s|| with W = diag(S_u,j / S_ref), S_ref = max_j S_u,j (W <= I, Q30 holds 1),
// max_norm_s = limit_SI / S_ref in Q30, rounded down (never a looser limit) and capped at 2^31 - 1 raw.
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

inline constexpr int kStateFracBits = 29;        // z_s, the estimate (plant and disturbance states)
inline constexpr int kMeasurementFracBits = 30;  // y_s, and the innovation
inline constexpr int kCommandFracBits = 30;      // u_s, and the norm limit's weights and limit

struct QuantizedMatrix {
  std::string name;
  int frac_bits = 0;
  double max_abs = 0.0;    // largest scaled entry
  double max_error = 0.0;  // largest |quantized - scaled|
  Eigen::MatrixXd scaled;  // exact double, stored units
  Eigen::MatrixXd raw;     // integers round(scaled * 2^F), |raw| <= 2^31 - 1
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
  // Norm limit (Q30 raws): present or not, W's diagonal, the limit in stored units of ||W u||.
  bool norm_limited = false;
  double max_norm_raw = 0.0;
  Eigen::VectorXd norm_weight_raw;
};

/// Scales and quantizes the design for q31. Preconditions: mission.firmware declares every range.
QuantizedDesign quantize(const Design& design, const mission::Mission& mission);

}  // namespace srpctl::gaingen
