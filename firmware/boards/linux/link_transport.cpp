// Linux targets: the link is stdin/stdout, unbuffered (read(2), write(2)); the console (stdout) is not
// used by a program that uses the link.
#include "srpctl/platform/link_transport.hpp"

#include <unistd.h>

#include <cerrno>

namespace srpctl::platform {

void link_open() noexcept {}

long link_read(std::uint8_t* buffer, std::size_t capacity) noexcept {
  for (;;) {
    const ssize_t n = ::read(0, buffer, capacity);
    if (n >= 0) return static_cast<long>(n);
    if (errno != EINTR) return -1;
  }
}

bool link_write(const std::uint8_t* data, std::size_t length) noexcept {
  while (length > 0) {
    const ssize_t n = ::write(1, data, length);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    data += n;
    length -= static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace srpctl::platform
