// Q-format fixed point for the control step: int32 storage, exact accumulation, one rounding.
//
// A value v in format Q<F> (0 <= F <= 32) is stored as the int32 raw = v * 2^F (Q32: |v| < 1/2, for
// coefficients whose products land on the 32-bit word boundary, QHeadroomAccumulator).
//   range       [-2^(31-F), 2^(31-F) - 2^-F]
//   resolution  2^-F (one LSB)
//
// Rounding: every operation that drops bits rounds to nearest, ties toward +infinity:
//   round(x) = floor(x + 1/2)
// (MATLAB Fixed-Point Designer's "Nearest", the rounding of Arm's SMMULR and VQRDMULH). It is the one
// rounding that costs nothing in an int64 sum: the sum starts at the constant 1/2 LSB and the result
// is an arithmetic shift, or, at a result shift of 32, the high word plus the low word's top bit
// (QHeadroomAccumulator); ties away from zero would cost a sign test per sum.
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

  static constexpr std::uint64_t sign_fill(std::int64_t v) { return v < 0 ? ~std::uint64_t{0} : std::uint64_t{0}; }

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

  // floor((*this + 2^(shift-1)) / 2^shift): to nearest, ties toward +infinity, saturated to int32.
  // 0 <= shift <= 63. The biased value stays below 2^127 in magnitude (QAccumulator's capacity).
  constexpr std::int32_t round_shift_saturate(int shift) const {
    std::uint64_t h = hi;
    std::uint64_t l = lo;
    if (shift > 0) {
      const unsigned s = static_cast<unsigned>(shift);
      const std::uint64_t sum = l + (std::uint64_t{1} << (s - 1u));
      if (sum < l) h = h + 1u;
      l = (sum >> s) | (h << (64u - s));
      // arithmetic shift of the high word: the sign bit fills the s vacated bits
      h = (h >> s) | ((h >> 63) != 0 ? ~(~std::uint64_t{0} >> s) : std::uint64_t{0});
    }
    // The value h:l fits int32 iff h is its sign fill and l lies within the int32 range of it.
    constexpr std::uint64_t kMaxPositive = 0x7FFFFFFFu;
    constexpr std::uint64_t kMinNegative = 0xFFFFFFFF80000000u;  // -2^31 in 64 bits
    if ((h >> 63) == 0) {
      if (h != 0u || l > kMaxPositive) return std::numeric_limits<std::int32_t>::max();
      return static_cast<std::int32_t>(l);
    }
    if (h != ~std::uint64_t{0} || l < kMinNegative) return std::numeric_limits<std::int32_t>::min();
    return static_cast<std::int32_t>(-static_cast<std::int64_t>(~l + 1u));  // l - 2^64, in [-2^31, -1]
  }
};

#if defined(__thumb2__)
// sum += a b, exactly modulo 2^64: the SMLAL instruction (ARMv7-M and later Thumb-2 cores) on the two
// 32-bit halves of sum. Not constexpr (an asm statement); QHeadroomAccumulator calls it at run time only.
__attribute__((always_inline)) inline void smlal(std::int64_t& sum, std::int32_t a, std::int32_t b) {
  auto lo = static_cast<std::uint32_t>(static_cast<std::uint64_t>(sum));
  auto hi = static_cast<std::uint32_t>(static_cast<std::uint64_t>(sum) >> 32);
  asm("smlal %0, %1, %2, %3" : "+r"(lo), "+r"(hi) : "r"(a), "r"(b));
  sum = static_cast<std::int64_t>((std::uint64_t{hi} << 32) | lo);  // modular: GCC, every target
}
#endif

#if defined(__thumb2__)
// sat(a + b) to int32: the QADD instruction (ARMv7E-M DSP, ARMv7-A/R, ARMv8 AArch32). Not constexpr.
// Volatile: it sets the Q flag when it saturates, which RangeFlags reads (ordered with its clear and read).
__attribute__((always_inline)) inline std::int32_t qadd(std::int32_t a, std::int32_t b) {
  std::int32_t r;
  asm volatile("qadd %0, %1, %2" : "=r"(r) : "r"(a), "r"(b));
  return r;
}
#endif

#if defined(__thumb2__)
// The Q flag (APSR bit 27): sticky, set by QADD when it saturates, cleared only by writing the APSR.
// Not constexpr (asm statements); RangeFlags uses them at run time only.
__attribute__((always_inline)) inline void clear_q_flag() {
  asm volatile("msr APSR_nzcvq, %0" ::"r"(0u) : "cc", "memory");
}
__attribute__((always_inline)) inline std::uint32_t q_flag() {
  std::uint32_t apsr;
  asm volatile("mrs %0, APSR" : "=r"(apsr));
  return (apsr >> 27) & 1u;
}
#endif

// Whether an int64 sum of result shift s keeps a value term of shift v (into the sum's scale) out of
// the sum: a word-boundary sum's value term in the result's format (QHeadroomAccumulator).
constexpr bool value_outside_sum(int result_shift, int value_shift) { return result_shift == 32 && value_shift == 32; }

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

/// floor(limit 2^32 / ceil(sqrt(n2))) for limit^2 < n2 < 2^64: the factor of a norm limit in unsigned
/// Q32 (< 2^32; the root r < 2^32 exceeds limit). Out of line and optimised for size (cold): it runs
/// only when a command is limited.
__attribute__((noinline, cold)) inline std::uint32_t norm_ratio_q32(std::uint64_t n2, std::uint32_t limit) {
  return ratio_q32(limit, static_cast<std::uint32_t>(sqrt_ceil(n2)));
}

/// Signed fixed point with F fractional bits in int32 storage. A literal type: usable in constexpr
/// gain tables. Copy is a register move; there is no hidden state.
template <int F>
class Q {
  static_assert(F >= 0 && F <= 32, "Q<F>: F must be in [0, 32] for int32 storage");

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

  /// round(v * 2^F) = floor(v * 2^F + 1/2), ties toward +infinity, saturated to the range; NaN maps to zero.
  /// Callers that must know about NaN or saturation check the input first (see `fits`).
  static constexpr Q from_double(double v) {
    if (v != v) return Q{};
    const double scaled = v * detail::pow2(F);  // exact: scaling by a power of two
    if (scaled >= 2147483647.5) return max();
    if (scaled < -2147483648.5) return min();
    // |scaled| < 2^31 + 1/2, so its floor fits int64 (the truncation, less one below a negative
    // fraction) and the fraction scaled - floor is exact; scaled + 1/2 would not be (0.5 - 2^-54 + 0.5
    // rounds to 1).
    auto r = static_cast<std::int64_t>(scaled);
    if (static_cast<double>(r) > scaled) r = r - 1;
    if (scaled - static_cast<double>(r) >= 0.5) r = r + 1;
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

/// Which classes of sums saturated in one step: one byte per class (the caller's index kClass < 4), set
/// to 1 by the finish of a sum whose exact rounded value lies outside the int32 range of its result
/// (QHeadroomAccumulator's result(RangeFlags&)): that is the definition on every target. Where it is set:
/// in the saturation branch of a sum's finish, off the nominal path, with one byte store of a constant (no
/// load, no or: 4 B of code per sum); on Thumb-2 a word-boundary sum's QADD sets the sticky Q flag
/// instead (no instruction more per sum), which start() clears before a class's sums and q() returns
/// after them (one MRS and one bit-field extract). QADD, the clear and the read are volatile asm
/// statements, which GCC keeps in program order. Elsewhere (and in a constant evaluation) the finish sets
/// the byte itself, start() does nothing and q() is 0. IEEE sums never saturate: they never set a byte.
struct RangeFlags {
  std::uint8_t saturated[4] = {};

  /// What a sum's finish does when it saturates (off the nominal path).
  template <std::size_t kClass>
  __attribute__((always_inline)) constexpr void set() {
    static_assert(kClass < 4, "RangeFlags: four classes");
    saturated[kClass] = 1;
  }
  /// Nonzero when any class saturated: the four bytes as one word (one load; on any byte order: only nonzero).
  __attribute__((always_inline)) std::uint32_t any() const {
    std::uint32_t word;
    __builtin_memcpy(&word, saturated, sizeof word);
    return word;
  }
  /// Before the sums whose saturation sets the Q flag (Thumb-2): clears it.
  __attribute__((always_inline)) static void start() {
#if defined(__thumb2__)
    detail::clear_q_flag();
#endif
  }
  /// After the sums since start(): 1 if the Q flag is set (Thumb-2), else 0.
  __attribute__((always_inline)) static std::uint32_t q() {
#if defined(__thumb2__)
    return detail::q_flag();
#else
    return 0;
#endif
  }
};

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

/// Fast accumulator of a sum of Q-format products and values at F fractional bits, in int64, rounded
/// into Q<FOut> (FOut <= F): what the control step uses (one SMLAL per product on Cortex-M). It gives
/// the same bits as QAccumulator, the exact 128-bit one, under a precondition on the operands that the
/// step's tables guarantee (check_tables, table_checks.hpp; gaingen chooses the coefficient formats so
/// that it holds):
///
///   Headroom: let s = F - FOut be the shift of the result. Every partial sum, in units of 2^-F, stays
///   within |sum| <= 2^63 - 1 - 2^(s-1).
///
/// The step meets it for every representable signal: with every signal raw at its most negative value,
/// |raw| <= 2^31, a sum of one value term v (format FV) and products m_c * x_c (formats FM_c, FX_c) is
/// bounded by 2^31 * (2^(F - FV) + sum_c |m_c raw| 2^(F - FM_c - FX_c)), which the check holds below
/// 2^63 - 1 - 2^(s-1). Each term alone is below that bound too, so shifting a term into the scale (a
/// multiplication by 2^k) never overflows either.
///
/// Word-boundary sums, s = 32 (gaingen chooses coefficient formats so where the coefficients allow it,
/// quantize.hpp): a value term v in the result's format stays out of the int64 sum, which then holds
/// the products only (the headroom bound above without its 2^(F - FV) term), and
///   result = sat(v + p),  p = floor((sum + 2^31) / 2^32) = hi + (lo >> 31)   (hi, lo: the sum's halves)
/// the same bits as rounding v 2^32 + sum once, since v 2^32 has no bits below 2^32; p is within int32
/// by the headroom bound, and v + p is one saturating add (QADD on Arm). No constant, no shift, no
/// saturation test: on a 32-bit core the whole finish is two instructions.
///
/// Rounding to nearest, ties toward +infinity, costs nothing at the end: for s != 32 the sum starts at
/// the rounding constant 2^(s-1), and the result is floor(sum / 2^s), an arithmetic shift. Terms are kept in two sums,
/// pos (the constant, the value terms and the products added) and neg (the products subtracted), so
/// that a subtraction of a product is one SMLAL as well; the result is floor((pos - neg) / 2^s). pos
/// less the constant is a part of the terms, so pos stays within 2^63 - 1; neg is a part of the terms;
/// pos - neg is the whole sum plus the constant, within 2^63 - 1 too. The order of the terms does not
/// matter: every partial sum is exact. Then saturation to int32, exactly as QAccumulator::result. The
/// arithmetic right shift of a negative int32 or int64 is implementation-defined in C++17; GCC, the
/// compiler of every target, defines it as sign-extending.
template <int F, int FOut>
class QHeadroomAccumulator {
  static_assert(F >= 0 && F <= 62, "QHeadroomAccumulator<F>: F must be in [0, 62]");
  static_assert(FOut >= 0 && FOut <= F,
                "QHeadroomAccumulator: the result needs more fractional bits than the sum carries");
  static constexpr int kShift = F - FOut;

 public:
  static constexpr int kFracBits = F;

  constexpr QHeadroomAccumulator() = default;
  /// The sum that starts at v (the first term of the sums of the step; the same as add(v) on an empty sum).
  template <int FV>
  constexpr explicit QHeadroomAccumulator(Q<FV> v)
      : pos_(value_outside<FV>() ? 0 : start(v)), value_(value_outside<FV>() ? v.raw() : 0) {}

  /// True when a value term of format Q<FV> is kept out of the int64 sum (a word-boundary sum, above):
  /// the headroom bound then has no term for it (check_tables in table_checks.hpp, gaingen).
  template <int FV>
  static constexpr bool value_outside() {
    return detail::value_outside_sum(kShift, F - FV);
  }

  template <int FA, int FB>
  constexpr void mac(Q<FA> a, Q<FB> b) {
    static_assert(FA + FB <= F, "QHeadroomAccumulator::mac: the product has more fractional bits than the sum");
    accumulate<F - FA - FB>(pos_, a.raw(), b.raw());
  }
  template <int FA, int FB>
  constexpr void msc(Q<FA> a, Q<FB> b) {
    static_assert(FA + FB <= F, "QHeadroomAccumulator::msc: the product has more fractional bits than the sum");
    accumulate<F - FA - FB>(neg_, a.raw(), b.raw());
  }
  template <int FV>
  constexpr void add(Q<FV> v) {
    static_assert(FV <= F, "QHeadroomAccumulator::add: the addend has more fractional bits than the sum");
    static_assert(!value_outside<FV>(),
                  "QHeadroomAccumulator::add: a word-boundary sum takes its value term at construction");
    pos_ += shifted<FV>(v);
  }

  /// True when the finish saturates with a QADD on this target (a word-boundary sum on Thumb-2): its
  /// saturation is then in the Q flag until RangeFlags::q.
#if defined(__thumb2__)
  static constexpr bool kSetsQFlag = kShift == 32;
#else
  static constexpr bool kSetsQFlag = false;
#endif

  // Inline at every optimisation level (the step's sums too, controller.hpp): at -Os GCC would call
  // the finish and the sums out of line, 4 calls and their frames per step (q31 531 instructions).
  template <typename Out>
  __attribute__((always_inline)) constexpr Out result() const {
    RangeFlags unused;
    return result<Out, 0>(unused);
  }

  /// The same result; when it saturates, class kClass is set in `range` (RangeFlags; on Thumb-2 a
  /// word-boundary sum sets the Q flag instead, kSetsQFlag).
  template <typename Out, std::size_t kClass>
  __attribute__((always_inline)) constexpr Out result(RangeFlags& range) const {
    static_assert(is_q_v<Out> && Out::kFracBits == FOut, "QHeadroomAccumulator::result: Out must be Q<FOut>");
    (void)range;                         // s > 32 never saturates
    const std::int64_t x = pos_ - neg_;  // the sum plus 2^(s-1)
    if constexpr (kShift == 0) {
      if (__builtin_expect(x != std::int64_t{detail::saturate_int64(x)}, 0)) range.set<kClass>();
      return Out::from_raw(detail::saturate_int64(x));
    } else if constexpr (kShift < 32) {
      // On the two 32-bit halves (what a 32-bit core has): x / 2^s fits int32 iff bits 63..31+s of x
      // are equal, i.e. hi >> (s-1) == hi >> 31; the result is then lo >> s | hi << (32 - s).
      // (int32 from a uint32 >= 2^31 is modular in GCC, implementation-defined before C++20.)
      const auto hi = static_cast<std::int32_t>(x >> 32);
      const auto lo = static_cast<std::uint32_t>(static_cast<std::uint64_t>(x));
      // Saturation is the exception: laid out off the straight path (__builtin_expect, GCC and Clang).
      // Its value is INT32_MAX with every bit flipped for a negative sum, one EOR: 4 B per sum where the
      // conditional form takes 12 (the q31 step's flash is at the 2 KiB goal: 34 B less), though GCC then
      // forms the value ahead of the test (10 instructions more of the q31 step at -O3, 284 -> 294).
      if (__builtin_expect((hi >> (kShift - 1)) != (hi >> 31), 0)) {
        range.set<kClass>();
        return Out::from_raw(static_cast<std::int32_t>(0x7FFFFFFFu ^ static_cast<std::uint32_t>(hi >> 31)));
      }
      return Out::from_raw(
          static_cast<std::int32_t>((lo >> kShift) | (static_cast<std::uint32_t>(hi) << (32 - kShift))));
    } else if constexpr (kShift == 32) {
      // floor((x + 2^31) / 2^32) = hi + (1 if lo >= 2^31): within int32 by the headroom bound, so the
      // uint32 sum is the exact value (modular conversion to int32: GCC, every target).
      const auto hi = static_cast<std::uint32_t>(static_cast<std::uint64_t>(x) >> 32);
      const auto lo = static_cast<std::uint32_t>(static_cast<std::uint64_t>(x));
      const auto p = static_cast<std::int32_t>(hi + (lo >> 31));
#if defined(__thumb2__)
      if (!__builtin_is_constant_evaluated()) return Out::from_raw(detail::qadd(value_, p));  // sets Q
#endif
      const std::int64_t v = std::int64_t{value_} + p;
      if (__builtin_expect(v != std::int64_t{detail::saturate_int64(v)}, 0)) range.set<kClass>();
      return Out::from_raw(detail::saturate_int64(v));
    } else {
      // s > 32: floor(x / 2^s) = hi >> (s - 32), always within int32.
      return Out::from_raw(static_cast<std::int32_t>(x >> 32) >> (kShift - 32));
    }
  }

 private:
  // 2^e for 0 <= e <= 62: a left shift of a positive int64 that stays in range, defined.
  static constexpr std::int64_t pow2(int e) { return std::int64_t{1} << e; }
  // The rounding constant the sum starts at (a word-boundary sum rounds in its finish instead).
  static constexpr std::int64_t kHalf = kShift > 0 && kShift != 32 ? pow2(kShift - 1) : 0;

  // sum += a b 2^k. With k = 0 on a Thumb-2 core, one SMLAL by construction (detail::smlal): GCC forms
  // it from the int64 product only while it can still see that both factors are sign-extended int32,
  // which a change of the step's control flow elsewhere can hide (seen: 20 of the 64 products of the
  // q31 step became UMULL + 2 MLA + ADDS/ADC, 561 instructions instead of 383). Same bits either way:
  // SMLAL is the exact 64-bit sum, and the headroom precondition keeps it from wrapping.
  // A word-boundary sum is left to GCC, which starts it with SMULL (no constant to load) and forms
  // SMLAL from the int64 products of its sign-extended factors (checked: bench/firmware counts).
  template <int k>
  __attribute__((always_inline)) static constexpr void accumulate(std::int64_t& sum, std::int32_t a, std::int32_t b) {
#if defined(__thumb2__)
    if constexpr (k == 0 && kShift != 32) {
      if (!__builtin_is_constant_evaluated()) {
        detail::smlal(sum, a, b);
        return;
      }
    }
#endif
    sum += std::int64_t{a} * std::int64_t{b} * pow2(k);
  }

  // v 2^(F - FV) (|v| <= 2^31 and F - FV <= 62 - 0: exact in int64 by the headroom precondition).
  template <int FV>
  static constexpr std::int64_t shifted(Q<FV> v) {
    constexpr int kS = F - FV;
    if constexpr (kS > 0 && kS < 32) {
      // Assembled from its two 32-bit halves, which a 32-bit core forms in two instructions (LSL, ASR):
      // hi = floor(v 2^s / 2^32), lo = v 2^s mod 2^32.
      const auto lo = static_cast<std::uint32_t>(v.raw()) << kS;
      const auto hi = static_cast<std::uint32_t>(v.raw() >> (32 - kS));
      return static_cast<std::int64_t>((std::uint64_t{hi} << 32) | lo);
    } else {
      return std::int64_t{v.raw()} * pow2(kS);
    }
  }
  // The constant and v 2^(F - FV) together: when the value's shift is the result's, the low s bits of
  // v 2^s are zero and the constant 2^(s-1) is or-ed into them, no carry (one ORR on a 32-bit core).
  template <int FV>
  static constexpr std::int64_t start(Q<FV> v) {
    if constexpr (F - FV == kShift) {
      return shifted<FV>(v) | kHalf;
    } else {
      return shifted<FV>(v) + kHalf;
    }
  }

  std::int64_t pos_ = kHalf;  // the rounding constant, the value terms and the products added
  std::int64_t neg_ = 0;      // the products subtracted
  std::int32_t value_ = 0;    // a word-boundary sum's value term (value_outside)
};

/// |raw| > bound for a bound in [0, 2^31 - 1] and every int32 raw, INT32_MIN included (whose magnitude
/// is not an int32): raw lies in [-bound, bound] iff raw + bound, taken modulo 2^32, is at most 2 bound
/// (< 2^32). A sum below zero wraps to at least 2^32 - (2^31 - bound) > 2 bound. One add and one compare
/// on a 32-bit core, where the two signed comparisons of the definition cost a negation and a branch more.
constexpr bool magnitude_exceeds(std::int32_t raw, std::int32_t bound) {
  const auto b = static_cast<std::uint32_t>(bound);
  return static_cast<std::uint32_t>(raw) + b > b + b;
}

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
