// LEON3 board: the clock and the sample timer (board.hpp).
// The clock: the core and the APB run at a fixed rate that the board's oscillator sets, nothing to bring up in
// software: 40 MHz on QEMU's leon3_generic (hw/sparc/leon3.c, CPU_CLK; its boot code sets the GPTIMER prescaler
// to 40 - 1, 1 us ticks, read back here at entry); a GR712RC board runs at up to 100 MHz, a GR740 at 250 MHz:
// kCoreHz is the board's.
// The sample timer: GPTIMER timer 1 (0x80000300; GRLIB IP Core User's Manual, "GPTIMER"): prescaler reload
// +0x04, timer 1 counter +0x10, reload +0x14, control +0x18 with EN bit 0, LD bit 2 (load now), IE bit 3, IP
// bit 4 (underflow pending; cleared by writing 1, as QEMU 7.2 does, measured). The counter counts prescaler
// underflows (1 us) down from the reload, once (RS clear): it reads 0 once the period has elapsed and
// underflows, setting IP, one tick later. IE is needed for IP to be set and raises interrupt 6, which PSR.PIL
// = 15 masks (start.cpp): the timer is polled, as the Arm boards' SysTick. step_begin() loads the period and
// clears IP; step_end() counts an overrun when the counter has reached 0 or IP is set. The counter is the
// proof under QEMU, which computes it from its clock on every read, while IP waits for QEMU's timer thread to
// run (seen late by a few milliseconds on the loaded machine); IP is the proof on silicon after the underflow.
#include "srpctl/platform/board.hpp"

#include <cstdint>

namespace srpctl::platform {
namespace {

constexpr std::uint32_t kCoreHz = 40000000u;
constexpr std::uintptr_t kGptimer = 0x80000300u;
constexpr std::uint32_t kEnable = 1u << 0, kLoad = 1u << 2, kIrqEnable = 1u << 3, kPending = 1u << 4;

volatile std::uint32_t& gptimer(std::uintptr_t offset) {
  return *reinterpret_cast<volatile std::uint32_t*>(kGptimer + offset);
}

}  // namespace

Clock board_init() noexcept { return Clock{kCoreHz, ClockSource::kFixed}; }

void sample_timer_start(std::uint32_t period_us) noexcept {
  gptimer(0x04) = kCoreHz / 1000000u - 1u;  // prescaler: 1 us ticks
  gptimer(0x14) = period_us;                // 0 after period_us ticks (a 32-bit counter holds any period)
  step_begin();
}

void step_begin() noexcept { gptimer(0x18) = kEnable | kLoad | kIrqEnable | kPending; }

bool step_end() noexcept {
  const std::uint32_t control = gptimer(0x18);
  if ((control & kPending) == 0 && gptimer(0x10) != 0u) return false;
  ++detail::counters().timer_overruns;
  return true;
}

}  // namespace srpctl::platform
