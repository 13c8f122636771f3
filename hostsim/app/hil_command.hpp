// `hostsim hil` (docs/hostsim.md): the command line's side of srpctl/hostsim/hil.hpp.
#pragma once

#include <optional>
#include <string>

#include "srpctl/hostsim/hil.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/mission/mission.hpp"

namespace CLI {
class App;
}

/// The peer and the link: --target, --image (or --peer ADDRESS), --timeout-ms, --hello-timeout-ms, --attempts,
/// --max-lost, --link-faults, --realtime or --board-clock and their --period-ms, --deadline-ms (real time only),
/// --grace-samples, --max-overruns
/// (hostsim hil, and hostsim montecarlo --hil TARGET|ADDRESS).
struct HilLinkCli {
  std::string target;  // empty: not given (hostsim hil: host; hostsim montecarlo: no link, SIL)
  std::string image;   // empty: build/<preset>/bin/hil_<mission stem>[.elf] beside hostsim's own build/<preset>
  int timeout_ms = 1000;
  int hello_timeout_ms = 0;  // 0: not given, the target's (hil-peer.json hello_timeout_ms) or 10000
  int attempts = 4;
  long max_lost = 10;
  std::string faults;
  std::string peer;  // --peer exec:...|serial:...|tcp:... (empty: --target/--image, the exec: shorthand)
  bool realtime = false;
  bool board_clock = false;
  double period_ms = 0.0;    // 0: the mission's sample time
  double deadline_ms = 0.0;  // 0: the period
  long grace_samples = 0;
  long max_overruns = 0;
};

/// Adds the link's options to a subcommand; `target_option` names the target's ("--target" or "--hil").
void add_link_options(CLI::App& command, HilLinkCli& link, const std::string& target_option);

/// The HilOptions of the link's options for a mission file: the peer's argv (emulator and image), the
/// fault spec parsed. Throws std::invalid_argument (bad input, the message names the option).
srpctl::hostsim::HilOptions hil_options(const HilLinkCli& link, const std::string& target_option,
                                        const std::string& mission_file);

struct HilCliOptions {
  std::string mission_file;
  std::string out_dir;
  std::string method;  // empty: the mission's own design
  std::string arith{srpctl::mission::to_string(srpctl::mission::Arithmetic::float64)};
  HilLinkCli link;
  long steps = srpctl::hostsim::kWholeHorizon;      // --steps N
  long max_steps = srpctl::hostsim::kWholeHorizon;  // --max-steps N (kWholeHorizon: not given)
};

/// Runs `hostsim hil`. Returns the exit status (srpctl/mission/exit_status.hpp): 0 HIL and SIL identical,
/// 1 they differ or the link failed, 2 bad input, 3 infeasible design.
int hil_command(const HilCliOptions& options);
