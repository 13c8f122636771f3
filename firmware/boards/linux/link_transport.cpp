// Linux targets: the link is stdin/stdout, unbuffered (read(2), write(2)); the console (stdout) is not
// used by a program that uses the link.
#include "srpctl/platform/link_transport.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <ctime>

#include "srpctl/platform/board.hpp"

namespace srpctl::platform {

void link_open() noexcept {}

long link_read(std::uint8_t* buffer, std::size_t capacity, std::uint64_t until) noexcept {
  if (until != kNoDeadline) {  // wait for input or the deadline (the clock is CLOCK_MONOTONIC ns, board.cpp)
    for (;;) {
      const std::uint64_t now = clock_ticks();
      const std::uint64_t left = now >= until ? 0u : until - now;  // past it: what is there already, no wait
      const timespec timeout{static_cast<time_t>(left / 1000000000u), static_cast<long>(left % 1000000000u)};
      pollfd in{0, POLLIN, 0};
      const int ready = ::ppoll(&in, 1, &timeout, nullptr);
      if (ready > 0) break;
      if (ready == 0 && left == 0) return 0;
      if (ready < 0 && errno != EINTR) return -1;
    }
  }
  for (;;) {
    const ssize_t n = ::read(0, buffer, capacity);
    if (n > 0) return static_cast<long>(n);
    if (n == 0) return -1;  // the end of the input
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
