// LEON3: the HIL link on the APBUART (apbuart.hpp), the console's port too: QEMU's leon3_generic has one
// UART. hostsim hil connects it to the peer's stdin/stdout (hostsim/app/hil_command.cpp); the only console
// text an HIL peer writes is a fault or abort message at its end, which the link decoder skips as garbage
// between frames (docs/protocol.md).
#include "srpctl/platform/link_transport.hpp"

#include <cstdint>

#include "apbuart.hpp"

namespace srpctl::platform {

namespace leon3 = srpctl::board::leon3;

void link_open() noexcept { leon3::uart_enable(); }

long link_read(std::uint8_t* buffer, std::size_t capacity) noexcept {
  if (capacity == 0) return 0;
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
