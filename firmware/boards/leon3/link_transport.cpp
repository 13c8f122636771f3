// LEON3: the HIL link on the APBUART (apbuart.hpp), which is also the test images' console: QEMU's leon3_generic
// has one UART. A flight image (the HIL peer) writes nothing else to it (flight_runtime.cpp drops console text).
// hostsim hil connects it to the peer's stdin/stdout (bin/hil-peer.json, board.cmake).
#include "srpctl/platform/link_transport.hpp"

#include <cstdint>

#include "apbuart.hpp"
#include "srpctl/platform/board.hpp"

namespace srpctl::platform {

void link_open() noexcept { leon3::uart_enable(); }

long link_read(std::uint8_t* buffer, std::size_t capacity, std::uint64_t until) noexcept {
  while ((leon3::uart_status() & leon3::kDataReady) == 0)
    if (until != kNoDeadline && clock_ticks() >= until) return 0;
  std::size_t n = 0;
  buffer[n++] = leon3::uart_get();
  while (n < capacity && (leon3::uart_status() & leon3::kDataReady) != 0)
    buffer[n++] = static_cast<std::uint8_t>(leon3::uart_reg(0x0) & 0xFFu);
  return static_cast<long>(n);
}

bool link_write(const std::uint8_t* data, std::size_t length) noexcept {
  for (std::size_t i = 0; i < length; ++i) leon3::uart_put(data[i]);
  return true;
}

}  // namespace srpctl::platform
