// The norm limit of the command (gains.hpp), the last limit the step (controller.hpp) applies, after
// the per-axis ones: when ||W u|| > max_norm, W = diag(norm_weight), u is scaled by max_norm / ||W u||,
// which keeps its direction. Without overflow in either arithmetic, for every command within the
// per-axis limits: in fixed point the NU squares of up to 2^62 are summed in uint64 (NU <= 3,
// kMaxQInputs), in IEEE the norm is scaled by its largest term before its square root (NU <= 4,
// kMaxIeeeInputs, sqrt_1_to_4). limit_norm states the rounding.
#pragma once

#include <cstddef>
#include <cstdint>

#include "srpctl/firmware/gains.hpp"

namespace srpctl::fw {

/// The most commands the step takes: the norm limit sums NU squares of up to 2^62 in uint64 in fixed
/// point (so 3), and scales through sqrt_1_to_4 in IEEE (so 4). gaingen refuses larger plants up front.
inline constexpr std::size_t kMaxQInputs = 3;
inline constexpr std::size_t kMaxIeeeInputs = 4;

namespace detail {

// sqrt(x) for 1 <= x <= 4 (the norm limit's sum of squares scaled by its largest term, NU <= 4):
// Newton's iteration x_{k+1} = (x_k + x / x_k) / 2 from (1 + x) / 2 >= sqrt(x), whose relative error
// e_{k+1} = e_k^2 / (2 (1 + e_k)) falls from < 0.13 below 2^-53 in five steps. Only IEEE +, / are
// used: identical bits on every target, no library call (a libm sqrt may set errno).
template <typename T>
constexpr T sqrt_1_to_4(T x) {
  T r = (T{1} + x) / T{2};
  for (int k = 0; k < 5; ++k) r = (r + x / r) / T{2};
  return r;
}

// max_norm / ||W u|| for ||W u||^2 > max_norm^2 (limit_norm): out of line and optimised for size
// (cold), off the path of every step within the limit.
template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
__attribute__((noinline, cold)) inline typename Formats::Command ieee_norm_factor(
    const Gains<Formats, NX, ND, NU, NY>& g, const Vec<typename Formats::Command, NU>& u) {
  using Command = typename Formats::Command;
  Command m{0};
  for (std::size_t j = 0; j < NU; ++j) {
    const Command v = g.norm_weight[j] * u[j];
    const Command a = v < Command{0} ? -v : v;
    if (a > m) m = a;
  }
  Command s2{0};
  for (std::size_t j = 0; j < NU; ++j) {
    const Command t = g.norm_weight[j] * u[j] / m;
    s2 = s2 + t * t;
  }
  return g.max_norm / (m * sqrt_1_to_4(s2));
}

}  // namespace detail

/// The norm limit, after the per-axis limits (gains.hpp): when ||W u|| > max_norm, u is scaled by
/// max_norm / ||W u||. Returns true when it scaled.
/// Precondition: g passes check_tables (max_norm > 0).
//   IEEE: n2 = sum (w_j u_j)^2 (each product and sum rounded, index order); when n2 > max_norm^2
//         (or overflows to infinity), ||W u|| = m sqrt(sum (w_j u_j / m)^2), m = max |w_j u_j| > 0, which
//         cannot overflow (the sum is in [1, NU], sqrt_1_to_4), and u_j <- u_j (max_norm / ||W u||): the
//         limited norm is max_norm within a few rounding errors (relative 4 u, tested).
//   Q:    v_j = w_j u_j rounded to the command format (|v_j| <= 2^31), n2 = sum v_j^2 exactly in uint64
//         (NU <= 3: < 3 2^62), compared with max_norm_raw^2 (< 2^62). When larger: r = ceil(sqrt(n2))
//         exactly (integers only; r < 2^32, r > max_norm_raw), f = floor(max_norm_raw 2^32 / r)
//         (ratio_q32, < 2^32), u_j <- sign(u_j) floor(|u_j| f / 2^32): |u_j| f < 2^63 fits uint64 and the
//         result is below |u_j|, so nothing overflows; the direction is kept to 1 LSB per axis; rounding
//         toward zero twice and r >= sqrt(n2) keep ||W u|| at most max_norm plus the 0.5 LSB rounding
//         of each v_j.
//         No square root of a negative number is possible: n2 is unsigned.
template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
inline bool limit_norm(const Gains<Formats, NX, ND, NU, NY>& g, Vec<typename Formats::Command, NU>& u) {
  using Command = typename Formats::Command;
  static_assert(NU <= (is_q_v<Command> ? kMaxQInputs : kMaxIeeeInputs),
                "limit_norm: NU <= kMaxQInputs commands in fixed point, NU <= kMaxIeeeInputs in IEEE");
  if (!g.norm_limited) return false;
  if constexpr (is_q_v<Command>) {
    using Weighted = HeadroomAccumulation<Command, Product<typename Formats::NormWeight, Command>>;
    std::uint64_t n2 = 0;
    for (std::size_t j = 0; j < NU; ++j) {
      Weighted acc;
      acc.mac(g.norm_weight[j], u[j]);
      const std::int64_t v = acc.result().raw();
      n2 += static_cast<std::uint64_t>(v * v);
    }
    const std::int64_t limit = g.max_norm.raw();  // > 0 (check_tables)
    if (n2 <= static_cast<std::uint64_t>(limit * limit)) return false;
    // The factor limit / ceil(sqrt(n2)) in Q32, rounded down (< 2^32, fixed_point.hpp).
    const std::uint64_t factor = norm_ratio_q32(n2, static_cast<std::uint32_t>(limit));
    for (std::size_t j = 0; j < NU; ++j) {
      const std::int32_t raw = u[j].raw();
      const std::uint64_t magnitude =
          raw < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(static_cast<std::int64_t>(raw))
                  : static_cast<std::uint64_t>(raw);                              // <= 2^31
      const auto scaled = static_cast<std::int32_t>((magnitude * factor) >> 32);  // < |raw|
      u[j] = Command::from_raw(raw < 0 ? -scaled : scaled);
    }
    return true;
  } else {
    const Command limit = g.max_norm;
    Command n2{0};
    for (std::size_t j = 0; j < NU; ++j) {
      const Command v = g.norm_weight[j] * u[j];
      n2 = n2 + v * v;
    }
    if (n2 <= limit * limit) return false;
    const Command factor = detail::ieee_norm_factor(g, u);
    for (std::size_t j = 0; j < NU; ++j) u[j] = u[j] * factor;
    return true;
  }
}

}  // namespace srpctl::fw
