// The check of a table before the step (controller.hpp) may run on it, once, at construction (and, for
// every emitted table, in gaingen's static_assert): for Q, the proof from the tables' raw values and
// formats that no int64 sum of the step overflows (fixed_point.hpp, QHeadroomAccumulator's headroom
// precondition) for every representable signal; in every arithmetic, that the limits are usable.
// ObserverController refuses tables that fail it: every step then reports tables_rejected and commands
// zero.
#pragma once

#include <cstddef>
#include <cstdint>

#include "srpctl/firmware/gains.hpp"

namespace srpctl::fw {

namespace detail {

constexpr int max3(int a, int b, int c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); }

// The bound of one int64 sum (QHeadroomAccumulator) with every signal at |raw| = 2^31: accumulates
// sum_terms |m| 2^k (m a raw coefficient, or 1 for a value term; k its shift into the sum's scale)
// and holds it at or below (2^63 - 1 - 2^(s-1)) / 2^31, s the result's shift.
class Headroom {
 public:
  constexpr explicit Headroom(int result_shift)
      : limit_(((~std::uint64_t{0} >> 1) - (result_shift > 0 ? std::uint64_t{1} << (result_shift - 1) : 0u)) >> 31),
        result_shift_(result_shift) {}
  // The sum's value term, shifted into its scale; none in the int64 sum of a word-boundary sum.
  constexpr void add_value(int shift) {
    if (!value_outside_sum(result_shift_, shift)) add(1, shift);
  }
  constexpr void add(std::int64_t raw, int shift) {
    if (raw == 0) return;
    const std::uint64_t m = static_cast<std::uint64_t>(raw < 0 ? -raw : raw);  // <= 2^31
    if (shift > 32) {  // 2^shift alone exceeds the limit (< 2^32)
      fits_ = false;
      return;
    }
    sum_ += m << shift;  // <= 2^63, and sum_ <= limit_ + 2^63 < 2^64 before the check below
    if (sum_ > limit_) fits_ = false;
  }
  constexpr bool ok() const { return fits_; }

 private:
  std::uint64_t limit_;
  int result_shift_;
  std::uint64_t sum_ = 0;
  bool fits_ = true;
};

}  // namespace detail

/// True when the step may run on these tables: for Q, every int64 sum of the step has headroom
/// (fixed_point.hpp, QHeadroomAccumulator) for every representable signal (|raw| <= 2^31); and the
/// limits are usable: the norm limit positive and finite, its weights non-negative and finite, the
/// innovation gates non-negative (not NaN). The structure the step relies on (gains.hpp) needs no
/// check: the tables store only the plant rows of Phi - I and Gamma and the plant columns of C.
/// gaingen static_asserts check_tables on every emitted table.
template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
constexpr bool check_tables(const Gains<Formats, NX, ND, NU, NY>& g) {
  using State = typename Formats::State;
  using Measurement = typename Formats::Measurement;
  using Command = typename Formats::Command;
  if constexpr (is_q_v<State>) {
    using detail::Headroom;
    using detail::max3;
    constexpr std::size_t N = NX + ND;
    using P = typename Formats::PhiMinusI;
    using G = typename Formats::Gamma;
    using CC = typename Formats::C;
    using LL = typename Formats::L;
    using KK = typename Formats::K;
    using I0 = typename Formats::Init;
    constexpr int kS = State::kFracBits, kY = Measurement::kFracBits, kU = Command::kFracBits;
    for (std::size_t r = 0; r < NX; ++r) {  // prediction: z_r + (Phi - I)_r z + Gamma_r u
      constexpr int kF = max3(kS, P::kFracBits + kS, G::kFracBits + kU);
      Headroom h(kF - kS);
      h.add_value(kF - kS);
      for (std::size_t c = 0; c < N; ++c) h.add(g.phi_minus_i[r][c].raw(), kF - P::kFracBits - kS);
      for (std::size_t c = 0; c < NU; ++c) h.add(g.gamma[r][c].raw(), kF - G::kFracBits - kU);
      if (!h.ok()) return false;
    }
    for (std::size_t i = 0; i < NY; ++i) {  // innovation: y_i + (-C)_i zbar
      constexpr int kF = max3(kY, CC::kFracBits + kS, 0);
      Headroom h(kF - kY);
      h.add_value(kF - kY);
      for (std::size_t c = 0; c < NX; ++c) h.add(g.minus_c[i][c].raw(), kF - CC::kFracBits - kS);
      if (!h.ok()) return false;
    }
    for (std::size_t r = 0; r < N; ++r) {  // correction: zbar_r + L_r innovation; start: Init_r y
      constexpr int kF = max3(kS, LL::kFracBits + kY, 0);
      Headroom h(kF - kS);
      h.add_value(kF - kS);
      for (std::size_t i = 0; i < NY; ++i) h.add(g.l[r][i].raw(), kF - LL::kFracBits - kY);
      constexpr int kF0 = max3(kS, I0::kFracBits + kY, 0);
      Headroom h0(kF0 - kS);
      for (std::size_t i = 0; i < NY; ++i) h0.add(g.init[r][i].raw(), kF0 - I0::kFracBits - kY);
      if (!h.ok() || !h0.ok()) return false;
    }
    for (std::size_t j = 0; j < NU; ++j) {  // command: (-K)_j z
      constexpr int kF = max3(kU, KK::kFracBits + kS, 0);
      Headroom h(kF - kU);
      for (std::size_t c = 0; c < N; ++c) h.add(g.minus_k[j][c].raw(), kF - KK::kFracBits - kS);
      if (!h.ok()) return false;
    }
    if (g.norm_limited && g.max_norm.raw() <= 0) return false;
    for (std::size_t i = 0; i < NY; ++i)
      if (g.innovation_gate[i].raw() < 0) return false;
    for (std::size_t j = 0; j < NU && g.norm_limited; ++j)
      if (g.norm_weight[j].raw() < 0) return false;
  } else {
    if (g.norm_limited && !(g.max_norm > Command{0} && g.max_norm <= highest<Command>())) return false;
    for (std::size_t j = 0; j < NU && g.norm_limited; ++j)
      if (!(g.norm_weight[j] >= Command{0} && g.norm_weight[j] <= highest<Command>())) return false;  // no NaN, no inf
    for (std::size_t i = 0; i < NY; ++i)
      if (!(g.innovation_gate[i] >= Measurement{0})) return false;
  }
  return true;
}

}  // namespace srpctl::fw
