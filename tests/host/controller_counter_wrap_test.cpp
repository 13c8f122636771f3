// The step counters at the top of their uint32 range (StepCounters, step_status.hpp; docs/firmware.md): every
// counter wraps modulo 2^32, consecutive_rejections saturates. The counters are set next to 2^32 - 1 with
// resume_counters and stepped through the wrap by the events that count them, in each arithmetic.
#include <catch2/catch.hpp>
#include <cstdint>
#include <limits>

#include "controller_fixture.hpp"

namespace {

using namespace srpctl::test;
using srpctl::fw::StepCounters;
using srpctl::fw::StepStatus;
constexpr std::uint32_t kTop = 4294967295u;  // 2^32 - 1
static_assert(kTop == std::numeric_limits<std::uint32_t>::max());

// A controller with an estimate (Running, three good measurements) stepped with the plant's measurement plus
// `offset_m` on both axes; counts the steps whose status says saturated.
template <typename Formats>
struct CountingLoop : Running<Formats> {
  std::uint32_t saturated_steps = 0;
  CountingLoop() : Running<Formats>(3) {}
  StepStatus step(double offset_m = 0.0, bool valid = true) {
    const StepStatus status = this->step_with(this->plant.measure() + Eigen::Vector2d::Constant(offset_m), valid);
    REQUIRE_FALSE(status.range_exceeded);  // the range counters are not stepped here: they stay where set
    if (status.saturated != 0) ++saturated_steps;
    return status;
  }
};

StepCounters all(std::uint32_t value) {
  StepCounters c;
  srpctl::fw::for_each_counter(c, [value](std::uint32_t& v) { v = value; });
  return c;
}

}  // namespace

TEMPLATE_TEST_CASE("every step counter wraps from 4294967295 to 0 at its next event", "[controller][counters]",
                   IeeeFormats<double>, IeeeFormats<float>, Q31Formats) {
  CountingLoop<TestType> loop;
  StepCounters start = all(kTop);
  start.consecutive_rejections = 0;  // the run length saturates instead (next test)
  loop.fw.resume_counters(start);
  CHECK(loop.step().measurement_used);  // steps, measurements_used: 2^32 - 1 -> 0
  CHECK(loop.step(0.0, false).rejection == Rejection::kFlaggedInvalid);
  CHECK(loop.step(std::numeric_limits<double>::quiet_NaN()).rejection == Rejection::kNotFinite);
  CHECK(loop.step(5000.0).rejection == Rejection::kOutOfRange);     // beyond y_max = 1000 m
  CHECK(loop.step(600.0).rejection == Rejection::kInnovationGate);  // within range, beyond the 500 m gate
  CHECK_FALSE(loop.fw.degraded());
  CHECK(loop.step(0.0, false).degraded);  // the 5th rejection in a row: degraded_entries 2^32 - 1 -> 0
  const StepCounters c = loop.fw.counters();
  CHECK(c.steps == 5u);  // 6 steps from 2^32 - 1
  CHECK(c.measurements_used == 0u);
  CHECK(c.flagged_invalid == 1u);  // 2 from 2^32 - 1
  CHECK(c.not_finite == 0u);
  CHECK(c.out_of_range == 0u);
  CHECK(c.innovation_gate == 0u);
  CHECK(c.degraded_entries == 0u);
  CHECK(c.consecutive_rejections == 5u);
  CHECK(c.saturated_steps == kTop + loop.saturated_steps);  // wrapped as often as the status said saturated
  CHECK(c.norm_limited_steps == kTop);                      // no norm limit in these tables
  CHECK(c.resets == kTop);
  CHECK(c.estimate_range_steps == kTop);
  CHECK(c.innovation_range_steps == kTop);
  CHECK(c.command_range_steps == kTop);
  loop.fw.reset();
  CHECK(loop.fw.counters().resets == 0u);
  CHECK(loop.fw.counters().consecutive_rejections == 0u);
  CHECK(loop.step().measurement_used);  // initialises again, counted from the wrapped values
  CHECK(loop.fw.counters().steps == 6u);
  CHECK(loop.fw.counters().measurements_used == 1u);
}

TEMPLATE_TEST_CASE("consecutive_rejections saturates at 4294967295 and the degraded state holds",
                   "[controller][counters]", IeeeFormats<double>, IeeeFormats<float>, Q31Formats) {
  CountingLoop<TestType> loop;
  StepCounters start = loop.fw.counters();
  start.consecutive_rejections = kTop - 1;
  loop.fw.resume_counters(start);  // a run length of 2^32 - 2 (resume_counters leaves the degraded state)
  CHECK_FALSE(loop.fw.degraded());
  const StepStatus first = loop.step(0.0, false);
  CHECK(first.degraded);  // 2^32 - 1 >= degraded_after
  CHECK(loop.fw.counters().consecutive_rejections == kTop);
  CHECK(loop.fw.counters().degraded_entries == start.degraded_entries + 1);
  for (int k = 0; k < 3; ++k) {
    CHECK(loop.step(0.0, false).degraded);
    CHECK(loop.fw.counters().consecutive_rejections == kTop);  // stays: "at least 2^32 - 1"
  }
  CHECK(loop.fw.counters().degraded_entries == start.degraded_entries + 1);  // entered once
  CHECK(loop.fw.counters().flagged_invalid == start.flagged_invalid + 4);
  const StepStatus good = loop.step();
  CHECK(good.measurement_used);
  CHECK_FALSE(good.degraded);
  CHECK(loop.fw.counters().consecutive_rejections == 0u);
}

TEST_CASE("the steps between two readings across the wrap are their uint32 difference", "[controller][counters]") {
  CountingLoop<IeeeFormats<double>> loop;
  StepCounters start = loop.fw.counters();
  start.steps = kTop - 2;  // 4294967293
  loop.fw.resume_counters(start);
  const std::uint32_t before = loop.fw.counters().steps;
  for (int k = 0; k < 5; ++k) (void)loop.step();
  const std::uint32_t after = loop.fw.counters().steps;
  CHECK(after == 2u);  // 4294967293 + 5 - 2^32
  CHECK(static_cast<std::uint32_t>(after - before) == 5u);
}
