// The sample timer of the Arm M-profile boards: the core's SysTick (Arm DDI0403E B3.3), polled, no interrupt.
// step_begin() restarts the count (a write to SYST_CVR clears it and COUNTFLAG); the counter reaches 0 after
// SYST_RVR + 1 clocks, which sets COUNTFLAG (bit 16 of SYST_CSR, cleared by reading it). step_end() reads it:
// set means the sample period elapsed while the step ran, a timer overrun. One step counts at most one.
// The clock is the processor's (CLKSOURCE = 1) at the rate board_init() reported (arm_m_board.hpp).
#include <cstdint>

#include "arm_m_board.hpp"
#include "srpctl/platform/board.hpp"

namespace srpctl::platform {
namespace {

volatile std::uint32_t& syst(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }
constexpr std::uintptr_t kCsr = 0xE000E010u, kRvr = 0xE000E014u, kCvr = 0xE000E018u;
constexpr std::uint32_t kEnable = 1u << 0, kProcessorClock = 1u << 2, kCountFlag = 1u << 16;
constexpr std::uint32_t kMaxReload = 0x00FFFFFFu;  // SYST_RVR is 24 bits

}  // namespace

void sample_timer_start(std::uint32_t period_us) noexcept {
  // Clocks per period, in 64 bits (168 MHz x 4294 s would overflow 32), clamped to the 24-bit reload.
  const std::uint64_t clocks = static_cast<std::uint64_t>(arm_m::core_hz()) * period_us / 1000000u;
  const std::uint64_t reload = clocks < 2u ? 1u : clocks - 1u;
  syst(kCsr) = 0u;
  syst(kRvr) = static_cast<std::uint32_t>(reload > kMaxReload ? kMaxReload : reload);
  syst(kCvr) = 0u;
  syst(kCsr) = kEnable | kProcessorClock;
}

void step_begin() noexcept {
  syst(kCvr) = 0u;
  const std::uint32_t before = syst(kCsr);  // the read clears a COUNTFLAG set before the step
  (void)before;
}

bool step_end() noexcept {
  if ((syst(kCsr) & kCountFlag) == 0) return false;
  ++detail::counters().timer_overruns;
  return true;
}

}  // namespace srpctl::platform
