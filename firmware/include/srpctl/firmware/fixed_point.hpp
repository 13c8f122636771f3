// Q-format fixed point for the control step: int32 storage, exact accumulation, one rounding.
//
// A value v in format Q<F> (0 <= F <= 31) is stored as the int32 raw = v * 2^F.
//   range       [-2^(31-F), 2^(31-F) - 2^-F]
//   resolution  2^-F (one LSB)
//
// Rounding: every operation that drops bits rounds to nearest, ties away from zero (as std::lround):
//   round(x) = sign(x) * floor(|x| + 1/2).
// Saturation: every result outside the int32 range is clamped to INT32_MIN or INT32_MAX; nothing wraps.
// No operation here can execute a signed integer overflow for any input: products of two int32 are
// exact in int64 (|a*b| <= 2^62), sums are formed in int64 from int32 operands or in the 128-bit
// two's-complement accumulator below with unsigned (defined, modular) arithmetic only.
//
// The error bound every operation promises against exact real arithmetic on the stored values is
// therefore 0.5 LSB of the result format, unless the result saturates.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace srpctl::fw {

template <int F>
class Q;

namespace detail {

// 128-bit two's-complement integer, hi:lo. All arithmetic is unsigned and therefore defined (and
// modular); it is exact while the true sum stays below 2^127 in magnitude, see QAccumulator.
struct Wide {
  std::uint64_t hi = 0;
  std::uint64_t lo = 0;

  static constexpr std::uint64_t sign_fill(std::int64_t v) {
    return v < 0 ? ~std::uint64_t{0} : std::uint64_t{0};
  }

  // *this += v * 2^shift, for 0 <= shift <= 63. Exact (|v| * 2^63 < 2^127).
  constexpr void add_shifted(std::int64_t v, int shift) {
    const std::uint64_t v_lo = static_cast<std::uint64_t>(v);
    const std::uint64_t v_hi = sign_fill(v);
    std::uint64_t t_lo = v_lo;
    std::uint64_t t_hi = v_hi;
    if (shift != 0) {
      const unsigned s = static_cast<unsigned>(shift);
      t_lo = v_lo << s;
      t_hi = (v_hi << s) | (v_lo >> (64u - s));
    }
    const std::uint64_t sum = lo + t_lo;
    const std::uint64_t carry = sum < lo ? 1u : 0u;
    lo = sum;
    hi = hi + t_hi + carry;
  }

  constexpr bool negative() const { return (hi >> 63) != 0; }

  // round(*this / 2^shift) (ties away from zero), saturated to int32. 0 <= shift <= 63.
  constexpr std::int32_t round_shift_saturate(int shift) const {
    const bool neg = negative();
    // Magnitude as an unsigned 128-bit number. |value| <= 2^127, which fits.
    std::uint64_t m_hi = hi;
    std::uint64_t m_lo = lo;
    if (neg) {
      m_hi = ~m_hi;
      m_lo = ~m_lo;
      m_lo = m_lo + 1u;
      if (m_lo == 0u) m_hi = m_hi + 1u;
    }
    if (shift > 0) {
      const unsigned s = static_cast<unsigned>(shift);
      const std::uint64_t half = std::uint64_t{1} << (s - 1u);
      const std::uint64_t sum = m_lo + half;
      if (sum < m_lo) m_hi = m_hi + 1u;
      m_lo = sum;
      m_lo = (m_lo >> s) | (m_hi << (64u - s));
      m_hi = m_hi >> s;
    }
    constexpr std::uint64_t kMaxPositive = 0x7FFFFFFFu;
    constexpr std::uint64_t kMaxNegative = 0x80000000u;
    if (!neg) {
      if (m_hi != 0u || m_lo > kMaxPositive) return std::numeric_limits<std::int32_t>::max();
      return static_cast<std::int32_t>(m_lo);
    }
    if (m_hi != 0u || m_lo >= kMaxNegative) return std::numeric_limits<std::int32_t>::min();
    return static_cast<std::int32_t>(-static_cast<std::int64_t>(m_lo));
  }
};

constexpr std::int32_t saturate_int64(std::int64_t v) {
  if (v > std::numeric_limits<std::int32_t>::max()) return std::numeric_limits<std::int32_t>::max();
  if (v < std::numeric_limits<std::int32_t>::min()) return std::numeric_limits<std::int32_t>::min();
  return static_cast<std::int32_t>(v);
}

// 2^e as a double, exactly, for 0 <= e <= 62; no <cmath> needed.
constexpr double pow2(int e) {
  double r = 1.0;
  for (int i = 0; i < e; ++i) r *= 2.0;
  return r;
}

}  // namespace detail

/// ceil(sqrt(n)) for any uint64 n, exact (bit-by-bit integer square root: 32 iterations, no division,
/// no floating point). The result is at most 2^32.
constexpr std::uint64_t sqrt_ceil(std::uint64_t n) {
  std::uint64_t rem = n;
  std::uint64_t root = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
  while (bit > rem) bit >>= 2;
  while (bit != 0) {
    if (rem >= root + bit) {
      rem -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return rem != 0 ? root + 1 : root;  // root = floor(sqrt(n)), rem = n - root^2
}

/// floor(n 2^32 / d) for 0 <= n < d: the ratio n/d in unsigned Q32 (< 2^32), exact, by restoring long
/// division, one quotient bit per iteration (32 iterations, no division instruction or library call).
constexpr std::uint32_t ratio_q32(std::uint32_t n, std::uint32_t d) {
  std::uint64_t rem = n;  // < d throughout, so 2 rem < 2^33 fits
  std::uint32_t q = 0;
  for (int i = 0; i < 32; ++i) {
    rem <<= 1;
    q <<= 1;
    if (rem >= d) {
      rem -= d;
      q |= 1u;
    }
  }
  return q;
}

/// Signed fixed point with F fractional bits in int32 storage. A literal type: usable in constexpr
/// gain tables. Copy is a register move; there is no hidden state.
template <int F>
class Q {
  static_assert(F >= 0 && F <= 31, "Q<F>: F must be in [0, 31] for int32 storage");

 public:
  static constexpr int kFracBits = F;
  using Raw = std::int32_t;

  constexpr Q() = default;

  static constexpr Q from_raw(Raw raw) {
    Q q;
    q.raw_ = raw;
    return q;
  }
  static constexpr Q max() { return from_raw(std::numeric_limits<Raw>::max()); }
  static constexpr Q min() { return from_raw(std::numeric_limits<Raw>::min()); }
  static constexpr Q lsb() { return from_raw(1); }

  /// Largest and smallest representable real values.
  static constexpr double max_value() { return static_cast<double>(std::numeric_limits<Raw>::max()) / detail::pow2(F); }
  static constexpr double min_value() { return static_cast<double>(std::numeric_limits<Raw>::min()) / detail::pow2(F); }

  constexpr Raw raw() const { return raw_; }

  /// Exact: every int32 / 2^F is a double.
  constexpr double to_double() const { return static_cast<double>(raw_) / detail::pow2(F); }

  /// round(v * 2^F), ties away from zero, saturated to the range; NaN maps to zero.
  /// Callers that must know about NaN or saturation check the input first (see `fits`).
  static constexpr Q from_double(double v) {
    if (v != v) return Q{};
    const double scaled = v * detail::pow2(F);  // exact: scaling by a power of two
    if (scaled >= 2147483647.5) return max();
    if (scaled < -2147483648.5) return min();
    // |scaled| < 2^31 + 1/2, so the truncation fits int64 and scaled - t is exact.
    const auto t = static_cast<std::int64_t>(scaled);
    const double frac = scaled - static_cast<double>(t);
    std::int64_t r = t;
    if (frac >= 0.5) r = t + 1;
    if (frac <= -0.5) r = t - 1;
    return from_raw(detail::saturate_int64(r));
  }

  /// True if v is finite and rounds into the range without saturation.
  static constexpr bool fits(double v) {
    if (v != v) return false;
    const double scaled = v * detail::pow2(F);
    return scaled < 2147483647.5 && scaled >= -2147483648.5;
  }

  friend constexpr bool operator==(Q a, Q b) { return a.raw_ == b.raw_; }
  friend constexpr bool operator!=(Q a, Q b) { return a.raw_ != b.raw_; }
  friend constexpr bool operator<(Q a, Q b) { return a.raw_ < b.raw_; }
  friend constexpr bool operator<=(Q a, Q b) { return a.raw_ <= b.raw_; }
  friend constexpr bool operator>(Q a, Q b) { return a.raw_ > b.raw_; }
  friend constexpr bool operator>=(Q a, Q b) { return a.raw_ >= b.raw_; }

  /// Saturating sum and difference in the same format. Exact unless saturated.
  friend constexpr Q operator+(Q a, Q b) {
    return from_raw(detail::saturate_int64(std::int64_t{a.raw_} + std::int64_t{b.raw_}));
  }
  friend constexpr Q operator-(Q a, Q b) {
    return from_raw(detail::saturate_int64(std::int64_t{a.raw_} - std::int64_t{b.raw_}));
  }
  /// Saturating negation: -min() is max() (one LSB short of the true value).
  friend constexpr Q operator-(Q a) { return from_raw(detail::saturate_int64(-std::int64_t{a.raw_})); }

 private:
  Raw raw_ = 0;
};

template <typename T>
struct is_q : std::false_type {};
template <int F>
struct is_q<Q<F>> : std::true_type {};
template <typename T>
inline constexpr bool is_q_v = is_q<T>::value;

/// Exact accumulator of a sum of Q-format products and values, kept at F fractional bits
/// (0 <= F <= 62). Every term is added exactly: a product Q<FA> * Q<FB> (FA + FB <= F) and a value
/// Q<FV> (FV <= F) are shifted left into the accumulator's scale, which never loses a bit.
/// `result<Q<FOut>>()` (FOut <= F) rounds the exact sum once (0.5 LSB) and saturates.
/// Capacity: a product term is at most 2^(62 + F - FA - FB) in units of 2^-F and the sum is exact below
/// 2^127, so n terms are always exact when n < 2^(65 - s), s the largest shift F - FA - FB among them
/// (s = 0 for a plain dot product: 2^65 terms; a control step mixes formats a few bits apart).
template <int F>
class QAccumulator {
  static_assert(F >= 0 && F <= 62, "QAccumulator<F>: F must be in [0, 62]");

 public:
  static constexpr int kFracBits = F;

  /// += a * b. Exact.
  template <int FA, int FB>
  constexpr void mac(Q<FA> a, Q<FB> b) {
    static_assert(FA + FB <= F, "QAccumulator::mac: the product has more fractional bits than the accumulator");
    acc_.add_shifted(std::int64_t{a.raw()} * std::int64_t{b.raw()}, F - FA - FB);
  }
  /// -= a * b. Exact (the negated product of two int32 fits int64).
  template <int FA, int FB>
  constexpr void msc(Q<FA> a, Q<FB> b) {
    static_assert(FA + FB <= F, "QAccumulator::msc: the product has more fractional bits than the accumulator");
    acc_.add_shifted(-(std::int64_t{a.raw()} * std::int64_t{b.raw()}), F - FA - FB);
  }

  /// += v. Exact.
  template <int FV>
  constexpr void add(Q<FV> v) {
    static_assert(FV <= F, "QAccumulator::add: the addend has more fractional bits than the accumulator");
    acc_.add_shifted(v.raw(), F - FV);
  }

  template <typename Out>
  constexpr Out result() const {
    static_assert(is_q_v<Out>, "QAccumulator::result: Out must be a Q format");
    static_assert(Out::kFracBits <= F, "QAccumulator::result: output needs more fractional bits than the sum carries");
    return Out::from_raw(acc_.round_shift_saturate(F - Out::kFracBits));
  }

 private:
  detail::Wide acc_{};
};

/// Fast accumulator of a sum of Q-format products and values at F fractional bits, in int64: what the
/// control step uses (one SMLAL per product on Cortex-M). It gives the same bits as QAccumulator, the
/// exact 128-bit one, under a precondition on the operands that the step's tables guarantee
/// (headroom.hpp checks it; gaingen chooses the coefficient formats so that it holds):
///
///   Headroom: let s = F - FOut be the shift of the result. Every partial sum, in units of 2^-F, stays
///   within |sum| <= 2^63 - 1 - 2^(s-1).
///
/// The step meets it for every representable signal: with every signal raw at its most negative value,
/// |raw| <= 2^31, a sum of one value term v (format FV) and products m_c * x_c (formats FM_c, FX_c) is
/// bounded by 2^31 * (2^(F - FV) + sum_c |m_c raw| 2^(F - FM_c - FX_c)), which the check holds below
/// 2^63 - 1 - 2^(s-1). Each term alone is below that bound too, so shifting a term into the scale (a
/// multiplication by 2^k) never overflows either, and the rounding below adds at most 2^(s-1).
///
/// Terms are kept in three sums, the value terms, pos (products added) and neg (products subtracted),
/// each a part of the terms and so bounded by the same bound, so that a subtraction of a product is one
/// SMLAL as well and the products start their own sum (SMULL) instead of adding to a shifted value; the
/// result is round((values + pos) - neg): values + pos is a part of the terms too, and the difference
/// is the whole sum, both within the bound. The order of the terms does not matter: every partial sum
/// is exact. Rounding: to nearest, ties away from zero, once (0.5 LSB of Out), then saturation to int32,
/// exactly as QAccumulator::result. The arithmetic right shift of a negative int32 or int64 is
/// implementation-defined in C++17; GCC, the compiler of every target, defines it as sign-extending.
template <int F>
class QHeadroomAccumulator {
  static_assert(F >= 0 && F <= 62, "QHeadroomAccumulator<F>: F must be in [0, 62]");

 public:
  static constexpr int kFracBits = F;

  template <int FA, int FB>
  constexpr void mac(Q<FA> a, Q<FB> b) {
    static_assert(FA + FB <= F, "QHeadroomAccumulator::mac: the product has more fractional bits than the sum");
    pos_ += std::int64_t{a.raw()} * std::int64_t{b.raw()} * pow2(F - FA - FB);
  }
  template <int FA, int FB>
  constexpr void msc(Q<FA> a, Q<FB> b) {
    static_assert(FA + FB <= F, "QHeadroomAccumulator::msc: the product has more fractional bits than the sum");
    neg_ += std::int64_t{a.raw()} * std::int64_t{b.raw()} * pow2(F - FA - FB);
  }
  template <int FV>
  constexpr void add(Q<FV> v) {
    static_assert(FV <= F, "QHeadroomAccumulator::add: the addend has more fractional bits than the sum");
    constexpr int kS = F - FV;
    if constexpr (kS > 0 && kS < 32) {
      // v 2^s (|v| <= 2^31, s < 32: always fits int64) assembled from its two 32-bit halves, which a
      // 32-bit core forms in two instructions (LSL, ASR): hi = floor(v 2^s / 2^32), lo = v 2^s mod 2^32.
      const auto lo = static_cast<std::uint32_t>(v.raw()) << kS;
      const auto hi = static_cast<std::uint32_t>(v.raw() >> (32 - kS));
      values_ += static_cast<std::int64_t>((std::uint64_t{hi} << 32) | lo);
    } else {
      values_ += std::int64_t{v.raw()} * pow2(kS);
    }
  }

  template <typename Out>
  constexpr Out result() const {
    static_assert(is_q_v<Out>, "QHeadroomAccumulator::result: Out must be a Q format");
    constexpr int kShift = F - Out::kFracBits;
    static_assert(kShift >= 0, "QHeadroomAccumulator::result: output needs more fractional bits than the sum carries");
    const std::int64_t x = (values_ + pos_) - neg_;
    if constexpr (kShift == 0) {
      return Out::from_raw(detail::saturate_int64(x));
    } else {
      // round half away: floor((x + 2^(s-1)) / 2^s) for x >= 0, floor((x + 2^(s-1) - 1) / 2^s) for x < 0.
      const std::int64_t t = x + (pow2(kShift - 1) - (x < 0 ? 1 : 0));
      if constexpr (kShift < 32) {
        // On the two 32-bit halves (what a 32-bit core has): t / 2^s fits int32 iff bits 63..31+s of t
        // are equal, i.e. hi >> (s-1) == hi >> 31; the result is then lo >> s | hi << (32 - s).
        // (int32 from a uint32 >= 2^31 is modular in GCC, implementation-defined before C++20.)
        const auto hi = static_cast<std::int32_t>(t >> 32);
        const auto lo = static_cast<std::uint32_t>(static_cast<std::uint64_t>(t));
        // Saturation is the exception: laid out off the straight path (__builtin_expect, GCC and Clang).
        if (__builtin_expect((hi >> (kShift - 1)) != (hi >> 31), 0)) return hi < 0 ? Out::min() : Out::max();
        return Out::from_raw(static_cast<std::int32_t>((lo >> kShift) | (static_cast<std::uint32_t>(hi) << (32 - kShift))));
      } else {
        return Out::from_raw(detail::saturate_int64(t >> kShift));
      }
    }
  }

 private:
  // 2^e for 0 <= e <= 62: a left shift of a positive int64 that stays in range, defined.
  static constexpr std::int64_t pow2(int e) { return std::int64_t{1} << e; }
  std::int64_t values_ = 0;  // the value terms (add), apart: the products can then start the sum (SMULL)
  std::int64_t pos_ = 0;
  std::int64_t neg_ = 0;
};

/// Product a*b rounded once into Q<FOut> (0.5 LSB), saturated.
template <typename Out, int FA, int FB>
constexpr Out mul(Q<FA> a, Q<FB> b) {
  QAccumulator<FA + FB> acc;
  acc.mac(a, b);
  return acc.template result<Out>();
}

/// Change of format, rounded (0.5 LSB of the target) when bits are dropped, saturated when the range shrinks.
template <typename Out, int F>
constexpr Out convert(Q<F> v) {
  static_assert(is_q_v<Out>, "convert: Out must be a Q format");
  constexpr int kOut = Out::kFracBits;
  if constexpr (kOut <= F) {
    QAccumulator<F> acc;
    acc.add(v);
    return acc.template result<Out>();
  } else {
    QAccumulator<kOut> acc;
    acc.add(v);  // v * 2^(kOut - F), exact
    return Out::from_raw(acc.template result<Q<kOut>>().raw());
  }
}

}  // namespace srpctl::fw
