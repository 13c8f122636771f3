// The board under the programs (board.hpp, docs/porting.md), on every board: the clock it came up on, its tick
// clock, and the sample timer's overrun count.
// - The tick clock read back to back for 1.2 s of its own time must never go back: a wrap missed, or the counter
//   read on the wrong side of one, goes back by a wrap (2^24 ticks on SysTick). 1.2 s holds a wrap on every board:
//   SysTick's 2^24 ticks are 0.67 s at 25 MHz, 1.05 s at 16 MHz; the LEON3's first comes 2^20 us after
//   board_init(). A jump forward is no proof of a wrap counted twice (the emulator's thread may be descheduled for
//   as long); that would make the clock run fast, which tests/hil's board-clock tests see in the releases' interval.
// - A step that returns well inside its period must count nothing; a step that spins for far longer than its
//   period (2 million loop iterations against 100 us: milliseconds on every board and emulator) must count
//   exactly one overrun, and a second one one more. Prints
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
  const std::uint64_t per_second = std::uint64_t{sp::clock_ticks_per_us()} * 1000000u;
  const std::uint64_t start = sp::clock_ticks();
  std::uint64_t last = start;
  bool monotonic = true;
  while (last - start < per_second + per_second / 5u) {
    const std::uint64_t now = sp::clock_ticks();
    if (now < last) monotonic = false;
    last = now;
  }
  expect(monotonic, "the tick clock went back within 1.2 s: a wrap missed");
  expect(sp::ticks_to_ns(sp::clock_ticks_per_us() * 1000u) == 1000000u, "1000 us of ticks are not 10^6 ns");
  expect(sp::ticks_to_ns(per_second * 5u) == 0xFFFFFFFFu, "5 s of ticks do not saturate at 2^32 - 1 ns");
  // On time: a period of 4000 s, a step of a few instructions.
  sp::sample_timer_start(4000000000u);
  sp::step_begin();
  const sp::StepTiming on_time = sp::step_end();
  expect(!on_time.overrun && on_time.end >= on_time.begin, "a step of a few instructions overran 4000 s");
  expect(sp::board_counters().timer_overruns == 0, "no overrun counted for an on-time step");
  // Late: 100 us, a step of milliseconds.
  sp::sample_timer_start(100u);
  sp::step_begin();
  spin();
  const sp::StepTiming late = sp::step_end();
  expect(late.overrun && late.end - late.begin >= 100u * sp::clock_ticks_per_us(),
         "a step of milliseconds did not overrun a 100 us period");
  expect(sp::board_counters().timer_overruns == 1, "one late step, one overrun");
  sp::step_begin();
  spin();
  expect(sp::step_end().overrun && sp::board_counters().timer_overruns == 2, "a second late step, a second overrun");
  sp::console_print("board_check: clock ");
  sp::console_print(sp::name(clock.source));
  sp::console_print(" ");
  sp::console_print_u64(clock.core_hz);
  sp::console_print(" Hz, timer overruns ");
  sp::console_print_u64(sp::board_counters().timer_overruns);
  sp::console_print("\n");
  return g_failures == 0 ? 0 : 1;
}
