// A span of samples as the fault options write it (docs/hostsim.md), one grammar for --sensor-faults and
// --link-faults:
//   K          sample K alone
//   K-LAST     samples K .. LAST (LAST >= K)
//   K+COUNT    COUNT samples from K: K .. K+COUNT-1 (COUNT >= 1)
// K, LAST and COUNT are non-negative decimal integers.
#pragma once

#include <optional>
#include <string_view>

namespace srpctl::hostsim {

struct SampleSpan {
  long first = 0;
  long last = 0;  // inclusive, >= first

  long count() const { return last - first + 1; }
  bool contains(long k) const { return k >= first && k <= last; }
};

/// A whole non-negative decimal integer (a span's K, LAST or COUNT, a fault's @AXIS), or nullopt.
std::optional<long> parse_index(std::string_view text);

/// The span `text` writes. Throws std::invalid_argument saying what is expected; the caller names the option
/// and item it came from.
SampleSpan parse_sample_span(std::string_view text);

}  // namespace srpctl::hostsim
