// The fault options' sample spans (sample_span.hpp).
#include "srpctl/hostsim/sample_span.hpp"

#include <charconv>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace srpctl::hostsim {

std::optional<long> parse_index(std::string_view text) {
  long v = 0;
  const char* end = text.data() + text.size();
  const auto r = std::from_chars(text.data(), end, v);
  if (text.empty() || r.ec != std::errc() || r.ptr != end || v < 0) return std::nullopt;
  return v;
}

SampleSpan parse_sample_span(std::string_view text) {
  const auto op = text.find_first_of("-+");
  const auto first = parse_index(text.substr(0, op));
  const auto second = op == std::string_view::npos ? first : parse_index(text.substr(op + 1));
  if (!first || !second) throw std::invalid_argument("the samples are K, K-LAST or K+COUNT, non-negative integers");
  if (op == std::string_view::npos || text[op] == '-') {
    if (*second < *first) throw std::invalid_argument("the last sample is before the first");
    return {*first, *second};
  }
  if (*second < 1) throw std::invalid_argument("the count after '+' must be >= 1");
  if (*second - 1 > std::numeric_limits<long>::max() - *first)
    throw std::invalid_argument("K+COUNT ends beyond the largest sample index");
  return {*first, *first + (*second - 1)};
}

}  // namespace srpctl::hostsim
