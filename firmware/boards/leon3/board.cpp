// LEON3 board: the clock and the tick clock (board.hpp).
// The clock: the core and the APB run at a fixed rate that the board's oscillator sets, nothing to bring up in
// software: 40 MHz on QEMU's leon3_generic (hw/sparc/leon3.c, CPU_CLK); a GR712RC board runs at up to 100 MHz, a
// GR740 at 250 MHz: kCoreHz is the board's.
// The tick clock: GPTIMER timer 1 (0x80000300; GRLIB IP Core User's Manual, "GPTIMER"): prescaler reload +0x04,
// timer 1 counter +0x10, reload +0x14, control +0x18 with EN bit 0, RS bit 1 (restart from the reload at
// underflow). The prescaler makes 1 us ticks (kCoreHz / 10^6 - 1); the counter counts them down from
// 2^32 - 1 and restarts, free-running, with no interrupt (PSR.PIL = 15 masks them all, start.cpp). clock_ticks()
// extends it to 64 bits by counting the wraps it sees (a reading above the last one), so it must be read at least
// once every 2^32 us, 71 minutes: the peer reads it at every step and while it waits for bytes. The first wrap comes
// 2^20 us (1 s) after board_init(), so that the board's test image proves the extension in a second (tests/target
// board_check). QEMU computes the counter from its virtual clock on every read (real time without -icount).
#include "srpctl/platform/board.hpp"

#include <cstdint>

namespace srpctl::platform {
namespace {

constexpr std::uint32_t kCoreHz = 40000000u;
constexpr std::uintptr_t kGptimer = 0x80000300u;
constexpr std::uint32_t kEnable = 1u << 0, kRestart = 1u << 1;
constexpr std::uint32_t kFirstWrapUs = 1u << 20;

volatile std::uint32_t& gptimer(std::uintptr_t offset) {
  return *reinterpret_cast<volatile std::uint32_t*>(kGptimer + offset);
}

std::uint32_t g_wraps = 0;
std::uint32_t g_last = 0;  // the counter's last reading

}  // namespace

Clock board_init() noexcept {
  gptimer(0x18) = 0u;
  // Prescaler: 1 us ticks. The boot loader sets it so (QEMU's boot code, GRMON, MKPROM); a write re-times every
  // timer of the unit, and QEMU 7.2 then disables one it left running at 0 with a message on the console, which
  // a test image's output would carry: written only when it differs.
  if (gptimer(0x04) != kCoreHz / 1000000u - 1u) gptimer(0x04) = kCoreHz / 1000000u - 1u;
  gptimer(0x14) = 0xFFFFFFFFu;   // the reload at each underflow
  gptimer(0x10) = kFirstWrapUs;  // the first run: a wrap within a second
  g_last = kFirstWrapUs;
  g_wraps = 0u;
  gptimer(0x18) = kEnable | kRestart;
  return Clock{kCoreHz, ClockSource::kFixed};
}

std::uint64_t clock_ticks() noexcept {
  const std::uint32_t counter = gptimer(0x10);
  if (counter > g_last) ++g_wraps;  // it counts down: a larger reading restarted from the reload
  g_last = counter;
  return (static_cast<std::uint64_t>(g_wraps) << 32) + (0xFFFFFFFFu - counter);
}

std::uint32_t clock_ticks_per_us() noexcept { return 1u; }

}  // namespace srpctl::platform
