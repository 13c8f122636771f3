// The board under a flight program (docs/porting.md): its clocks, a monotonic tick clock, the sample timer over it and
// the counters of what the board survived. Each board (firmware/boards/<board>/) implements board_init(),
// clock_ticks() and clock_ticks_per_us(); the rest is board_common.cpp's. The replay and HIL peer programs call
// board_init() first, then step_begin()/step_end() around every control step. Dependency-free; no heap.
#pragma once

#include <cstdint>

namespace srpctl::platform {

/// Where the processor's clock comes from.
enum class ClockSource : std::uint8_t {
  kFixed = 0,     // set by the board or the operating system, not by this program (MPS2, Linux)
  kInternal = 1,  // the internal RC oscillator: the fallback when the crystal or the PLL did not start (HSI)
  kPll = 2,       // the external crystal through the PLL (HSE + PLL), the clock the board is designed for
};

/// "fixed", "internal" or "pll".
const char* name(ClockSource source) noexcept;

struct Clock {
  std::uint32_t core_hz = 0;  // the core clock the program believes it runs at [Hz] (0: unknown, Linux)
  ClockSource source = ClockSource::kFixed;
};

/// What the board counted and survived since board_init(). Each counter is uint32, modulo 2^32.
struct BoardCounters {
  std::uint32_t timer_overruns = 0;  // steps that ended at or after their deadline, the next release (step_end)
  std::uint32_t uart_overruns = 0;   // received bytes lost because the previous one was not read in time (ORE)
  std::uint32_t uart_framing = 0;    // received bytes without a valid stop bit (FE), dropped
  std::uint32_t uart_noise = 0;      // received bytes sampled with noise (NE), dropped
};

/// Brings up the clocks (bounded waits: a clock that does not start leaves the board on its fallback, never
/// hangs), starts the tick clock and returns the clock in use. Called once, before link_open() and the sample timer.
Clock board_init() noexcept;

/// The board's monotonic clock: ticks from an arbitrary origin, clock_ticks_per_us() a microsecond, 64 bits that do
/// not wrap (2^64 ticks are 3480 years at 168 MHz). Running from board_init(). Each board states how often it must
/// be read at least (a hardware counter narrower than 64 bits extended by wraps it polls), and QEMU's model of it.
std::uint64_t clock_ticks() noexcept;

/// The clock's rate [ticks per microsecond], >= 1: the board's timers count a whole number of MHz.
std::uint32_t clock_ticks_per_us() noexcept;

/// `ticks` of the board's clock in nanoseconds, saturated at 2^32 - 1 (4.29 s). 32-bit arithmetic only (no
/// 64-bit division: the LEON3 has no libgcc).
std::uint32_t ticks_to_ns(std::uint64_t ticks) noexcept;

/// Sets the sample period, `period_us` [us] > 0, that step_end() measures a step against.
void sample_timer_start(std::uint32_t period_us) noexcept;

/// Marks the start of a control step released at `release` (board ticks): its deadline is the next release,
/// release + the sample period. step_begin() without a release: the step is released now (lock-step).
void step_begin(std::uint64_t release) noexcept;
void step_begin() noexcept;

/// What step_end() measured.
struct StepTiming {
  std::uint64_t begin = 0, end = 0;  // board ticks
  bool overrun = false;              // the step ended at or after its deadline (counted in timer_overruns)
};

/// Marks the end of the step begun last: an overrun when the deadline passed, counted.
StepTiming step_end() noexcept;

/// The counters so far.
BoardCounters board_counters() noexcept;

namespace detail {
/// The boards' side: the one set of counters their drivers increment (board_common.cpp).
BoardCounters& counters() noexcept;
}  // namespace detail

}  // namespace srpctl::platform
