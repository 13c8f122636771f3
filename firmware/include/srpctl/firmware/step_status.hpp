// What one step of the observer/controller (controller.hpp) reports: why a measurement was not used
// (Rejection), what the step did (StepStatus, one 32-bit word) and the counts since construction
// (StepCounters). The status word's bit layout is defined once here (status_bit, pack_status): the
// encoding of the replay traces (docs/trace-format.md) and the HIL link (docs/protocol.md), the word the
// step forms, and StepStatus of that word on every byte order (status_from_word: one move where the
// compiler proves the bit-field layout to be the word's, field by field elsewhere).
#pragma once

#include <cstddef>
#include <cstdint>

#include "srpctl/firmware/linalg.hpp"

namespace srpctl::fw {

/// Why a measurement was not used.
enum class Rejection : std::uint8_t {
  kNone = 0,
  kFlaggedInvalid,  // the sensor said so
  kNotFinite,       // NaN or infinity
  kOutOfRange,      // outside Gains::y_min..y_max (or not representable in the arithmetic)
  kInnovationGate,  // |y - C zbar| beyond Gains::innovation_gate: an outlier
  kNoReference,     // the onboard reference arc gave no sample (guidance.hpp): nothing to subtract
};

/// The bit positions of the status word: bits 0-7 rejection, 8-15 saturation mask, 16 degraded,
/// 17 measurement used, 18 initialized, 19 norm limited, 20 tables rejected, 21 range exceeded; the other
/// bits are 0.
namespace status_bit {
inline constexpr unsigned kRejection = 0;  // 8 bits: the Rejection
inline constexpr unsigned kSaturated = 8;  // 8 bits: the SaturationMask of the command axes
inline constexpr unsigned kDegraded = 16;
inline constexpr unsigned kMeasurementUsed = 17;
inline constexpr unsigned kInitialized = 18;
inline constexpr unsigned kNormLimited = 19;
inline constexpr unsigned kTablesRejected = 20;
// A sum of the step saturated: a signal left the range it was scaled for (fixed point; never for IEEE).
inline constexpr unsigned kRangeExceeded = 21;  // the highest
}  // namespace status_bit

/// The status word of these fields (status_bit), in shifts and ors only: status_word's encoding, and
/// what the step returns through status_from_word. Inlined before any other pass (always_inline), so that
/// the step's code stays that of the expression written in place (identical at -O3 and -Os on Cortex-M4F).
__attribute__((always_inline)) constexpr std::uint32_t pack_status(Rejection rejection, SaturationMask saturated,
                                                                   bool degraded, bool measurement_used,
                                                                   bool initialized, bool norm_limited,
                                                                   bool tables_rejected, bool range_exceeded) {
  return (static_cast<std::uint32_t>(rejection) << status_bit::kRejection) |
         ((saturated & 0xFFu) << status_bit::kSaturated) | (degraded ? 1u << status_bit::kDegraded : 0u) |
         (measurement_used ? 1u << status_bit::kMeasurementUsed : 0u) |
         (initialized ? 1u << status_bit::kInitialized : 0u) | (norm_limited ? 1u << status_bit::kNormLimited : 0u) |
         (tables_rejected ? 1u << status_bit::kTablesRejected : 0u) |
         (range_exceeded ? 1u << status_bit::kRangeExceeded : 0u);
}

/// What one step did. One 32-bit word of bit-fields, so that the step returns it in a register, not
/// through memory, where the ABI returns a composite of at most 4 bytes in one (AAPCS, AAPCS64, RISC-V,
/// x86-64; 32-bit PowerPC Linux returns every composite through memory, GCC's -maix-struct-return); the
/// fields are declared in
/// status_word's bit order, which is their layout where bit-fields are allocated from the least
/// significant bit (kStatusFromWordIsBitCast).
struct StepStatus {
  Rejection rejection : 8;
  SaturationMask saturated : 8;  // command axes limited this step (NU <= 4: ObserverController asserts it)
  bool degraded : 1;             // Gains::degraded_after or more consecutive rejections
  bool measurement_used : 1;     // this step's measurement initialised or corrected it
  bool initialized : 1;          // an estimate exists
  bool norm_limited : 1;         // the command was scaled down to Gains::max_norm this step
  bool tables_rejected : 1;      // the tables fail check_tables: no estimate, command zero
  bool range_exceeded : 1;       // a sum saturated: a signal beyond its scaled range (StepCounters::*_range_steps)

  constexpr StepStatus()
      : rejection(Rejection::kNone),
        saturated(0),
        degraded(false),
        measurement_used(false),
        initialized(false),
        norm_limited(false),
        tables_rejected(false),
        range_exceeded(false) {}

  /// Everything as designed: estimate corrected by a good measurement, no limit hit.
  constexpr bool nominal() const {
    return initialized && measurement_used && !degraded && saturated == 0 && !norm_limited && !tables_rejected &&
           !range_exceeded;
  }
};

/// The status as one word, the encoding of the replay traces (docs/trace-format.md) and the HIL link
/// (docs/protocol.md): the bit positions of status_bit.
constexpr std::uint32_t status_word(const StepStatus& s) {
  return pack_status(s.rejection, s.saturated, s.degraded, s.measurement_used, s.initialized, s.norm_limited,
                     s.tables_rejected, s.range_exceeded);
}

namespace detail {
/// The status of a word in status_word's encoding, field by field from shifts and masks: correct whatever
/// the bit-field layout (two instructions per field where a bit-field store is a read-modify-write).
constexpr StepStatus status_fields_of_word(std::uint32_t w) {
  StepStatus s;
  s.rejection = static_cast<Rejection>((w >> status_bit::kRejection) & 0xFFu);
  s.saturated = (w >> status_bit::kSaturated) & 0xFFu;
  s.degraded = ((w >> status_bit::kDegraded) & 1u) != 0;
  s.measurement_used = ((w >> status_bit::kMeasurementUsed) & 1u) != 0;
  s.initialized = ((w >> status_bit::kInitialized) & 1u) != 0;
  s.norm_limited = ((w >> status_bit::kNormLimited) & 1u) != 0;
  s.tables_rejected = ((w >> status_bit::kTablesRejected) & 1u) != 0;
  s.range_exceeded = ((w >> status_bit::kRangeExceeded) & 1u) != 0;
  return s;
}

/// True when the compiler proves that StepStatus's bit-field layout is status_word's bit order: the
/// word's bits reinterpreted as StepStatus (bit_cast) give back that word for every single bit 0-21 and
/// for all of them at once. A constant evaluation, so it checks the ABI actually compiled for: true with
/// GCC's little-endian ABIs (bit-fields allocated from the least significant bit: x86-64, AAPCS, AAPCS64,
/// RISC-V), false with its big-endian ones (allocated from the most significant bit: PowerPC, SPARC), where
/// rejection lands in bits 24-31. Clang (to 18 at least) cannot evaluate a bit_cast involving bit-fields in
/// a constant expression: false there, unproved (tests/host/byte_order_test.cpp measures its layout).
constexpr bool status_bit_cast_proved() {
#if defined(__clang__)
  return false;
#else
  for (unsigned b = 0; b <= status_bit::kRangeExceeded; ++b)
    if (status_word(__builtin_bit_cast(StepStatus, 1u << b)) != 1u << b) return false;
  constexpr std::uint32_t kAll = (2u << status_bit::kRangeExceeded) - 1u;  // bits 0-21
  return status_word(__builtin_bit_cast(StepStatus, kAll)) == kAll;
#endif
}
}  // namespace detail

static_assert(sizeof(StepStatus) == 4, "StepStatus: one 32-bit word");
/// Whether status_from_word is one register move (the bit_cast) on this target.
inline constexpr bool kStatusFromWordIsBitCast = detail::status_bit_cast_proved();

/// The status of a word in status_word's encoding (bits above 21 must be 0). One register move where
/// the compiler proves the target's bit-field layout to be status_word's bit order
/// (kStatusFromWordIsBitCast): the step forms its status as one word with shifts and ors, where field by
/// field assignment of bit-fields costs two instructions per field. Elsewhere (big-endian ABIs, Clang)
/// field by field: the same StepStatus on every byte order, by construction.
constexpr StepStatus status_from_word(std::uint32_t w) {
  if constexpr (kStatusFromWordIsBitCast) {
    return __builtin_bit_cast(StepStatus, w);
  } else {
    return detail::status_fields_of_word(w);
  }
}

namespace detail {
/// status_word(status_from_word(w)) == w for every single bit 0-21 and for all of them at once.
constexpr bool status_word_round_trips() {
  for (unsigned b = 0; b <= status_bit::kRangeExceeded; ++b)
    if (status_word(status_from_word(1u << b)) != 1u << b) return false;
  constexpr std::uint32_t kAll = (2u << status_bit::kRangeExceeded) - 1u;  // bits 0-21
  return status_word(status_from_word(kAll)) == kAll;
}
}  // namespace detail
static_assert(detail::status_word_round_trips(), "StepStatus: status_from_word is not status_word's inverse");
#if defined(__GNUC__) && !defined(__clang__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
// GCC's little-endian ABIs allocate bit-fields from the least significant bit: the one-move status there
// (the Cortex-M4F step's instruction count, bench/firmware/count-instructions.sh, depends on it).
static_assert(kStatusFromWordIsBitCast,
              "StepStatus: the bit-field layout differs from status_word's encoding on this little-endian target");
#endif

/// Counts since construction (reset() keeps them; it counts itself).
///
/// At the top of their range every counter but one wraps: each is a uint32 counted modulo 2^32, so after
/// 4294967295 the next event reads 0, and the events between two readings r0, r1 are r1 - r0 in uint32
/// arithmetic (exact while fewer than 2^32 happened in between: 2^32 steps are 13.6 years at 10 Hz, 136 at
/// 1 Hz). Wrapping costs nothing on the step's path, where saturating would cost a comparison per counter,
/// and a saturated count would stop telling rates. The exception, consecutive_rejections, is a run length,
/// not a count of events: it saturates at 4294967295 ("at least that many"), so that a run of rejections
/// never reads as a short one (tests/host/controller_counter_wrap_test.cpp, docs/firmware.md).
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
  // Steps in which a sum of the step saturated (status bit range_exceeded), by the class of its result:
  // the estimate (prediction, correction, initialisation), the innovation, the command before the
  // per-axis limits. Fixed point only: an IEEE sum cannot saturate, these stay 0.
  std::uint32_t estimate_range_steps = 0;
  std::uint32_t innovation_range_steps = 0;
  std::uint32_t command_range_steps = 0;
  // Steps whose measurement was not used because the onboard reference arc gave no sample (guidance.hpp).
  std::uint32_t no_reference = 0;
  // The guidance's retargeting (guidance.hpp): Lambert solved again from the estimate and the arc replaced, or
  // attempted and not possible (the old arc kept).
  std::uint32_t retargets = 0;
  std::uint32_t retarget_failures = 0;
};

/// The counters in their one order, f(counter) for each: StepCounters' declaration order, which is that of
/// the C API's srpctl_step_counters (the same member names: `c` may be either), the replay trace's `n` line
/// and the HIL link's first link::kStepCounterCount.
template <typename Counters, typename F>
constexpr void for_each_counter(Counters& c, F&& f) {
  f(c.steps);
  f(c.measurements_used);
  f(c.flagged_invalid);
  f(c.not_finite);
  f(c.out_of_range);
  f(c.innovation_gate);
  f(c.saturated_steps);
  f(c.norm_limited_steps);
  f(c.degraded_entries);
  f(c.consecutive_rejections);
  f(c.resets);
  f(c.estimate_range_steps);
  f(c.innovation_range_steps);
  f(c.command_range_steps);
  f(c.no_reference);
  f(c.retargets);
  f(c.retarget_failures);
}

/// How many for_each_counter visits.
inline constexpr std::size_t kStepCounterFields = sizeof(StepCounters) / sizeof(std::uint32_t);

/// The counters as another struct of the same members (StepCounters <-> srpctl_step_counters).
template <typename To, typename From>
constexpr To convert_counters(const From& from) {
  std::uint32_t values[kStepCounterFields] = {};
  std::size_t i = 0;
  for_each_counter(from, [&](std::uint32_t v) { values[i++] = v; });
  To to{};
  i = 0;
  for_each_counter(to, [&](std::uint32_t& v) { v = values[i++]; });
  return to;
}

}  // namespace srpctl::fw
