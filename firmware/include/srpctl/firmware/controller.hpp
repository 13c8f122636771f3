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
//   4. command u_k = sat(-K z_k), per-axis limits.
// After Gains::degraded_after consecutive rejections the status says degraded; the first accepted
// measurement clears it.
//
// Every sum of products is one Accumulation, rounded once into its result (scalar.hpp), so float,
// double and Q runs are each bit-identical on every target.
#pragma once

#include <cstddef>
#include <cstdint>

#include "srpctl/firmware/gains.hpp"
#include "srpctl/firmware/linalg.hpp"

namespace srpctl::fw {

/// Why a measurement was not used.
enum class Rejection : std::uint8_t {
  kNone = 0,
  kFlaggedInvalid,   // the sensor said so
  kNotFinite,        // NaN or infinity
  kOutOfRange,       // outside Gains::y_min..y_max (or not representable in the arithmetic)
  kInnovationGate,   // |y - C zbar| beyond Gains::innovation_gate: an outlier
};

/// What one step did.
struct StepStatus {
  bool initialized = false;       // an estimate exists
  bool measurement_used = false;  // this step's measurement initialised or corrected it
  Rejection rejection = Rejection::kNone;
  bool degraded = false;          // Gains::degraded_after or more consecutive rejections
  SaturationMask saturated = 0;   // command axes limited this step

  /// Everything as designed: estimate corrected by a good measurement, no limit hit.
  constexpr bool nominal() const { return initialized && measurement_used && !degraded && saturated == 0; }
};

/// Counts since construction (reset() keeps them; it counts itself).
struct StepCounters {
  std::uint32_t steps = 0;
  std::uint32_t measurements_used = 0;
  std::uint32_t flagged_invalid = 0;
  std::uint32_t not_finite = 0;
  std::uint32_t out_of_range = 0;
  std::uint32_t innovation_gate = 0;
  std::uint32_t saturated_steps = 0;
  std::uint32_t degraded_entries = 0;
  std::uint32_t consecutive_rejections = 0;
  std::uint32_t resets = 0;
};

template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
class ObserverController {
 public:
  using GainsType = Gains<Formats, NX, ND, NU, NY>;
  using State = typename Formats::State;
  using Measurement = typename Formats::Measurement;
  using Command = typename Formats::Command;
  static constexpr std::size_t N = NX + ND;

  /// The gains are referenced, not copied: a constexpr table stays in flash.
  explicit constexpr ObserverController(const GainsType& gains) : gains_(&gains) {}

  /// Tables of other dimensions or another arithmetic are a compile error, with this message.
  template <typename OtherFormats, std::size_t ONX, std::size_t OND, std::size_t ONU, std::size_t ONY>
  explicit ObserverController(const Gains<OtherFormats, ONX, OND, ONU, ONY>&) : gains_(nullptr) {
    static_assert(ONX != ONX, "ObserverController: the gain tables' dimensions or arithmetic differ from the controller's");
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
      }
      y[i] = pre == Rejection::kNone ? from_double<Measurement>(v) : Measurement{};
    }
    Vec<Command, NU> u{};
    const StepStatus status = step_checked(y, pre, u);
    for (std::size_t j = 0; j < NU; ++j) u_si[j] = to_double(u[j]) * gains_->command_unit[j];
    return status;
  }

  /// Forgets the estimate and the last command; the next valid measurement initialises again.
  void reset() {
    z_ = Vec<State, N>{};
    u_applied_ = Vec<Command, NU>{};
    initialized_ = false;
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
  bool initialized() const { return initialized_; }
  bool degraded() const { return degraded_; }

 private:
  Rejection validate(const Vec<Measurement, NY>& y) const {
    for (std::size_t i = 0; i < NY; ++i) {
      if constexpr (is_ieee_v<Measurement>) {
        if (!(y[i] - y[i] == Measurement{0})) return Rejection::kNotFinite;
      }
      if (y[i] < gains_->y_min[i] || y[i] > gains_->y_max[i]) return Rejection::kOutOfRange;
    }
    return Rejection::kNone;
  }

  Vec<State, N> predict() const {
    Vec<State, N> zbar{};
    for (std::size_t r = 0; r < N; ++r) {
      Accumulation<State, Product<typename Formats::PhiMinusI, State>, Product<typename Formats::Gamma, Command>> acc;
      acc.add(z_[r]);
      for (std::size_t c = 0; c < N; ++c) acc.mac(gains_->phi_minus_i[r][c], z_[c]);
      for (std::size_t c = 0; c < NU; ++c) acc.mac(gains_->gamma[r][c], u_applied_[c]);
      zbar[r] = acc.result();
    }
    return zbar;
  }

  void count(Rejection r) {
    switch (r) {
      case Rejection::kNone: ++counters_.measurements_used; break;
      case Rejection::kFlaggedInvalid: ++counters_.flagged_invalid; break;
      case Rejection::kNotFinite: ++counters_.not_finite; break;
      case Rejection::kOutOfRange: ++counters_.out_of_range; break;
      case Rejection::kInnovationGate: ++counters_.innovation_gate; break;
    }
  }

  StepStatus step_checked(const Vec<Measurement, NY>& y, Rejection rejection, Vec<Command, NU>& u) {
    ++counters_.steps;
    if (rejection == Rejection::kNone) rejection = validate(y);
    if (!initialized_) {
      if (rejection == Rejection::kNone) {
        z_ = mul<State>(gains_->init, y);
        initialized_ = true;
      }
    } else {
      const Vec<State, N> zbar = predict();
      Vec<Measurement, NY> innovation{};
      if (rejection == Rejection::kNone) {
        innovation = mul_sub<Measurement>(y, gains_->c, zbar);
        for (std::size_t i = 0; i < NY; ++i) {
          const Measurement gate = gains_->innovation_gate[i];
          if (innovation[i] > gate || innovation[i] < -gate) rejection = Rejection::kInnovationGate;
        }
      }
      z_ = rejection == Rejection::kNone ? mul_add<State>(zbar, gains_->l, innovation) : zbar;
    }
    count(rejection);
    if (rejection == Rejection::kNone) {
      counters_.consecutive_rejections = 0;
      degraded_ = false;
    } else {
      if (counters_.consecutive_rejections < 0xFFFFFFFFu) ++counters_.consecutive_rejections;
      if (!degraded_ && counters_.consecutive_rejections >= gains_->degraded_after) {
        degraded_ = true;
        ++counters_.degraded_entries;
      }
    }

    // Without an estimate there is nothing to feed back: command zero (within the limits).
    Vec<Command, NU> command = initialized_ ? mul_sub<Command>(Vec<Command, NU>{}, gains_->k, z_) : Vec<Command, NU>{};
    StepStatus status;
    status.saturated = saturate(command, gains_->u_min, gains_->u_max);
    if (status.saturated != 0) ++counters_.saturated_steps;
    u_applied_ = command;
    u = command;
    status.initialized = initialized_;
    status.measurement_used = rejection == Rejection::kNone;
    status.rejection = rejection;
    status.degraded = degraded_;
    return status;
  }

  const GainsType* gains_;
  Vec<State, N> z_{};
  Vec<Command, NU> u_applied_{};
  StepCounters counters_{};
  bool initialized_ = false;
  bool degraded_ = false;
};

/// The controller for a table, dimensions and arithmetic taken from the table's type.
template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
constexpr ObserverController<Formats, NX, ND, NU, NY> make_controller(const Gains<Formats, NX, ND, NU, NY>& gains) {
  return ObserverController<Formats, NX, ND, NU, NY>(gains);
}

}  // namespace srpctl::fw
