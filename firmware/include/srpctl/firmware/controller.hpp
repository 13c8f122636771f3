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
//   4. command u_k = sat(-K z_k), per-axis limits, then the optional norm limit (limit_norm,
//      norm_limit.hpp).
// After Gains::degraded_after consecutive rejections the status says degraded; the first accepted
// measurement clears it. What the step did is its StepStatus, one word (step_status.hpp).
//
// Range: in fixed point every sum saturates into its result's int32 when a signal exceeds the range
// gaingen scaled it for. Such a step reports range_exceeded and counts it by the class of the sum's
// result (StepCounters: estimate_range_steps for the prediction, the correction and the initialisation,
// innovation_range_steps, command_range_steps for -K z before the per-axis limits): a sum saturates when
// the exact rounded value lies outside the int32 range, the same bits on every target (RangeFlags,
// fixed_point.hpp). IEEE sums cannot saturate: for float and double the bit and the counters stay 0.
//
// Every sum of products is one HeadroomAccumulation, rounded once into its result (scalar.hpp), so
// float, double and Q runs are each bit-identical on every target. Structure that holds by
// construction is neither stored nor computed (gains.hpp): the disturbance rows of the prediction are
// copies, the innovation reads the plant states only. For Q the sums are int64 (QHeadroomAccumulator),
// whose no-overflow precondition check_tables (table_checks.hpp) proves from the tables' raw values and
// formats, for every representable signal; tables that fail check_tables (this proof or its checks of the
// limits) are refused at construction: every step then reports tables_rejected and commands zero.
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
#include "srpctl/firmware/norm_limit.hpp"
#include "srpctl/firmware/step_status.hpp"
#include "srpctl/firmware/table_checks.hpp"

namespace srpctl::fw {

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
      : gains_(&gains), mode_(fw::check_tables(gains) ? Mode::kWaiting : Mode::kTablesRejected) {}

  /// fw::check_tables (table_checks.hpp) under the name gaingen's emitted headers static_assert, whose
  /// text is part of the tables' SHA-256 (kTablesSha256): it stays while they name it.
  static constexpr bool check_tables(const GainsType& g) { return fw::check_tables(g); }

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

  /// One step without a measurement, for the reason `why` (not kNone): the estimate propagates, the command
  /// is formed and limited as in step_si, `why` is counted. For the callers that cannot form a measurement
  /// at all (guided_step, guidance.hpp: no reference sample).
  [[nodiscard]] StepStatus step_without_measurement(Rejection why, Vec<double, NU>& u_si) {
    Vec<Command, NU> u{};
    const StepStatus status = step_checked(Vec<Measurement, NY>{}, why, u);
    for (std::size_t j = 0; j < NU; ++j) u_si[j] = to_double(u[j]) * gains_->command_unit[j];
    return status;
  }

  /// Replaces the plant states of the estimate (stored units; the disturbance states and the last command kept):
  /// for guidance that replaces the reference the estimate is a deviation from (guidance.hpp, retargeting).
  void rebase_plant_estimate(const Vec<State, NX>& x) {
    for (std::size_t i = 0; i < NX; ++i) z_[i] = x[i];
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
  /// Continues counting from `c` (counters() of an earlier run, kept across a restart, e.g. in retained
  /// RAM): every later step and reset() counts on from these values, wrapping as StepCounters says. The
  /// estimate, the mode and the degraded state are not touched.
  void resume_counters(const StepCounters& c) { counters_ = c; }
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

  // The classes of the sums' results (RangeFlags indices; StepCounters::*_range_steps).
  static constexpr std::size_t kEstimateRange = 0, kInnovationRange = 1, kCommandRange = 2;
  using PredictSum = HeadroomAccumulation<State, Product<typename Formats::PhiMinusI, State>,
                                          Product<typename Formats::Gamma, Command>>;
  using InnovationSum = HeadroomAccumulation<Measurement, Product<typename Formats::C, State>>;
  using CorrectSum = HeadroomAccumulation<State, Product<typename Formats::L, Measurement>>;
  using InitSum = HeadroomAccumulation<State, Product<typename Formats::Init, Measurement>>;
  using FeedbackSum = HeadroomAccumulation<Command, Product<typename Formats::K, State>>;

  // z <- zbar = z + (Phi - I) z + Gamma u_applied; the disturbance rows are z itself (gains.hpp).
  __attribute__((always_inline)) static void predict(const GainsType& g, Vec<State, N>& z,
                                                     const Vec<Command, NU>& u_applied, RangeFlags& range) {
    using Sum = PredictSum;
    Vec<State, NX> x{};
    SRPCTL_UNROLL for (std::size_t r = 0; r < NX; ++r) {
      Sum acc(z[r]);
      SRPCTL_UNROLL for (std::size_t c = 0; c < N; ++c) acc.mac(g.phi_minus_i[r][c], z[c]);
      SRPCTL_UNROLL for (std::size_t c = 0; c < NU; ++c) acc.mac(g.gamma[r][c], u_applied[c]);
      x[r] = acc.template result<kEstimateRange>(range);
      end_of_row();
    }
    SRPCTL_UNROLL for (std::size_t r = 0; r < NX; ++r) z[r] = x[r];
  }

  // y + (-C) zbar, -C = [-C_x 0]. False when an innovation is beyond the gate.
  __attribute__((always_inline)) static bool innovation(const GainsType& g, const Vec<Measurement, NY>& y,
                                                        const Vec<State, N>& zbar, Vec<Measurement, NY>& e,
                                                        RangeFlags& range) {
    using Sum = InnovationSum;
    bool within = true;
    SRPCTL_UNROLL for (std::size_t i = 0; i < NY; ++i) {
      Sum acc(y[i]);
      SRPCTL_UNROLL for (std::size_t c = 0; c < NX; ++c) acc.mac(g.minus_c[i][c], zbar[c]);
      e[i] = acc.template result<kInnovationRange>(range);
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
                                                     const Vec<Measurement, NY>& e, RangeFlags& range) {
    using Sum = CorrectSum;
    SRPCTL_UNROLL for (std::size_t r = 0; r < N; ++r) {
      Sum acc(z[r]);
      SRPCTL_UNROLL for (std::size_t i = 0; i < NY; ++i) acc.mac(g.l[r][i], e[i]);
      z[r] = acc.template result<kEstimateRange>(range);
      end_of_row();
    }
  }

  // z = Init y. Once per (re)start: out of line and optimised for size (cold), off the step's path.
  // Its saturations go to range_ (the estimate class).
  __attribute__((noinline, cold)) void initialise(const Vec<Measurement, NY>& y) {
    using Sum = InitSum;
    if constexpr (Sum::kSetsQFlag) RangeFlags::start();
    for (std::size_t r = 0; r < N; ++r) {
      Sum acc;
      for (std::size_t i = 0; i < NY; ++i) acc.mac(gains_->init[r][i], y[i]);
      z_[r] = acc.template result<kEstimateRange>(range_);
    }
    if constexpr (Sum::kSetsQFlag) range_.saturated[kEstimateRange] |= static_cast<std::uint8_t>(RangeFlags::q());
  }

  // u = (-K) z.
  __attribute__((always_inline)) static Vec<Command, NU> feedback(const GainsType& g, const Vec<State, N>& z,
                                                                  RangeFlags& range) {
    using Sum = FeedbackSum;
    if constexpr (Sum::kSetsQFlag) RangeFlags::start();
    Vec<Command, NU> u{};
    SRPCTL_UNROLL for (std::size_t j = 0; j < NU; ++j) {
      Sum acc;  // IEEE: -0 + (-K_j0) z_0 + ...: the first term is the product
      SRPCTL_UNROLL for (std::size_t c = 0; c < N; ++c) acc.mac(g.minus_k[j][c], z[c]);
      u[j] = acc.template result<kCommandRange>(range);
    }
    if constexpr (Sum::kSetsQFlag) range.saturated[kCommandRange] |= static_cast<std::uint8_t>(RangeFlags::q());
    return u;
  }

  // A rejected measurement (r != kNone): counted by reason, and the degraded state entered after
  // Gains::degraded_after in a row. Off the nominal path: out of line, optimised for size (cold).
  __attribute__((noinline, cold)) void count_rejection(Rejection r) {
    // clang-format off
    switch (r) {
      case Rejection::kNone: break;
      case Rejection::kFlaggedInvalid: ++counters_.flagged_invalid; break;
      case Rejection::kNotFinite: ++counters_.not_finite; break;
      case Rejection::kOutOfRange: ++counters_.out_of_range; break;
      case Rejection::kInnovationGate: ++counters_.innovation_gate; break;
      case Rejection::kNoReference: ++counters_.no_reference; break;
    }
    // clang-format on
    if (counters_.consecutive_rejections < 0xFFFFFFFFu) ++counters_.consecutive_rejections;
    if (!degraded_ && counters_.consecutive_rejections >= gains_->degraded_after) {
      degraded_ = true;
      ++counters_.degraded_entries;
    }
  }

  // A step whose sums saturated (range_ set, or `estimate_q` the estimate's Q flag): counted by class.
  // Off the nominal path (cold). Returns the status word's range_exceeded bit; clears range_ for the next
  // step.
  __attribute__((noinline, cold)) std::uint32_t count_range(std::uint32_t estimate_q) {
    if ((range_.saturated[kEstimateRange] | estimate_q) != 0) ++counters_.estimate_range_steps;
    if (range_.saturated[kInnovationRange] != 0) ++counters_.innovation_range_steps;
    if (range_.saturated[kCommandRange] != 0) ++counters_.command_range_steps;
    range_ = RangeFlags{};
    return pack_status(Rejection::kNone, 0, false, false, false, false, false, true);
  }

  StepStatus step_checked(const Vec<Measurement, NY>& y, Rejection rejection, Vec<Command, NU>& u) {
    ++counters_.steps;
    if (rejection == Rejection::kNone) rejection = validate(y);
    const GainsType& g = *gains_;
    Vec<State, N> z;  // element by element, so that GCC keeps it in registers (a block copy it does not)
    SRPCTL_UNROLL for (std::size_t r = 0; r < N; ++r) z[r] = z_[r];
    // One test of one byte on the nominal path; the two other modes are the exception.
    bool running = mode_ == Mode::kRunning;
    // The classes of the sums that saturated (RangeFlags, fixed_point.hpp): in the object, so that the
    // finish of a sum sets its class with a byte store off the nominal path, and no register holds them.
    RangeFlags& range = range_;
    // Thumb-2: the word-boundary sums' saturation is the Q flag, cleared before a class's sums and
    // collected after them (RangeFlags); the paper loop's prediction and correction are one class, read
    // at the end of the step.
    if constexpr (PredictSum::kSetsQFlag || InnovationSum::kSetsQFlag || CorrectSum::kSetsQFlag) RangeFlags::start();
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
      predict(g, z, u_applied_, range);
      if constexpr (InnovationSum::kSetsQFlag) {
        range.saturated[kEstimateRange] |= static_cast<std::uint8_t>(RangeFlags::q());
        RangeFlags::start();
      }
      Vec<Measurement, NY> e{};
      if (rejection == Rejection::kNone && !innovation(g, y, z, e, range)) rejection = Rejection::kInnovationGate;
      if constexpr (InnovationSum::kSetsQFlag) {
        range.saturated[kInnovationRange] |= static_cast<std::uint8_t>(RangeFlags::q());
        RangeFlags::start();
      }
      if (rejection == Rejection::kNone) correct(g, z, e, range);
      // The estimate's Q flag is read at the end of the step unless the command's sums set it too.
      if constexpr ((PredictSum::kSetsQFlag || CorrectSum::kSetsQFlag) && FeedbackSum::kSetsQFlag)
        range.saturated[kEstimateRange] |= static_cast<std::uint8_t>(RangeFlags::q());
    }
    if (rejection == Rejection::kNone) {
      ++counters_.measurements_used;
      counters_.consecutive_rejections = 0;
      degraded_ = false;
    } else {
      count_rejection(rejection);
    }

    // Without an estimate there is nothing to feed back: command zero (within the limits).
    Vec<Command, NU> command = running ? feedback(g, z, range) : Vec<Command, NU>{};
    SRPCTL_UNROLL for (std::size_t r = 0; r < N; ++r) z_[r] = z[r];
    const SaturationMask saturated = saturate(command, g.u_min, g.u_max);
    if (saturated != 0) ++counters_.saturated_steps;
    const bool norm_limited = limit_norm(g, command);
    if (norm_limited) ++counters_.norm_limited_steps;
    SRPCTL_UNROLL for (std::size_t j = 0; j < NU; ++j) {
      u_applied_[j] = command[j];
      u[j] = command[j];
    }
    // The status as one word (pack_status, status_from_word): rejection, saturation mask, then the flags;
    // range_exceeded from count_range, off the nominal path (fixed point only: IEEE sums never set it).
    std::uint32_t word = pack_status(rejection, saturated, degraded_, rejection == Rejection::kNone, running,
                                     norm_limited, false, false);
    if constexpr (is_q_v<State>) {
      std::uint32_t estimate_q = 0;
      if constexpr ((PredictSum::kSetsQFlag || CorrectSum::kSetsQFlag) && !FeedbackSum::kSetsQFlag)
        estimate_q = RangeFlags::q();
      if (__builtin_expect((range.any() | estimate_q) != 0, 0)) word |= count_range(estimate_q);
    }
    return status_from_word(word);
  }

  const GainsType* gains_;
  // 0 between steps (count_range clears it). Near the start of the object: a Thumb-2 byte store reaches
  // offsets below 32 in 2 B.
  RangeFlags range_{};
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
