// MPS2 (AN386 Cortex-M4F, AN500 Cortex-M7): the link is the CMSDK APB UART0 at 0x40004000, polled.
// Registers (Arm DDI0479C, and QEMU's hw/char/cmsdk-apb-uart.c): DATA +0x0, STATE +0x4 (bit 0 TX
// buffer full, bit 1 RX buffer full, bit 3 RX overrun, write 1 to clear), CTRL +0x8 (bit 0 TX enable, bit 1 RX enable),
// BAUDDIV +0x10
// (>= 16, else QEMU refuses to set the line parameters). One byte of buffer each way: QEMU's serial
// back end delivers the next byte only once DATA was read, so nothing is lost while the step runs.
#include "srpctl/platform/link_transport.hpp"

#include <cstdint>

#include "srpctl/platform/board.hpp"

namespace srpctl::platform {
namespace {

constexpr std::uintptr_t kUart0 = 0x40004000u;
constexpr std::uint32_t kTxFull = 1u << 0, kRxFull = 1u << 1, kRxOverrun = 1u << 3;
constexpr std::uint32_t kTxEnable = 1u << 0, kRxEnable = 1u << 1;
constexpr std::uint32_t kPclkHz = 25000000u;  // the MPS2 boards' peripheral clock
constexpr std::uint32_t kBaud = 115200u;

volatile std::uint32_t& reg(std::uintptr_t offset) {
  return *reinterpret_cast<volatile std::uint32_t*>(kUart0 + offset);
}

}  // namespace

void link_open() noexcept {
  reg(0x10) = kPclkHz / kBaud;  // 217
  reg(0x8) = kTxEnable | kRxEnable;
}

long link_read(std::uint8_t* buffer, std::size_t capacity, std::uint64_t until) noexcept {
  while ((reg(0x4) & kRxFull) == 0) {
    if (until != kNoDeadline && clock_ticks() >= until) return 0;
    // Poll the register every ~200 cycles, not back to back: under QEMU each register read is an I/O
    // exit that competes with the thread delivering the bytes (p99 round trip 32 ms against 156-260 ms
    // when spinning, median unchanged at 8 ms; bench/hil).
    for (int i = 0; i < 200; ++i) __asm volatile("nop");
  }
  if ((reg(0x4) & kRxOverrun) != 0) {  // a byte was lost before this one (the board counts it, the link's CRC sees it)
    reg(0x4) = kRxOverrun;
    ++detail::counters().uart_overruns;
  }
  std::size_t n = 0;
  do {
    buffer[n++] = static_cast<std::uint8_t>(reg(0x0) & 0xFFu);
  } while (n < capacity && (reg(0x4) & kRxFull) != 0);
  return static_cast<long>(n);
}

bool link_write(const std::uint8_t* data, std::size_t length) noexcept {
  for (std::size_t i = 0; i < length; ++i) {
    while ((reg(0x4) & kTxFull) != 0) {
    }
    reg(0x0) = data[i];
  }
  return true;
}

}  // namespace srpctl::platform
