// Linux (host, and AArch64/RISC-V/PowerPC under qemu-user): the operating system owns the clocks; the sample
// timer is CLOCK_MONOTONIC, read at step_begin() and step_end(). Linux has no UART of ours: its counters stay 0.
#include "srpctl/platform/board.hpp"

#include <time.h>

#include <cstdint>

namespace srpctl::platform {
namespace {

std::int64_t g_period_ns = 0;  // 0: the timer was not started
std::int64_t g_begin_ns = 0;

std::int64_t now_ns() noexcept {
  timespec t{};
  if (::clock_gettime(CLOCK_MONOTONIC, &t) != 0) return 0;
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}

}  // namespace

Clock board_init() noexcept { return Clock{0u, ClockSource::kFixed}; }

void sample_timer_start(std::uint32_t period_us) noexcept { g_period_ns = static_cast<std::int64_t>(period_us) * 1000; }

void step_begin() noexcept { g_begin_ns = now_ns(); }

bool step_end() noexcept {
  if (g_period_ns == 0 || now_ns() - g_begin_ns < g_period_ns) return false;
  ++detail::counters().timer_overruns;
  return true;
}

}  // namespace srpctl::platform
