// GRLIB APBUART, polled: the one serial port of QEMU's leon3_generic (0x80000100, hw/char/grlib_apbuart.c),
// UART0 of the GR712RC (0x80000100) and of the GR740 (0xFF900000). Registers (GRLIB IP Core User's Manual,
// Cobham Gaisler, "APBUART"): DATA +0x0, STATUS +0x4, CONTROL +0x8, SCALER +0xC.
//   STATUS: DR bit 0 (a received byte), TS bit 1 (shift register empty), TE bit 2 (transmit FIFO empty),
//           BR bit 3 (break), OV bit 4 (overrun), PE bit 5 (parity error), FE bit 6 (framing error),
//           TF bit 9 (transmit FIFO full); OV, PE, FE and BR stay set until STATUS is written.
//   CONTROL: RE bit 0 (receiver enable), TE bit 1 (transmitter enable).
// QEMU's model (measured here, 7.2): TS and TE always set, TF never (a write is sent at once), the error bits
// never set, and a byte arriving while RE is clear is dropped, so the receiver is enabled before the host
// is asked for input (console.cpp). The scaler (baud rate) is left as the boot loader set it: QEMU has none,
// on silicon GRMON or MKPROM programs it for the board's clock.
#pragma once

#include <cstdint>

namespace srpctl::board::leon3 {

constexpr std::uintptr_t kApbUart = 0x80000100u;
constexpr std::uint32_t kDataReady = 1u << 0, kBreak = 1u << 3, kOverrun = 1u << 4, kParityError = 1u << 5,
                        kFramingError = 1u << 6, kTxFifoFull = 1u << 9;
constexpr std::uint32_t kErrors = kBreak | kOverrun | kParityError | kFramingError;
constexpr std::uint32_t kRxEnable = 1u << 0, kTxEnable = 1u << 1;

inline volatile std::uint32_t& uart_reg(std::uintptr_t offset) {
  return *reinterpret_cast<volatile std::uint32_t*>(kApbUart + offset);
}

/// Receive errors (overrun, parity, framing, break) seen since reset; each clears its bits. The byte that
/// came with one is delivered all the same: the link's CRC-32 rejects the frame (docs/protocol.md), the
/// trace parser the line.
std::uint32_t uart_errors() noexcept;

/// The status register, with any error bits counted and cleared.
std::uint32_t uart_status() noexcept;

inline void uart_enable() noexcept { uart_reg(0x8) = uart_reg(0x8) | kRxEnable | kTxEnable; }

inline void uart_put(std::uint8_t byte) noexcept {
  while ((uart_status() & kTxFifoFull) != 0) {
  }
  uart_reg(0x0) = byte;
}

/// Waits for a received byte. Polls every ~200 cycles: under QEMU each register read is an I/O exit that
/// competes with the thread delivering the bytes (as on the MPS2 boards, firmware/platform/baremetal).
inline std::uint8_t uart_get() noexcept {
  while ((uart_status() & kDataReady) == 0) {
    for (int i = 0; i < 200; ++i) __asm volatile("nop");
  }
  return static_cast<std::uint8_t>(uart_reg(0x0) & 0xFFu);
}

}  // namespace srpctl::board::leon3
