// STM32F405 clocks (RM0090 section 6.3.2 "Clock configuration", 7.3 the RCC registers, 3.5.1 the flash wait
// states): from reset the core runs on the 16 MHz internal RC oscillator (HSI). board_init() starts the
// crystal (HSE), the PLL from it to 168 MHz (VCO input HSE / M = 1 MHz, VCO = 336 MHz, SYSCLK = VCO / 2,
// 48 MHz = VCO / 7 for USB), AHB / 1, APB1 / 4 (42 MHz, at most 42), APB2 / 2 (84 MHz, at most 84), 5 flash wait
// states (168 MHz at 2.7-3.6 V, RM0090 table 10) with prefetch and both caches, and switches SYSCLK to the PLL.
// Every wait is bounded: a crystal that does not start, a PLL that does not lock, a flash that does not take
// the wait states or a switch that does not happen leave (or put back) the core on HSI, which always runs,
// and board_init() reports kInternal. QEMU 7.2's netduinoplus2 has no RCC (its registers read as zero,
// writes are ignored): the board always falls back to HSI there, and that is what its test proves.
#include <cstdint>

#include "arm_m_board.hpp"
#include "stm32f405.hpp"

namespace srpctl::platform {
namespace {

using stm32f405::kFlashAcr;
using stm32f405::kPwrCr;
using stm32f405::kRccApb1enr;
using stm32f405::kRccCfgr;
using stm32f405::kRccCr;
using stm32f405::kRccPllcfgr;
using stm32f405::reg;

constexpr std::uint32_t kHsiHz = 16000000u;
// The crystal: 8 MHz here (ST's reference boards); a board with another one sets its frequency here.
constexpr std::uint32_t kHseHz = 8000000u;
constexpr std::uint32_t kPllM = kHseHz / 1000000u, kPllN = 336u, kPllP = 2u, kPllQ = 7u;
constexpr std::uint32_t kPllHz = kHseHz / kPllM * kPllN / kPllP;
static_assert(kPllHz == 168000000u && kHseHz / kPllM == 1000000u, "VCO input 1 MHz, SYSCLK 168 MHz");
static_assert(kPllM >= 2u && kPllM <= 63u && kPllN >= 50u && kPllN <= 432u, "RM0090 7.3.2's PLLM, PLLN ranges");

// RCC_CR bits; RCC_CFGR fields.
constexpr std::uint32_t kHseOn = 1u << 16, kHseRdy = 1u << 17, kPllOn = 1u << 24, kPllRdy = 1u << 25;
constexpr std::uint32_t kSwMask = 3u, kSwHsi = 0u, kSwPll = 2u, kSwsMask = 3u << 2, kSwsPll = 2u << 2;
constexpr std::uint32_t kHpreDiv1 = 0u << 4, kPpre1Div4 = 5u << 10, kPpre2Div2 = 4u << 13;
constexpr std::uint32_t kPllSrcHse = 1u << 22;
constexpr std::uint32_t kPwrEn = 1u << 28, kVosScale1 = 1u << 14;
// FLASH_ACR: LATENCY (bits 2:0), PRFTEN, ICEN, DCEN.
constexpr std::uint32_t kLatency5 = 5u, kLatencyMask = 7u, kPrften = 1u << 8, kIcen = 1u << 9, kDcen = 1u << 10;

// HSE start-up is 2 ms typical (the STM32F405 datasheet's tSU(HSE)); the PLL locks in about 100 us. A poll is a
// few cycles at 16 MHz, so 50000 polls (over 10 ms) is ample on silicon, and a few milliseconds under QEMU.
constexpr std::uint32_t kPolls = 50000u;

// Waits until (reg(address) & mask) == value, at most kPolls reads. True when it happened.
bool wait_for(std::uintptr_t address, std::uint32_t mask, std::uint32_t value) noexcept {
  for (std::uint32_t i = 0; i < kPolls; ++i)
    if ((reg(address) & mask) == value) return true;
  return false;
}

std::uint32_t g_core_hz = kHsiHz;
std::uint32_t g_pclk2_hz = kHsiHz;

// Back to HSI (it is never turned off), the PLL and the crystal stopped: the state after reset.
Clock fall_back() noexcept {
  reg(kRccCfgr) = (reg(kRccCfgr) & ~kSwMask) | kSwHsi;
  (void)wait_for(kRccCfgr, kSwsMask, 0u);
  reg(kRccCfgr) = reg(kRccCfgr) & ~((7u << 4) | (7u << 10) | (7u << 13));  // AHB, APB1, APB2 / 1
  reg(kRccCr) = reg(kRccCr) & ~(kPllOn | kHseOn);
  g_core_hz = kHsiHz;
  g_pclk2_hz = kHsiHz;
  return Clock{kHsiHz, ClockSource::kInternal};
}

}  // namespace

Clock board_init() noexcept {
  arm_m::clock_start();  // on the HSI until the switch: its ticks before it are of 16 MHz
  reg(kRccCr) = reg(kRccCr) | kHseOn;
  if (!wait_for(kRccCr, kHseRdy, kHseRdy)) return fall_back();
  reg(kRccApb1enr) = reg(kRccApb1enr) | kPwrEn;
  reg(kPwrCr) = reg(kPwrCr) | kVosScale1;  // regulator scale 1: needed above 144 MHz
  reg(kRccCfgr) = (reg(kRccCfgr) & ~((15u << 4) | (7u << 10) | (7u << 13))) | kHpreDiv1 | kPpre1Div4 | kPpre2Div2;
  reg(kRccPllcfgr) = kPllM | (kPllN << 6) | (((kPllP / 2u) - 1u) << 16) | kPllSrcHse | (kPllQ << 24);
  reg(kRccCr) = reg(kRccCr) | kPllOn;
  if (!wait_for(kRccCr, kPllRdy, kPllRdy)) return fall_back();
  // The wait states before the faster clock (RM0090 3.5.1: increasing the frequency), read back as it asks.
  reg(kFlashAcr) = kLatency5 | kPrften | kIcen | kDcen;
  if (!wait_for(kFlashAcr, kLatencyMask, kLatency5)) return fall_back();
  reg(kRccCfgr) = (reg(kRccCfgr) & ~kSwMask) | kSwPll;
  if (!wait_for(kRccCfgr, kSwsMask, kSwsPll)) return fall_back();
  g_core_hz = kPllHz;
  g_pclk2_hz = kPllHz / 2u;
  return Clock{kPllHz, ClockSource::kPll};
}

std::uint32_t arm_m::core_hz() noexcept { return g_core_hz; }

std::uint32_t stm32f405::pclk2_hz() noexcept { return g_pclk2_hz; }

}  // namespace srpctl::platform
