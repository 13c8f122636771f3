// STM32F405: the link is USART1 (RM0090 section 30), polled, 115200 8N1, on PA9 (TX) and PA10 (RX) in alternate
// function 7. QEMU's netduinoplus2 connects USART1 to its first -serial (hw/arm/stm32f405_soc.c). Registers:
// SR +0x0 (usart_rx.hpp), DR +0x4, BRR +0x8 (USARTDIV = f_PCLK2 / (16 baud), as mantissa << 4 | sixteenths,
// which is f_PCLK2 / baud rounded), CR1 +0xC (UE bit 13, TE bit 3, RE bit 2).
#include "srpctl/platform/link_transport.hpp"

#include <cstdint>

#include "srpctl/platform/board.hpp"
#include "stm32f405.hpp"
#include "usart_rx.hpp"

namespace srpctl::platform {
namespace {

using stm32f405::reg;
constexpr std::uintptr_t kSr = stm32f405::kUsart1 + 0x0u, kDr = stm32f405::kUsart1 + 0x4u;
constexpr std::uintptr_t kBrr = stm32f405::kUsart1 + 0x8u, kCr1 = stm32f405::kUsart1 + 0xCu;
constexpr std::uint32_t kUe = 1u << 13, kTe = 1u << 3, kRe = 1u << 2;
constexpr std::uint32_t kBaud = 115200u;
constexpr std::uint32_t kUsart1En = 1u << 4, kGpioaEn = 1u << 0;

}  // namespace

void link_open() noexcept {
  reg(stm32f405::kRccAhb1enr) = reg(stm32f405::kRccAhb1enr) | kGpioaEn;
  reg(stm32f405::kRccApb2enr) = reg(stm32f405::kRccApb2enr) | kUsart1En;
  // PA9, PA10: MODER 10 (alternate function), AFRH AF7 (USART1).
  reg(stm32f405::kGpioaModer) = (reg(stm32f405::kGpioaModer) & ~(0xFu << 18)) | (0xAu << 18);
  reg(stm32f405::kGpioaAfrh) = (reg(stm32f405::kGpioaAfrh) & ~(0xFFu << 4)) | (0x77u << 4);
  const std::uint32_t pclk2 = stm32f405::pclk2_hz();
  reg(kBrr) = (pclk2 + kBaud / 2u) / kBaud;  // 16 MHz: 139 (0.08% fast); 84 MHz: 729 (0.02%)
  reg(kCr1) = kUe | kTe | kRe;
}

long link_read(std::uint8_t* buffer, std::size_t capacity, std::uint64_t until) noexcept {
  std::size_t n = 0;
  BoardCounters& counters = detail::counters();
  while (n == 0) {
    std::uint32_t sr = reg(kSr);
    // Poll every ~200 cycles, not back to back: under QEMU each register read is an I/O exit that competes with
    // the thread delivering the bytes (as on the MPS2 boards, bench/hil).
    while ((sr & (stm32f405::kSrRxne | stm32f405::kSrOre)) == 0) {
      if (until != kNoDeadline && clock_ticks() >= until) return 0;
      for (int i = 0; i < 200; ++i) __asm volatile("nop");
      sr = reg(kSr);
    }
    do {  // SR then DR: the sequence that clears FE, NF and ORE
      const auto byte = static_cast<std::uint8_t>(reg(kDr) & 0xFFu);
      if (stm32f405::received_byte_is_data(sr, counters)) buffer[n++] = byte;
      sr = reg(kSr);
    } while (n < capacity && (sr & (stm32f405::kSrRxne | stm32f405::kSrOre)) != 0);
  }
  return static_cast<long>(n);
}

bool link_write(const std::uint8_t* data, std::size_t length) noexcept {
  for (std::size_t i = 0; i < length; ++i) {
    while ((reg(kSr) & stm32f405::kSrTxe) == 0) {
    }
    reg(kDr) = data[i];
  }
  return true;
}

}  // namespace srpctl::platform
