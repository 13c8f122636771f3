// The board-independent part of board.hpp: the counters' storage, the clock sources' names, and the sample timer
// over the board's tick clock.
#include <cstdint>

#include "srpctl/platform/board.hpp"

namespace srpctl::platform {

const char* name(ClockSource source) noexcept {
  switch (source) {
    case ClockSource::kFixed:
      return "fixed";
    case ClockSource::kInternal:
      return "internal";
    case ClockSource::kPll:
      return "pll";
  }
  return "unknown";
}

namespace detail {
BoardCounters& counters() noexcept {
  static BoardCounters c;  // trivially constructed: no guard, no constructor at start-up
  return c;
}
}  // namespace detail

BoardCounters board_counters() noexcept { return detail::counters(); }

std::uint32_t ticks_to_ns(std::uint64_t ticks) noexcept {
  constexpr std::uint32_t kMax = 0xFFFFFFFFu;
  if (ticks > kMax) return kMax;
  const auto t = static_cast<std::uint32_t>(ticks);
  const std::uint32_t per_us = clock_ticks_per_us();
  const std::uint32_t us = t / per_us;
  if (us > kMax / 1000u) return kMax;
  // (t % per_us) * 1000 < per_us * 1000: no overflow for any rate up to 4294 MHz
  const std::uint32_t ns = us * 1000u, rest = (t % per_us) * 1000u / per_us;
  return ns > kMax - rest ? kMax : ns + rest;
}

namespace {
std::uint64_t g_period_ticks = 0;  // 0: sample_timer_start() not called, no step overruns
std::uint64_t g_begin = 0, g_deadline = 0;
}  // namespace

void sample_timer_start(std::uint32_t period_us) noexcept {
  g_period_ticks = static_cast<std::uint64_t>(period_us) * clock_ticks_per_us();
}

void step_begin(std::uint64_t release) noexcept {
  g_begin = clock_ticks();
  g_deadline = release + g_period_ticks;
}

void step_begin() noexcept { step_begin(clock_ticks()); }

StepTiming step_end() noexcept {
  StepTiming t;
  t.begin = g_begin;
  t.end = clock_ticks();
  t.overrun = g_period_ticks != 0 && t.end >= g_deadline;
  if (t.overrun) ++detail::counters().timer_overruns;
  return t;
}

}  // namespace srpctl::platform
