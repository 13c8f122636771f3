// The tables of one observer/controller design, as data: a plain aggregate that gaingen emits as one
// constexpr instance per arithmetic (and hostsim builds at run time from the same gaingen design), read by
// the step through one code path.
//
// The model the tables describe (z: the observer state, N = NX plant states + ND disturbance states,
// NU commands, NY measurements):
//   z_{k+1} = Phi z_k + Gamma u_k,   y_k = C z_k,   Phi = [[A_d, G_d], [0, I]], Gamma = [B_d; 0]
// stored in delta form (Middleton & Goodwin, IEEE TAC 31(11), 1986) as Phi - I, because at fast sampling
// Phi = I + A T + ... and the information is in Phi - I, which shift-form fixed-point coefficients
// would round away.
//
// Only the parts the step reads are stored: the plant rows of Phi - I, [A_d - I, G_d] (NX x N), the
// plant rows of Gamma, B_d (NX x NU), and the plant columns of C, C_x (NY x NX, C = [C_x 0]). The rest is
// fixed by the model: the disturbance rows of Phi - I and of Gamma are zero (a constant disturbance that
// no command moves) and C's disturbance columns are zero (the sensors see the plant states only). Storing
// them would cost flash (80 B per arithmetic for the 4 + 2 state paper loop) and let a table contradict
// the model; with this layout the structure holds by construction. gaingen and hostsim check it on the
// full matrices before they drop those parts (srpctl/gaingen/table_layout.hpp).
//
// C and K are stored negated, -C_x and -K, so that every sum of the step adds its products:
// e = y + (-C_x) zbar, u = (-K) z. A 32-bit core multiply-accumulates into 64 bits (SMLAL) but has no
// 64-bit multiply-subtract, so a subtracted product costs a second int64 sum and a 64-bit subtraction
// (fixed_point.hpp, QHeadroomAccumulator's neg): 11 instructions of the q31 step on Cortex-M4. The bits are those of y
// - C zbar and -K z in every arithmetic: negation is exact (gaingen's raws are within +-(2^31 - 1)), IEEE a - b is a +
// (-b), and an int64 sum is exact. Fixed point: every signal is normalised by gaingen (z_s = S^-1 z with S the declared
// ranges), so the Q formats of the signals and of each coefficient matrix are gaingen's choice, given by Formats.
// `measurement_scale` and `command_unit` convert at the boundary, both as multiplications.
#pragma once

#include <cstddef>
#include <cstdint>

#include "srpctl/firmware/linalg.hpp"

namespace srpctl::fw {

/// The scalar types of one arithmetic: signals and coefficient matrices. IEEE: all one type.
template <typename T>
struct IeeeFormats {
  using State = T;
  using Measurement = T;
  using Command = T;
  using PhiMinusI = T;
  using Gamma = T;
  using C = T;
  using L = T;
  using K = T;
  using Init = T;
  using NormWeight = T;
};

/// Gains of a current-form observer with state feedback:
///   predict   zbar_k = z_{k-1} + (Phi - I) z_{k-1} + Gamma u_{k-1}   (plant rows; disturbance rows: zbar = z)
///   correct   z_k    = zbar_k + L (y_k + (-C) zbar_k)                (-C zbar = -C_x times zbar's plant rows)
///   control   u_k    = lim(sat((-K) z_k))   (K's disturbance columns cancel the estimated SRP)
///             sat: per axis into [u_min, u_max]; lim: when norm_limited and ||W u|| > max_norm,
///             u <- u * max_norm / ||W u||, W = diag(norm_weight) (controller.hpp states the rounding)
///   start     z_0    = Init y_0 (the first valid measurement)
template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
struct Gains {
  static constexpr std::size_t N = NX + ND;
  using Fmt = Formats;
  static constexpr std::size_t kPlantStates = NX;
  static constexpr std::size_t kDisturbanceStates = ND;
  static constexpr std::size_t kStates = N;
  static constexpr std::size_t kInputs = NU;
  static constexpr std::size_t kOutputs = NY;

  Mat<typename Formats::PhiMinusI, NX, N> phi_minus_i;  // [A_d - I, G_d]: the plant rows of Phi - I
  Mat<typename Formats::Gamma, NX, NU> gamma;           // B_d: the plant rows of Gamma
  Mat<typename Formats::C, NY, NX> minus_c;             // -C_x: the plant columns of C, negated
  Mat<typename Formats::L, N, NY> l;
  Mat<typename Formats::K, NU, N> minus_k;  // -K
  Mat<typename Formats::Init, N, NY> init;

  /// Command limits per axis, in stored command units (lo <= hi).
  Vec<typename Formats::Command, NU> u_min;
  Vec<typename Formats::Command, NU> u_max;
  /// Optional limit on the command's norm, after the per-axis limits; false: no limit (the two fields
  /// below are then not read). The norm is ||W u|| = sqrt(sum_j (norm_weight_j u_j)^2) in stored units:
  /// IEEE W = I (commands in SI, max_norm [m/s^2]); q31 W = diag(S_u,j / S_ref), S_ref = max_j S_u,j,
  /// so that ||W u_stored|| = ||u_SI|| / S_ref and max_norm = limit_SI / S_ref (gaingen, quantize.hpp).
  bool norm_limited;
  typename Formats::Command max_norm;
  Vec<typename Formats::NormWeight, NU> norm_weight;
  /// Valid measurement range per axis, stored units; outside it a measurement is rejected.
  Vec<typename Formats::Measurement, NY> y_min;
  Vec<typename Formats::Measurement, NY> y_max;
  /// Innovation gate per axis (|y_i - (C zbar)_i| <= gate_i), stored units.
  Vec<typename Formats::Measurement, NY> innovation_gate;
  /// After this many consecutive rejected measurements the loop reports itself degraded (>= 1).
  std::uint32_t degraded_after;

  /// The boundary, both multiplications: y_stored = y_SI * measurement_scale [stored/SI],
  /// u_SI = u_stored * command_unit [SI/stored]. 1 for IEEE designs; 1/range and range for fixed point.
  Vec<double, NY> measurement_scale;
  Vec<double, NU> command_unit;
};

/// Every member of Gains in declaration order with its name, of one or more tables at once:
/// f("phi_minus_i", a.phi_minus_i, b.phi_minus_i, ...), and so on. The one list of the members: hosts
/// fill and compare tables through it (srpctl/gaingen/to_gains.hpp), which checks that it names every member.
template <typename F, typename... G>
constexpr void for_each_field(F&& f, G&... g) {
  f("phi_minus_i", g.phi_minus_i...);
  f("gamma", g.gamma...);
  f("minus_c", g.minus_c...);
  f("l", g.l...);
  f("minus_k", g.minus_k...);
  f("init", g.init...);
  f("u_min", g.u_min...);
  f("u_max", g.u_max...);
  f("norm_limited", g.norm_limited...);
  f("max_norm", g.max_norm...);
  f("norm_weight", g.norm_weight...);
  f("y_min", g.y_min...);
  f("y_max", g.y_max...);
  f("innovation_gate", g.innovation_gate...);
  f("degraded_after", g.degraded_after...);
  f("measurement_scale", g.measurement_scale...);
  f("command_unit", g.command_unit...);
}

}  // namespace srpctl::fw
