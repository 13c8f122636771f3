// The board under a flight program (docs/porting.md): its clocks, a sample timer and the counters of what the
// board survived. Each board (firmware/boards/<board>/) implements these; the replay and HIL peer programs call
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
  std::uint32_t timer_overruns = 0;  // steps during which the sample period elapsed (step_end after the deadline)
  std::uint32_t uart_overruns = 0;   // received bytes lost because the previous one was not read in time (ORE)
  std::uint32_t uart_framing = 0;    // received bytes without a valid stop bit (FE), dropped
  std::uint32_t uart_noise = 0;      // received bytes sampled with noise (NE), dropped
};

/// Brings up the clocks (bounded waits: a clock that does not start leaves the board on its fallback, never
/// hangs) and returns the one in use. Called once, before link_open() and the sample timer.
Clock board_init() noexcept;

/// Starts the sample timer with period `period_us` [us] (> 0; longer periods than the timer holds are clamped
/// to its longest and still counted correctly as overruns of that period).
void sample_timer_start(std::uint32_t period_us) noexcept;

/// Marks the start of a control step: the sample period is counted from here.
void step_begin() noexcept;

/// Marks its end: when the sample period elapsed since step_begin(), counts a timer overrun. True when it did.
bool step_end() noexcept;

/// The counters so far.
BoardCounters board_counters() noexcept;

namespace detail {
/// The boards' side: the one set of counters their drivers increment (board_common.cpp).
BoardCounters& counters() noexcept;
}  // namespace detail

}  // namespace srpctl::platform
