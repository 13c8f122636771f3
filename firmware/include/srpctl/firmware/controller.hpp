// The discrete-time observer/controller step that flies, generic over the arithmetic (Gains' Formats)
// and the dimensions of the generated tables. No heap, no exceptions, no virtual calls, no global state:
// everything lives in the ObserverController object, whose size is known at compile time.
//
// One step, at sample k, given measurement y_k (gains.hpp has the equations):
//   1. validate y_k: its flag, finiteness, the declared range; then (once an estimate exists) the
//      innovation gate on y_k - C zbar_k;
//   2. before the first valid measurement: no estimate, the command is 0 (clamped into the limits);
//      at the first valid one: z = Init y;
//   3. afterwards: predict with the command actually applied last step (after saturation, so
//      saturation never corrupts the estimate), correct with y_k if it was accepted, else propagate
//      without correction and count the rejection;
//   4. command u_k = sat(-K z_k), per-axis limits, then the optional norm limit (limit_norm below).
// After Gains::degraded_after consecutive rejections the status says degraded; the first accepted
// measurement clears it.
//
// Every sum of products is one HeadroomAccumulation, rounded once into its result (scalar.hpp), so
// float, double and Q runs are each bit-identical on every target. Structure that holds by
// construction is neither stored nor computed (gains.hpp): the disturbance rows of the prediction are
// copies, the innovation reads the plant states only. For Q the sums are int64 (QHeadroomAccumulator),
// whose no-overflow precondition check_tables proves from the tables' raw values and formats, for every
// representable signal; tables that fail check_tables (this proof or its checks of the limits) are
// refused at construction: every step then reports tables_rejected and commands zero.
//
// Arithmetic per step, full correction (the lower bound any implementation of these equations pays):
//   multiply-accumulates  NX (N + NU) + NY NX + N NY + NU N   (6-state paper loop: 32 + 8 + 12 + 12 = 64)
//   coefficient loads     the same number (one per coefficient read).
#pragma once

#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "srpctl/firmware/gains.hpp"
#include "srpctl/firmware/linalg.hpp"

namespace srpctl::fw {

/// Why a measurement was not used.
enum class Rejection : std::uint8_t {
  kNone = 0,
  kFlaggedInvalid,  // the sensor said so
  kNotFinite,       // NaN or infinity
  kOutOfRange,      // outside Gains::y_min..y_max (or not representable in the arithmetic)
  kInnovationGate,  // |y - C zbar| beyond Gains::innovation_gate: an outlier
};

/// What one step did. One 32-bit word of bit-fields, so that the step returns it in a register (AAPCS,
/// AAPCS64, RISC-V and x86-64 return a composite of at most 4 bytes in one), not through memory; the fields
/// are in status_word's bit order.
struct StepStatus {
  Rejection rejection : 8;
  SaturationMask saturated : 8;  // command axes limited this step (NU <= 4: ObserverController asserts it)
  bool degraded : 1;             // Gains::degraded_after or more consecutive rejections
  bool measurement_used : 1;     // this step's measurement initialised or corrected it
  bool initialized : 1;          // an estimate exists
  bool norm_limited : 1;         // the command was scaled down to Gains::max_norm this step
  bool tables_rejected : 1;      // the tables fail check_tables: no estimate, command zero

  constexpr StepStatus()
      : rejection(Rejection::kNone),
        saturated(0),
        degraded(false),
        measurement_used(false),
        initialized(false),
        norm_limited(false),
        tables_rejected(false) {}

  /// Everything as designed: estimate corrected by a good measurement, no limit hit.
  constexpr bool nominal() const {
    return initialized && measurement_used && !degraded && saturated == 0 && !norm_limited && !tables_rejected;
  }
};

/// The status as one word, the encoding of the replay traces (docs/trace-format.md) and the HIL link
/// (docs/protocol.md): bits 0-7 rejection, 8-15 saturation mask, 16 degraded, 17 measurement used,
/// 18 initialized, 19 norm limited, 20 tables rejected; the other bits are 0.
constexpr std::uint32_t status_word(const StepStatus& s) {
  return static_cast<std::uint32_t>(s.rejection) | (static_cast<std::uint32_t>(s.saturated & 0xFFu) << 8) |
         (s.degraded ? 1u << 16 : 0u) | (s.measurement_used ? 1u << 17 : 0u) | (s.initialized ? 1u << 18 : 0u) |
         (s.norm_limited ? 1u << 19 : 0u) | (s.tables_rejected ? 1u << 20 : 0u);
}

/// The status of a word in status_word's encoding (bits above 20 must be 0). One register move where
/// the target's bit-field layout is status_word's bit order, as with GCC's little-endian ABIs, which the
/// static_assert below proves for the compiling target (a constant evaluation, so it checks the ABI
/// actually used): the step forms its status as one word with shifts and ors, where field by field
/// assignment of bit-fields costs two instructions per field.
constexpr StepStatus status_from_word(std::uint32_t w) { return __builtin_bit_cast(StepStatus, w); }

namespace detail {
constexpr bool status_layout_is_status_word() {
  for (unsigned b = 0; b <= 20; ++b)
    if (status_word(status_from_word(1u << b)) != 1u << b) return false;
  return status_word(status_from_word(0x1FFFFFu)) == 0x1FFFFFu;
}
}  // namespace detail
static_assert(sizeof(StepStatus) == 4 && detail::status_layout_is_status_word(),
              "StepStatus: the bit-field layout differs from status_word's encoding on this target");

/// Counts since construction (reset() keeps them; it counts itself).
struct StepCounters {
  std::uint32_t steps = 0;
  std::uint32_t measurements_used = 0;
  std::uint32_t flagged_invalid = 0;
  std::uint32_t not_finite = 0;
  std::uint32_t out_of_range = 0;
  std::uint32_t innovation_gate = 0;
  std::uint32_t saturated_steps = 0;
  std::uint32_t norm_limited_steps = 0;
  std::uint32_t degraded_entries = 0;
  std::uint32_t consecutive_rejections = 0;
  std::uint32_t resets = 0;
};

/// The most commands the step takes: the norm limit sums NU squares of up to 2^62 in uint64 in fixed
/// point (so 3), and scales through sqrt_1_to_4 in IEEE (so 4). gaingen refuses larger plants up front.
inline constexpr std::size_t kMaxQInputs = 3;
inline constexpr std::size_t kMaxIeeeInputs = 4;

template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
class ObserverController {
 public:
  using GainsType = Gains<Formats, NX, ND, NU, NY>;
  using State = typename Formats::State;
  using Measurement = typename Formats::Measurement;
  using Command = typename Formats::Command;
  static constexpr std::size_t N = NX + ND;

  static_assert(NU <= (is_q_v<Command> ? kMaxQInputs : kMaxIeeeInputs),
                "ObserverController: the norm limit handles NU <= 3 commands in fixed point (NU squares of up to "
                "2^62 summed in uint64) and NU <= 4 in IEEE (sqrt_1_to_4)");

  /// The gains are referenced, not copied: a constexpr table stays in flash. Tables that fail
  /// check_tables are refused (every step reports tables_rejected).
  explicit constexpr ObserverController(const GainsType& gains)
      : gains_(&gains), mode_(check_tables(gains) ? Mode::kWaiting : Mode::kTablesRejected) {}

  /// True when the step may run on these tables: for Q, every int64 sum of the step has headroom
  /// (fixed_point.hpp, QHeadroomAccumulator) for every representable signal (|raw| <= 2^31); and the
  /// limits are usable: the norm limit positive and finite, its weights non-negative and finite, the
  /// innovation gates non-negative (not NaN). The structure the step relies on (gains.hpp) needs no
  /// check: the tables store only the plant rows of Phi - I and Gamma and the plant columns of C.
  /// gaingen static_asserts check_tables on every emitted table.
  static constexpr bool check_tables(const GainsType& g) {
    if constexpr (is_q_v<State>) {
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
        if (!(g.norm_weight[j] >= Command{0} && g.norm_weight[j] <= highest<Command>()))
          return false;  // no NaN, no inf
      for (std::size_t i = 0; i < NY; ++i)
        if (!(g.innovation_gate[i] >= Measurement{0})) return false;
    }
    return true;
  }

  /// Tables of other dimensions or another arithmetic are a compile error, with this message.
  template <typename OtherFormats, std::size_t ONX, std::size_t OND, std::size_t ONU, std::size_t ONY>
  explicit ObserverController(const Gains<OtherFormats, ONX, OND, ONU, ONY>&)
      : gains_(nullptr), mode_(Mode::kTablesRejected) {
    static_assert(ONX != ONX,
                  "ObserverController: the gain tables' dimensions or arithmetic differ from the controller's");
  }

  /// One step with a measurement in stored units (gains.hpp). `u` receives the command to apply.
  [[nodiscard]] StepStatus step(const Vec<Measurement, NY>& y, bool valid, Vec<Command, NU>& u) {
    return step_checked(y, valid ? Rejection::kNone : Rejection::kFlaggedInvalid, u);
  }

  /// One step with a measurement in SI units [m] and the command returned in SI [m/s^2]: the
  /// boundary conversion (Gains::measurement_scale, command_unit) with NaN, infinity and values the
  /// arithmetic cannot represent rejected before they reach it.
  [[nodiscard]] StepStatus step_si(const Vec<double, NY>& y_si, bool valid, Vec<double, NU>& u_si) {
    Vec<Measurement, NY> y{};
    Rejection pre = valid ? Rejection::kNone : Rejection::kFlaggedInvalid;
    for (std::size_t i = 0; i < NY; ++i) {
      const double v = y_si[i] * gains_->measurement_scale[i];
      if (pre == Rejection::kNone && !(v - v == 0.0)) pre = Rejection::kNotFinite;  // NaN or infinity
      if constexpr (is_q_v<Measurement>) {
        if (pre == Rejection::kNone && !Measurement::fits(v)) pre = Rejection::kOutOfRange;
      } else {  // finite in double but not in the arithmetic (float): out of range, as for Q
        if (pre == Rejection::kNone && !(v <= double(highest<Measurement>()) && v >= -double(highest<Measurement>())))
          pre = Rejection::kOutOfRange;
      }
      y[i] = pre == Rejection::kNone ? from_double<Measurement>(v) : Measurement{};
    }
    Vec<Command, NU> u{};
    const StepStatus status = step_checked(y, pre, u);
    for (std::size_t j = 0; j < NU; ++j) u_si[j] = to_double(u[j]) * gains_->command_unit[j];
    return status;
  }

  /// The norm limit, after the per-axis limits (gains.hpp): when ||W u|| > max_norm, u is scaled by
  // max_norm / ||W u||. Returns true when it scaled.
  /// Precondition: g passes check_tables (max_norm > 0).
  //   IEEE: n2 = sum (w_j u_j)^2 (each product and sum rounded, index order); when n2 > max_norm^2
  //         (or overflows to infinity), ||W u|| = m sqrt(sum (w_j u_j / m)^2), m = max |w_j u_j| > 0, which
  //         cannot overflow (the sum is in [1, NU], sqrt_1_to_4), and u_j <- u_j (max_norm / ||W u||): the limited norm
  //         is max_norm within a few rounding errors (relative 4 u, tested).
  //   Q:    v_j = w_j u_j rounded to the command format (|v_j| <= 2^31), n2 = sum v_j^2 exactly in uint64
  //         (NU <= 3: < 3 2^62), compared with max_norm_raw^2 (< 2^62). When larger: r = ceil(sqrt(n2))
  //         exactly (integers only; r < 2^32, r > max_norm_raw), f = floor(max_norm_raw 2^32 / r)
  //         (ratio_q32, < 2^32), u_j <- sign(u_j) floor(|u_j| f / 2^32): |u_j| f < 2^63 fits uint64 and the
  //         result is below |u_j|, so nothing overflows; the direction is kept to 1 LSB per axis; rounding
  //         toward zero twice and r >= sqrt(n2) keep ||W u|| at most max_norm plus the 0.5 LSB rounding
  //         of each v_j.
  //         No square root of a negative number is possible: n2 is unsigned.
  static bool limit_norm(const GainsType& g, Vec<Command, NU>& u) {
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
      const Command factor = ieee_norm_factor(g, u);
      for (std::size_t j = 0; j < NU; ++j) u[j] = u[j] * factor;
      return true;
    }
  }

  /// Forgets the estimate and the last command; the next valid measurement initialises again.
  void reset() {
    z_ = Vec<State, N>{};
    u_applied_ = Vec<Command, NU>{};
    if (mode_ == Mode::kRunning) mode_ = Mode::kWaiting;
    degraded_ = false;
    counters_.consecutive_rejections = 0;
    ++counters_.resets;
  }

  const Vec<State, N>& estimate() const { return z_; }
  Vec<State, ND> disturbance_estimate() const {
    Vec<State, ND> d{};
    for (std::size_t i = 0; i < ND; ++i) d[i] = z_[NX + i];
    return d;
  }
  const Vec<Command, NU>& applied_command() const { return u_applied_; }
  const StepCounters& counters() const { return counters_; }
  bool initialized() const { return mode_ == Mode::kRunning; }
  bool degraded() const { return degraded_; }

 private:
  Rejection validate(const Vec<Measurement, NY>& y) const {
    for (std::size_t i = 0; i < NY; ++i) {
      if (y[i] >= gains_->y_min[i] && y[i] <= gains_->y_max[i]) continue;  // false for NaN
      if constexpr (is_ieee_v<Measurement>) {
        if (!(y[i] - y[i] == Measurement{0})) return Rejection::kNotFinite;
      }
      return Rejection::kOutOfRange;
    }
    return Rejection::kNone;
  }

  // max_norm / ||W u|| for ||W u||^2 > max_norm^2 (limit_norm): out of line and optimised for size
  // (cold), off the path of every step within the limit.
  __attribute__((noinline, cold)) static Command ieee_norm_factor(const GainsType& g, const Vec<Command, NU>& u) {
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

  // sqrt(x) for 1 <= x <= 4 (the norm limit's sum of squares scaled by its largest term, NU <= 4):
  // Newton's iteration x_{k+1} = (x_k + x / x_k) / 2 from (1 + x) / 2 >= sqrt(x), whose relative error
  // e_{k+1} = e_k^2 / (2 (1 + e_k)) falls from < 0.13 below 2^-53 in five steps. Only IEEE +, / are
  // used: identical bits on every target, no library call (a libm sqrt may set errno).
  template <typename T>
  static constexpr T sqrt_1_to_4(T x) {
    T r = (T{1} + x) / T{2};
    for (int k = 0; k < 5; ++k) r = (r + x / r) / T{2};
    return r;
  }

  static constexpr int max3(int a, int b, int c) { return a > b ? (a > c ? a : c) : (b > c ? b : c); }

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
      if (!detail::value_outside_sum(result_shift_, shift)) add(1, shift);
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

  // The sums below work on the caller's local copy of the state (step_checked): a local whose address
  // never escapes lives in registers across all the sums, where the member z_ would be reloaded after
  // every store the compiler cannot prove does not alias the tables.
  // They are inlined into the step at every optimisation level (at -Os GCC would call them).

  // The end of one row of a fixed-point sum of the prediction or the correction: an empty asm statement
  // that may touch memory, so that the next row's table loads cannot move above it and GCC cannot
  // interleave the rows (its schedule keeps 4 int64 pairs live at once, 8 registers, and spills the
  // state; row by row the q31 step is 28 instructions shorter, while the innovation's and the command's
  // rows take 12 more). It orders memory accesses only: the state, a local whose address never escapes,
  // stays in registers. Fixed point only: IEEE rows gain nothing from it.
  __attribute__((always_inline)) static void end_of_row() {
    if constexpr (is_q_v<State>) asm volatile("" ::: "memory");
  }

  // z <- zbar = z + (Phi - I) z + Gamma u_applied; the disturbance rows are z itself (gains.hpp).
  __attribute__((always_inline)) static void predict(const GainsType& g, Vec<State, N>& z,
                                                     const Vec<Command, NU>& u_applied) {
    using Sum = HeadroomAccumulation<State, Product<typename Formats::PhiMinusI, State>,
                                     Product<typename Formats::Gamma, Command>>;
    Vec<State, NX> x{};
    SRPCTL_UNROLL for (std::size_t r = 0; r < NX; ++r) {
      Sum acc(z[r]);
      SRPCTL_UNROLL for (std::size_t c = 0; c < N; ++c) acc.mac(g.phi_minus_i[r][c], z[c]);
      SRPCTL_UNROLL for (std::size_t c = 0; c < NU; ++c) acc.mac(g.gamma[r][c], u_applied[c]);
      x[r] = acc.result();
      end_of_row();
    }
    SRPCTL_UNROLL for (std::size_t r = 0; r < NX; ++r) z[r] = x[r];
  }

  // y + (-C) zbar, -C = [-C_x 0]. False when an innovation is beyond the gate.
  __attribute__((always_inline)) static bool innovation(const GainsType& g, const Vec<Measurement, NY>& y,
                                                        const Vec<State, N>& zbar, Vec<Measurement, NY>& e) {
    using Sum = HeadroomAccumulation<Measurement, Product<typename Formats::C, State>>;
    bool within = true;
    SRPCTL_UNROLL for (std::size_t i = 0; i < NY; ++i) {
      Sum acc(y[i]);
      SRPCTL_UNROLL for (std::size_t c = 0; c < NX; ++c) acc.mac(g.minus_c[i][c], zbar[c]);
      e[i] = acc.result();
      if (beyond(e[i], g.innovation_gate[i])) within = false;
    }
    return within;
  }

  // |e| > gate (gate >= 0, check_tables): one comparison of |e| for IEEE; for Q one unsigned comparison
  // of the raws (magnitude_exceeds), as |INT32_MIN| is not an int32.
  static constexpr bool beyond(Measurement e, Measurement gate) {
    if constexpr (is_q_v<Measurement>) {
      return magnitude_exceeds(e.raw(), gate.raw());
    } else {
      // GCC's |x| (VABS, FABS, fabs.s/d): exact, no library call
      if constexpr (std::is_same_v<Measurement, float>) {
        return __builtin_fabsf(e) > gate;
      } else {
        return __builtin_fabs(e) > gate;
      }
    }
  }

  // z <- z + L e (z holds zbar).
  __attribute__((always_inline)) static void correct(const GainsType& g, Vec<State, N>& z,
                                                     const Vec<Measurement, NY>& e) {
    using Sum = HeadroomAccumulation<State, Product<typename Formats::L, Measurement>>;
    SRPCTL_UNROLL for (std::size_t r = 0; r < N; ++r) {
      Sum acc(z[r]);
      SRPCTL_UNROLL for (std::size_t i = 0; i < NY; ++i) acc.mac(g.l[r][i], e[i]);
      z[r] = acc.result();
      end_of_row();
    }
  }

  // z = Init y. Once per (re)start: out of line and optimised for size (cold), off the step's path.
  __attribute__((noinline, cold)) void initialise(const Vec<Measurement, NY>& y) {
    using Sum = HeadroomAccumulation<State, Product<typename Formats::Init, Measurement>>;
    for (std::size_t r = 0; r < N; ++r) {
      Sum acc;
      for (std::size_t i = 0; i < NY; ++i) acc.mac(gains_->init[r][i], y[i]);
      z_[r] = acc.result();
    }
  }

  // u = (-K) z.
  __attribute__((always_inline)) static Vec<Command, NU> feedback(const GainsType& g, const Vec<State, N>& z) {
    using Sum = HeadroomAccumulation<Command, Product<typename Formats::K, State>>;
    Vec<Command, NU> u{};
    SRPCTL_UNROLL for (std::size_t j = 0; j < NU; ++j) {
      Sum acc;  // IEEE: -0 + (-K_j0) z_0 + ...: the first term is the product
      SRPCTL_UNROLL for (std::size_t c = 0; c < N; ++c) acc.mac(g.minus_k[j][c], z[c]);
      u[j] = acc.result();
    }
    return u;
  }

  // A rejected measurement (r != kNone): counted by reason, and the degraded state entered after
  // Gains::degraded_after in a row. Off the nominal path: out of line, optimised for size (cold).
  __attribute__((noinline, cold)) void count_rejection(Rejection r) {
    switch (r) {
      case Rejection::kNone:
        break;
      case Rejection::kFlaggedInvalid:
        ++counters_.flagged_invalid;
        break;
      case Rejection::kNotFinite:
        ++counters_.not_finite;
        break;
      case Rejection::kOutOfRange:
        ++counters_.out_of_range;
        break;
      case Rejection::kInnovationGate:
        ++counters_.innovation_gate;
        break;
    }
    if (counters_.consecutive_rejections < 0xFFFFFFFFu) ++counters_.consecutive_rejections;
    if (!degraded_ && counters_.consecutive_rejections >= gains_->degraded_after) {
      degraded_ = true;
      ++counters_.degraded_entries;
    }
  }

  StepStatus step_checked(const Vec<Measurement, NY>& y, Rejection rejection, Vec<Command, NU>& u) {
    ++counters_.steps;
    if (rejection == Rejection::kNone) rejection = validate(y);
    const GainsType& g = *gains_;
    Vec<State, N> z;  // element by element, so that GCC keeps it in registers (a block copy it does not)
    SRPCTL_UNROLL for (std::size_t r = 0; r < N; ++r) z[r] = z_[r];
    // One test of one byte on the nominal path; the two other modes are the exception.
    bool running = mode_ == Mode::kRunning;
    if (__builtin_expect(!running, 0)) {
      if (mode_ == Mode::kTablesRejected) {
        u = Vec<Command, NU>{};
        StepStatus status;
        status.tables_rejected = true;
        return status;
      }
      if (rejection == Rejection::kNone) {
        initialise(y);
        mode_ = Mode::kRunning;
        running = true;
        SRPCTL_UNROLL for (std::size_t r = 0; r < N; ++r) z[r] = z_[r];
      }
    } else {
      predict(g, z, u_applied_);
      Vec<Measurement, NY> e{};
      if (rejection == Rejection::kNone && !innovation(g, y, z, e)) rejection = Rejection::kInnovationGate;
      if (rejection == Rejection::kNone) correct(g, z, e);
    }
    if (rejection == Rejection::kNone) {
      ++counters_.measurements_used;
      counters_.consecutive_rejections = 0;
      degraded_ = false;
    } else {
      count_rejection(rejection);
    }

    // Without an estimate there is nothing to feed back: command zero (within the limits).
    Vec<Command, NU> command = running ? feedback(g, z) : Vec<Command, NU>{};
    SRPCTL_UNROLL for (std::size_t r = 0; r < N; ++r) z_[r] = z[r];
    const SaturationMask saturated = saturate(command, g.u_min, g.u_max);
    if (saturated != 0) ++counters_.saturated_steps;
    const bool norm_limited = limit_norm(g, command);
    if (norm_limited) ++counters_.norm_limited_steps;
    SRPCTL_UNROLL for (std::size_t j = 0; j < NU; ++j) {
      u_applied_[j] = command[j];
      u[j] = command[j];
    }
    // The status as one word (status_from_word): rejection, saturation mask, then the flags.
    return status_from_word(static_cast<std::uint32_t>(rejection) | ((saturated & 0xFFu) << 8) |
                            (degraded_ ? 1u << 16 : 0u) | (rejection == Rejection::kNone ? 1u << 17 : 0u) |
                            (running ? 1u << 18 : 0u) | (norm_limited ? 1u << 19 : 0u));
  }

  const GainsType* gains_;
  Vec<State, N> z_{};
  Vec<Command, NU> u_applied_{};
  StepCounters counters_{};
  bool degraded_ = false;
  // kTablesRejected: the tables fail check_tables (final); kWaiting: no estimate yet (construction,
  // reset()); kRunning: an estimate exists.
  enum class Mode : std::uint8_t { kTablesRejected, kWaiting, kRunning };
  Mode mode_;
};

/// The controller for a table, dimensions and arithmetic taken from the table's type.
template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
constexpr ObserverController<Formats, NX, ND, NU, NY> make_controller(const Gains<Formats, NX, ND, NU, NY>& gains) {
  return ObserverController<Formats, NX, ND, NU, NY>(gains);
}

}  // namespace srpctl::fw
