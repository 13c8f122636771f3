// The board under the programs (board.hpp, docs/porting.md), on every board: the clock it came up on, and the
// sample timer's overrun count. A step that returns well inside its period must count nothing; a step that
// spins for far longer than its period (2 million loop iterations against 100 us: milliseconds on every board
// and emulator) must count exactly one overrun, and a second one one more. Prints
//   board_check: clock SOURCE HZ Hz, timer overruns N
// (the test requires the board's SOURCE HZ, SRPCTL_BOARD_EXPECT_CLOCK). Exit 0 when the counts are right.
#include <cstdint>

#include "srpctl/platform/board.hpp"
#include "srpctl/platform/console.hpp"

namespace {

namespace sp = srpctl::platform;

int g_failures = 0;

void expect(bool ok, const char* what) {
  if (ok) return;
  sp::console_print("board_check: FAILED: ");
  sp::console_print(what);
  sp::console_print("\n");
  ++g_failures;
}

void spin() {
  for (volatile std::uint32_t i = 0; i < 2000000u; i = i + 1u) {
  }
}

}  // namespace

int main() {
  const sp::Clock clock = sp::board_init();
  // On time: a period of 4000 s, clamped to the longest the timer holds (SysTick: 2^24 clocks, 0.1 s and more
  // under QEMU), a step of a few instructions.
  sp::sample_timer_start(4000000000u);
  sp::step_begin();
  expect(!sp::step_end(), "a step of a few instructions overran the longest period");
  expect(sp::board_counters().timer_overruns == 0, "no overrun counted for an on-time step");
  // Late: 100 us, a step of milliseconds.
  sp::sample_timer_start(100u);
  sp::step_begin();
  spin();
  expect(sp::step_end(), "a step of milliseconds did not overrun a 100 us period");
  expect(sp::board_counters().timer_overruns == 1, "one late step, one overrun");
  sp::step_begin();
  spin();
  expect(sp::step_end() && sp::board_counters().timer_overruns == 2, "a second late step, a second overrun");
  sp::console_print("board_check: clock ");
  sp::console_print(sp::name(clock.source));
  sp::console_print(" ");
  sp::console_print_u64(clock.core_hz);
  sp::console_print(" Hz, timer overruns ");
  sp::console_print_u64(sp::board_counters().timer_overruns);
  sp::console_print("\n");
  return g_failures == 0 ? 0 : 1;
}
