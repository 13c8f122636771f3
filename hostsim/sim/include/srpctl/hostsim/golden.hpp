// Golden traces (docs/trace-format.md): what the firmware in the loop was given and answered in one
// `hostsim run`, exactly, as the measurement trace the replay images read and the text
// `replay_<mission> TRACE ARITH` must print for it, byte for byte (processor-in-the-loop tests,
// tests/target/CMakeLists.txt). Recorded with Scenario::record_firmware_io.
#pragma once

#include <string>

#include "srpctl/hostsim/simulate.hpp"

namespace srpctl::hostsim {

struct GoldenTrace {
  std::string trace;     // "srpctl-trace 1", the comment lines, one m line per step
  std::string expected;  // one u line per step, the n line, the digest line
};

/// The golden trace of a firmware run (not open-loop) recorded with Scenario::record_firmware_io.
/// `comments`: lines written after the header, each prefixed with "# ". Throws std::logic_error when the
/// run has no firmware record.
GoldenTrace golden_trace(const MethodResult& run, const std::vector<std::string>& comments);

/// Checks faults against a scenario: every step within 0 .. scenario.samples, every axis below the
/// measurement's size. Throws std::invalid_argument naming the fault and what is expected.
void check_sensor_faults(const std::vector<SensorFault>& faults, const Scenario& scenario);

}  // namespace srpctl::hostsim
