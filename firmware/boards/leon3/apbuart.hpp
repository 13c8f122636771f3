// GRLIB APBUART, polled: the one serial port of QEMU's leon3_generic (0x80000100, hw/char/grlib_apbuart.c), at
// the address of the GR712RC's UART0. Registers (GRLIB IP Core User's Manual, Cobham Gaisler, "APBUART"):
// DATA +0x0, STATUS +0x4, CONTROL +0x8, SCALER +0xC.
//   STATUS: DR bit 0 (a received byte), TS bit 1 (shift register empty), TE bit 2 (transmit FIFO empty),
//           BR bit 3 (break), OV bit 4 (overrun), PE bit 5 (parity error), FE bit 6 (framing error),
//           TF bit 9 (transmit FIFO full); OV, PE, FE and BR stay set until STATUS is written.
//   CONTROL: RE bit 0 (receiver enable), TE bit 1 (transmitter enable); parity off (PE bit 5 clear): 8N1.
// QEMU 7.2's model, measured (tests/target board_check and the digests): STATUS reads 0x6 (TS and TE, never TF:
// a write is sent at once), the error bits are never set, CONTROL is 0x3 at entry (QEMU's boot code enables
// both directions), and a byte arriving while RE is clear is dropped. The scaler (baud rate) is left as the
// boot loader set it: QEMU has none, on silicon GRMON or MKPROM programs it for the board's clock.
#pragma once

#include <cstdint>

#include "srpctl/platform/board.hpp"

namespace srpctl::platform::leon3 {

constexpr std::uintptr_t kApbUart = 0x80000100u;
constexpr std::uint32_t kDataReady = 1u << 0, kBreak = 1u << 3, kOverrun = 1u << 4, kParityError = 1u << 5,
                        kFramingError = 1u << 6, kTxFifoFull = 1u << 9;
constexpr std::uint32_t kErrors = kBreak | kOverrun | kParityError | kFramingError;
constexpr std::uint32_t kRxEnable = 1u << 0, kTxEnable = 1u << 1;

inline volatile std::uint32_t& uart_reg(std::uintptr_t offset) {
  return *reinterpret_cast<volatile std::uint32_t*>(kApbUart + offset);
}

/// Counts the receive errors a STATUS word shows into `c`: OV an overrun (bytes were lost before the ones in
/// the FIFO), FE or BR a framing error, PE (parity is off, so only a corrupted line sets it) with noise. True
/// when there was one, which STATUS then keeps until written. The FIFO's bytes are delivered all the same: the
/// APBUART does not mark which one erred, and the link's CRC-32 rejects the frame (docs/protocol.md), the
/// trace parser the line; counters wrap modulo 2^32.
inline bool count_receive_errors(std::uint32_t status, BoardCounters& c) noexcept {
  if ((status & kOverrun) != 0) ++c.uart_overruns;
  if ((status & (kFramingError | kBreak)) != 0) ++c.uart_framing;
  if ((status & kParityError) != 0) ++c.uart_noise;
  return (status & kErrors) != 0;
}

/// STATUS, with its error bits counted (board_counters()) and cleared.
inline std::uint32_t uart_status() noexcept {
  const std::uint32_t status = uart_reg(0x4);
  if (count_receive_errors(status, detail::counters())) uart_reg(0x4) = 0u;
  return status;
}

inline void uart_enable() noexcept { uart_reg(0x8) = uart_reg(0x8) | kRxEnable | kTxEnable; }

inline void uart_put(std::uint8_t byte) noexcept {
  while ((uart_status() & kTxFifoFull) != 0) {
  }
  uart_reg(0x0) = byte;
}

/// Waits for a received byte. Polls every ~200 cycles: under QEMU each register read is an I/O exit that
/// competes with the thread delivering the bytes (as on the MPS2 boards, firmware/boards/mps2).
inline std::uint8_t uart_get() noexcept {
  while ((uart_status() & kDataReady) == 0) {
    for (int i = 0; i < 200; ++i) __asm volatile("nop");
  }
  return static_cast<std::uint8_t>(uart_reg(0x0) & 0xFFu);
}

}  // namespace srpctl::platform::leon3
