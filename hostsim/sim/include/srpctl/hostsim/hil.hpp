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
//
// The peer is reached over a child process's pipes, a serial line or TCP (PeerAddress). Lock-step (the
// default) waits for each command as long as the timeouts allow; real time (RealtimeOptions) releases
// sample k at t0 + k T on the monotonic clock and takes its command only until the deadline, the policy
// for a late or missing one being the lost sample's (hold the last command). docs/hil.md is the runbook.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "srpctl/hostsim/link_faults.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/link/messages.hpp"

namespace srpctl::hostsim {

struct HilRun;

/// The link failed for good (the peer never answered, exited, refused, the line hung up, a real-time run
/// halted after its overruns): exit status 1. `partial`: the samples flown before, when there were any.
struct HilLinkError : std::runtime_error {
  using std::runtime_error::runtime_error;
  std::shared_ptr<const HilRun> partial;
};

/// Where the peer is (`hostsim hil --peer`): exec:PROGRAM [ARGS] (a child process over pipes, ARGS split at
/// blanks), serial:DEVICE[,BAUD] (raw 8N1, no flow control, default 115200 baud) or tcp:HOST:PORT.
struct PeerAddress {
  enum class Kind { exec, serial, tcp };
  Kind kind = Kind::exec;
  std::vector<std::string> argv;  // exec
  std::string device;             // serial
  long baud = 115200;             // serial
  std::string host;               // tcp
  int port = 0;                   // tcp
  std::string text;               // as given
};

/// Parses an address; throws std::invalid_argument naming --peer (bad input) for another form, a baud rate
/// that is none of termios' standard rates, or a port out of range.
PeerAddress parse_peer_address(const std::string& text);

/// Real time (`--realtime`): sample k released at t0 + k period on the monotonic clock (absolute: no drift),
/// its command accepted until release + deadline; a miss holds the last command. Misses in the first
/// grace_samples samples are counted apart (start-up), the others are overruns; max_overruns > 0 halts
/// the run (HilLinkError) at that many.
/// The board's clock (`--board-clock`, board_clock): HELLO carries the period, the peer's own timer releases sample
/// k at t0 + k period (t0: MEASUREMENT 0's arrival) and answers each with a TIMED_COMMAND; the host sends
/// MEASUREMENT k + 1 as soon as it has propagated the truth with command k. A measurement later than its release is
/// the board's miss (it steps without one); the board's overruns (steps that ended after the next release) halt the
/// run at max_overruns, those of the first grace_samples samples not counted. deadline_s is the host's only.
struct RealtimeOptions {
  bool enabled = false;
  bool board_clock = false;  // the board's timer releases the samples, not the host (enabled is false)
  double period_s = 0.0;     // 0: the mission's sample time
  double deadline_s = 0.0;   // 0: the period
  long grace_samples = 0;
  long max_overruns = 0;  // 0: never halt
};

struct HilOptions {
  PeerAddress peer;                       // kind exec: the program is peer_command
  std::vector<std::string> peer_command;  // argv of an exec: peer (program, emulator and its arguments)
  int timeout_ms = 1000;                  // per attempt, after the handshake
  int hello_timeout_ms = 10000;           // per HELLO attempt (an emulator boots first)
  int attempts = 4;                       // per sample (1 + 3 retries) and for HELLO
  long max_lost = 10;                     // consecutive lost samples that end the run
  LinkFaultSpec faults;
  RealtimeOptions realtime;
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
  std::uint32_t late = 0;                // real time: replies that came after their sample's deadline: dropped
  std::uint32_t after_flight = 0;        // board clock: TIMED_COMMANDs of releases after the last sample: dropped
  std::uint64_t bytes_sent = 0, bytes_received = 0;
};

/// The link's timing (metrics.json link.timing): per answered sample the round trip (first MEASUREMENT
/// byte written to the COMMAND decoded) and, in real time, the response (release to command: the task
/// execution time of Simulink Real-Time, what the deadline bounds) and the release's lateness.
struct HilTiming {
  bool realtime = false;
  bool board_clock = false;  // the board's clock released the samples: the board's figures below
  double period_s = 0.0, deadline_s = 0.0;
  long grace_samples = 0, max_overruns = 0;
  std::vector<double> round_trip_s, response_s, lateness_s;
  std::uint32_t deadline_misses = 0;                     // every sample without its command by the deadline
  std::uint32_t grace_misses = 0;                        // of those, in the start-up grace period
  std::uint32_t overruns = 0;                            // the others
  std::size_t measurement_bytes = 0, command_bytes = 0;  // one exchange on the wire, framed
  double sample_time_s = 0.0;
  // Board clock, per answered sample: the step's execution time and its start's lateness after its release, as the
  // board measured them, and the interval between consecutive TIMED_COMMANDs as the host received them.
  std::vector<double> step_s, board_lateness_s, interval_s;
  std::uint32_t board_overruns = 0, board_missed = 0;  // the board's counts at its last TIMED_COMMAND
  long first_missed = -1;                              // the first sample the board stepped without its measurement
  std::vector<bool> board_withheld;  // [k]: the board stepped sample k without its measurement (Scenario::withheld)
};

struct HilLinkReport {
  HostLinkCounters host;
  std::array<std::uint32_t, link::kPeerCounterCount> peer{};             // the peer's, from its last COMMAND
  std::array<std::uint32_t, link::kStepCounterCount> firmware{};         // the firmware's StepCounters
  std::array<std::array<std::uint32_t, kLinkFaultKinds>, 2> injected{};  // by the fault injector
  std::uint32_t silenced = 0;
  std::string peer_mission;        // HELLO_ACK's mission name
  std::string peer_tables_sha256;  // HELLO_ACK: the SHA-256 of the tables the peer flies (hex)
  std::string address;             // the peer's address (exec: the program)
  HilTiming timing;
  std::optional<link::BoardReport> board;  // BOARD_REPORT after the flight: the peer's clock, its board's counters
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

/// The lowest standard baud rate (8N1: 10 bits a byte) that carries one exchange of `bytes` within `seconds`
/// (0: none up to 4 Mbaud).
long lowest_baud(std::size_t bytes, double seconds);

/// The `link` object of metrics.json (JSON text).
std::string link_json(const HilLinkReport& report);

}  // namespace srpctl::hostsim
