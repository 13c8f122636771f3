// Linux (host, and AArch64/RISC-V/PowerPC under qemu-user): the operating system owns the clocks; the tick clock is
// CLOCK_MONOTONIC in nanoseconds (64 bits, read directly: no wraps to poll). Linux has no UART of ours: its
// counters stay 0.
#include "srpctl/platform/board.hpp"

#include <time.h>

#include <cstdint>

namespace srpctl::platform {

Clock board_init() noexcept { return Clock{0u, ClockSource::kFixed}; }

std::uint64_t clock_ticks() noexcept {
  timespec t{};
  if (::clock_gettime(CLOCK_MONOTONIC, &t) != 0) return 0;  // cannot fail for CLOCK_MONOTONIC (POSIX)
  return static_cast<std::uint64_t>(t.tv_sec) * 1000000000u + static_cast<std::uint64_t>(t.tv_nsec);
}

std::uint32_t clock_ticks_per_us() noexcept { return 1000u; }

}  // namespace srpctl::platform
