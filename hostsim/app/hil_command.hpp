// `hostsim hil` (docs/hostsim.md): the command line's side of srpctl/hostsim/hil.hpp.
#pragma once

#include <optional>
#include <string>

#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/mission/mission.hpp"

struct HilCliOptions {
  std::string mission_file;
  std::string target = "host";
  std::string out_dir;
  std::string method;  // empty: the mission's own design
  std::string arith = "double";
  std::string image;  // empty: build/<preset>/bin/hil_<mission stem>[.elf] under the source tree
  int timeout_ms = 1000;
  int hello_timeout_ms = 10000;
  int attempts = 4;
  long max_lost = 10;
  std::string faults;
  long steps = srpctl::hostsim::kWholeHorizon;  // --steps N
};

/// Runs `hostsim hil`; `arith` is --arith parsed (nullopt: not an arithmetic). Returns the exit status:
/// 0 HIL and SIL identical, 1 they differ or the link failed, 2 bad input, 3 infeasible design.
int hil_command(const HilCliOptions& options, std::optional<srpctl::mission::Arithmetic> arith);
