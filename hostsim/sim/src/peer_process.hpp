// A HIL peer as a child process (hostsim hil --peer exec:, docs/hostsim.md): started with fork and execv,
// its stdin and stdout pipes are the link, its stderr is ours. Every read and write waits at most a given
// time (poll), so nothing here can hang; the destructor kills the child (SIGKILL) and reaps it. Private to
// hostsim/sim.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "peer_link.hpp"

namespace srpctl::hostsim::detail {

class PeerProcess final : public PeerLink {
 public:
  /// Starts argv[0] (searched in PATH) with argv; throws std::runtime_error when it cannot be started.
  explicit PeerProcess(const std::vector<std::string>& argv);
  ~PeerProcess() override;
  PeerProcess(const PeerProcess&) = delete;
  PeerProcess& operator=(const PeerProcess&) = delete;

  /// Writes all bytes within timeout_ms; false when the peer closed its input (it exited) or the pipe
  /// stayed full (a peer that reads nothing).
  bool write(const std::uint8_t* data, std::size_t length, int timeout_ms) override;

  /// Waits up to timeout_ms for bytes and reads what is there: the count, 0 after the timeout, -1 when
  /// the peer closed its output (it exited).
  long read(std::uint8_t* buffer, std::size_t capacity, int timeout_ms) override;

  /// exit_description, or how the pipe failed while the child still runs.
  std::string gone(int wait_ms) override;

  /// The exit status when the child has ended ("exited with status N", "killed by signal N"), empty
  /// while it runs; waits up to wait_ms for it to end.
  std::string exit_description(int wait_ms);

 private:
  pid_t pid_ = -1;
  int to_peer_ = -1;
  int from_peer_ = -1;
  bool reaped_ = false;
  int status_ = 0;
  bool write_timed_out_ = false;
  int write_timeout_ms_ = 0;
};

}  // namespace srpctl::hostsim::detail
