// The STM32F4 USART's receive errors (RM0090 section 30.6.1, USART_SR): PE bit 0, FE bit 1, NF bit 2, ORE bit 3,
// RXNE bit 5. FE, NF and ORE are cleared by reading SR and then DR, so every received byte is taken as: read SR,
// read DR, then this verdict on the SR read. A byte with a framing error or noise is garbage: counted and dropped
// (the frame it belonged to fails its CRC and is counted by the link's decoder). An overrun means an earlier byte
// was lost; the byte in DR is good: counted, kept. Parity is off (8N1), so PE is never set.
#pragma once

#include <cstdint>

#include "srpctl/platform/board.hpp"

namespace srpctl::platform::stm32f405 {

constexpr std::uint32_t kSrFe = 1u << 1, kSrNf = 1u << 2, kSrOre = 1u << 3, kSrRxne = 1u << 5, kSrTxe = 1u << 7;

/// Counts the errors SR shows into `c`; true when the DR byte read after it is data.
inline bool received_byte_is_data(std::uint32_t sr, BoardCounters& c) noexcept {
  if ((sr & kSrOre) != 0) ++c.uart_overruns;
  if ((sr & kSrFe) != 0) {
    ++c.uart_framing;
    return false;
  }
  if ((sr & kSrNf) != 0) {
    ++c.uart_noise;
    return false;
  }
  return true;
}

}  // namespace srpctl::platform::stm32f405
