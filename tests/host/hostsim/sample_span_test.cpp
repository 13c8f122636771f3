// The fault options' one span grammar (sample_span.hpp): K, K-LAST and K+COUNT.
#include "srpctl/hostsim/sample_span.hpp"

#include <catch2/catch.hpp>
#include <limits>
#include <stdexcept>
#include <string>

using srpctl::hostsim::parse_sample_span;
using srpctl::hostsim::SampleSpan;

TEST_CASE("K, K-LAST and K+COUNT write the same spans") {
  const SampleSpan one = parse_sample_span("7");
  CHECK(one.first == 7);
  CHECK(one.last == 7);
  CHECK(one.count() == 1);
  const SampleSpan range = parse_sample_span("3-5");
  const SampleSpan counted = parse_sample_span("3+3");
  CHECK(range.first == counted.first);
  CHECK(range.last == counted.last);
  CHECK(counted.count() == 3);
  CHECK(counted.contains(3));
  CHECK(counted.contains(5));
  CHECK_FALSE(counted.contains(2));
  CHECK_FALSE(counted.contains(6));
  CHECK(parse_sample_span("0-0").count() == 1);
}

TEST_CASE("a malformed span says which form is expected") {
  for (const char* text : {"", "x", "-3", "+3", "3-", "3+", "3-x", "1.5", "3--4", "3-+4", " 3"}) {
    INFO('"' << text << '"');
    CHECK_THROWS_WITH(parse_sample_span(text), "the samples are K, K-LAST or K+COUNT, non-negative integers");
  }
  CHECK_THROWS_WITH(parse_sample_span("5-3"), "the last sample is before the first");
  CHECK_THROWS_WITH(parse_sample_span("5+0"), "the count after '+' must be >= 1");
  const std::string largest = std::to_string(std::numeric_limits<long>::max());
  CHECK(parse_sample_span(largest).last == std::numeric_limits<long>::max());
  CHECK(parse_sample_span(largest + "+1").last == std::numeric_limits<long>::max());
  CHECK_THROWS_WITH(parse_sample_span(largest + "+2"), "K+COUNT ends beyond the largest sample index");
}
