// The board-independent part of board.hpp: the counters' storage and the clock sources' names.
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

}  // namespace srpctl::platform
