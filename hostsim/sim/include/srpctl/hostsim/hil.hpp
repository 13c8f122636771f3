// `hostsim hil`: the closed loop with the firmware in a separate process or emulator, over the framed
// link of docs/protocol.md (hardware in the loop), compared bit for bit with the same loop flown in
// process (software in the loop). docs/hostsim.md "hostsim hil" has the CLI, the policies and the
// exit statuses.
//
// One sample k: the truth model and sensor exactly as `hostsim run` (detail::fly, the same code), the
// measurement sent as MEASUREMENT(seq, k), the reply COMMAND(seq, k) awaited for timeout_ms; no reply
// (lost, corrupted, ...) sends the same MEASUREMENT again (same seq: the peer answers a repeat from its
// cache without stepping twice), up to `attempts` times. When every attempt fails the sample is lost:
// the thrusters hold the last command (policy below) and the peer, at the next sample, steps over the
// lost one without a measurement. `max_lost` lost samples in a row end the run: the peer is silent.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "srpctl/hostsim/link_faults.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/link/messages.hpp"

namespace srpctl::hostsim {

/// The link failed for good (the peer never answered, exited, or refused): exit status 1.
struct HilLinkError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct HilOptions {
  std::vector<std::string> peer_command;  // argv of the peer (program, emulator and its arguments)
  int timeout_ms = 1000;                  // per attempt, after the handshake
  int hello_timeout_ms = 10000;           // per HELLO attempt (an emulator boots first)
  int attempts = 4;                       // per sample (1 + 3 retries) and for HELLO
  long max_lost = 10;                     // consecutive lost samples that end the run
  LinkFaultSpec faults;
};

/// What the host's end of the link counted.
struct HostLinkCounters {
  link::FrameCounters frame;             // its decoder
  std::uint32_t malformed = 0;           // good frames that are no message of version 1
  std::uint32_t stale = 0;               // replies to an older sequence number (reordered, late): dropped
  std::uint32_t duplicates = 0;          // a second reply to the sequence number already answered: dropped
  std::uint32_t unexpected = 0;          // replies of the wrong type or k
  std::uint32_t sent = 0, received = 0;  // messages
  std::uint32_t timeouts = 0;            // attempts without a reply
  std::uint32_t retries = 0;             // measurements sent again
  std::uint32_t lost_samples = 0;        // samples without a command (policy: hold the last one)
};

struct HilLinkReport {
  HostLinkCounters host;
  std::array<std::uint32_t, link::kPeerCounterCount> peer{};             // the peer's, from its last COMMAND
  std::array<std::uint32_t, link::kStepCounterCount> firmware{};         // the firmware's StepCounters
  std::array<std::array<std::uint32_t, kLinkFaultKinds>, 2> injected{};  // by the fault injector
  std::uint32_t silenced = 0;
  std::string peer_mission;        // HELLO_ACK's mission name
  std::string peer_tables_sha256;  // HELLO_ACK: the SHA-256 of the tables the peer flies (hex)
};

struct HilRun {
  MethodResult result;  // as hostsim run's, flown through the link
  HilLinkReport link;
};

/// The method the peer's tables implement for this mission (its own design, docs/hostsim.md).
Method hil_method(const mission::Mission& mission);

/// Flies `method` of the mission with the peer in the loop. Throws Unsupported (exit 2) for another
/// method than hil_method, a peer that flies other tables (`tables_sha256`: own_tables_sha256) or other dimensions,
/// an arithmetic the image lacks, or more than 4294967294 samples (scenario.samples + 1: the link's 32-bit sequence
/// numbers, HELLO 1 and sample k k + 2, do not wrap); HilLinkError (exit 1) when the link fails for good.
HilRun fly_hil(const Scenario& scenario, const mission::Mission& mission, Method method, mission::Arithmetic arithmetic,
               const std::string& tables_sha256, const HilOptions& options);

/// The first difference of two runs' traces ("step K (t = T s): FIELD: A vs B"), empty when every
/// recorded value has the same bits.
std::string first_difference(const Scenario& scenario, const Trace& hil, const Trace& sil);

/// The `link` object of metrics.json (JSON text).
std::string link_json(const HilLinkReport& report);

}  // namespace srpctl::hostsim
