// The tick clock of the Arm M-profile boards (board.hpp clock_ticks): the core's SysTick (Arm DDI0403E B3.3)
// counting the processor clock (CLKSOURCE = 1) down from SYST_RVR = 2^24 - 1, its wraps counted by its exception
// (TICKINT = 1, exception 15, vectors.cpp) into 32 bits: 2^56 ticks, 13.6 years at 168 MHz. An interrupt, not a
// polled COUNTFLAG, because a 24-bit counter wraps every 0.1 s at 168 MHz, less than one frame's write at 9600 baud
// takes: nothing the firmware does can make it miss a wrap. Started first thing by board_init(), before it switches
// the clock, so its rate is the core clock board_init() reported (arm_m_board.hpp); the ticks counted before the
// switch are of the old rate (the origin is arbitrary). A program that never calls board_init() has no interrupt.
//
// A read (clock_ticks) must combine the wraps and SYST_CVR of one instant. With PRIMASK set the exception cannot
// run between the reads; a wrap meanwhile is pending (ICSR.PENDSTSET), and then CVR is read again, after it.
// The exception is taken as the counter reaches 0, so a period runs from that 0: ticks = wraps * 2^24 + (-CVR mod
// 2^24), 0 at the 0 itself and 2^24 - 1 at CVR = 1.
//
// QEMU 7.2 models SysTick from its virtual clock (real time without -icount) at the machine's CPU clock: 25 MHz on
// the MPS2 boards, as the board states; 168 MHz on netduinoplus2, whose missing RCC leaves the STM32F405 board on
// its 16 MHz fall-back (docs/porting.md): there the board's clock runs 10.5 times fast against real time.
#include <cstdint>

#include "arm_m_board.hpp"
#include "srpctl/platform/board.hpp"

namespace srpctl::platform {
namespace {

volatile std::uint32_t& reg(std::uintptr_t address) { return *reinterpret_cast<volatile std::uint32_t*>(address); }
constexpr std::uintptr_t kCsr = 0xE000E010u, kRvr = 0xE000E014u, kCvr = 0xE000E018u, kIcsr = 0xE000ED04u;
constexpr std::uint32_t kEnable = 1u << 0, kTickInt = 1u << 1, kProcessorClock = 1u << 2;
constexpr std::uint32_t kPendStSet = 1u << 26;  // ICSR: the SysTick exception is pending
constexpr std::uint32_t kMask = 0x00FFFFFFu;    // SYST_RVR and SYST_CVR are 24 bits

volatile std::uint32_t g_wraps = 0;  // the exception's count of the counter reaching 0

}  // namespace

void arm_m::clock_start() noexcept {
  reg(kCsr) = 0u;
  reg(kRvr) = kMask;
  reg(kCvr) = 0u;  // any write clears it: the count restarts from SYST_RVR
  g_wraps = 0u;
  reg(kCsr) = kEnable | kTickInt | kProcessorClock;
}

std::uint64_t clock_ticks() noexcept {
  std::uint32_t primask = 0;
  __asm volatile("mrs %0, primask" : "=r"(primask));
  __asm volatile("cpsid i" ::: "memory");
  std::uint32_t wraps = g_wraps;
  std::uint32_t value = reg(kCvr);
  if ((reg(kIcsr) & kPendStSet) != 0) {  // a wrap not yet counted: it happened, read the counter after it
    ++wraps;
    value = reg(kCvr);
  }
  __asm volatile("msr primask, %0" ::"r"(primask) : "memory");
  return (static_cast<std::uint64_t>(wraps) << 24) + ((0u - value) & kMask);
}

std::uint32_t clock_ticks_per_us() noexcept {
  const std::uint32_t per_us = arm_m::core_hz() / 1000000u;
  return per_us == 0u ? 1u : per_us;
}

}  // namespace srpctl::platform

extern "C" void srpctl_systick_handler() noexcept { srpctl::platform::g_wraps = srpctl::platform::g_wraps + 1u; }
