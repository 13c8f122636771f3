// The host's end of the HIL byte channel (hostsim hil --peer, docs/hostsim.md, docs/hil.md): one small
// interface, three channels. A child process over pipes (PeerProcess, exec:), a serial line (POSIX termios,
// raw 8N1, no flow control, opened exclusively: serial:) and a TCP connection (connect timeout,
// TCP_NODELAY: tcp:). Every call waits a bounded time (poll), so nothing here can hang; when the channel
// ends, gone() says how in words for the user ("exited with status 1", "hung up: ..."). Private to hostsim/sim.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "srpctl/hostsim/hil.hpp"

namespace srpctl::hostsim::detail {

class PeerLink {
 public:
  virtual ~PeerLink() = default;

  /// Writes all bytes within timeout_ms; false when the channel ended or did not take them in time (gone()).
  virtual bool write(const std::uint8_t* data, std::size_t length, int timeout_ms) = 0;

  /// Waits up to timeout_ms for bytes and reads what is there: the count, 0 after the timeout, -1 when the
  /// channel ended (gone()).
  virtual long read(std::uint8_t* buffer, std::size_t capacity, int timeout_ms) = 0;

  /// How the channel ended, after write or read failed ("exited with status 1", "closed the connection");
  /// waits up to wait_ms for a child process's status.
  virtual std::string gone(int wait_ms) = 0;
};

/// Opens the channel of `options` (HilOptions::peer; exec: runs options.peer_command). Throws HilLinkError
/// (exit 1) when it cannot: no such device, busy, not a terminal, connection refused or timed out, a program
/// that cannot be started.
std::unique_ptr<PeerLink> open_peer_link(const HilOptions& options);

/// The outcome of a bounded write on a file descriptor (O_NONBLOCK).
enum class WriteResult { ok, closed, timeout };
WriteResult write_all(int fd, const std::uint8_t* data, std::size_t length, int timeout_ms, int& error);

/// A bounded read on a file descriptor: the count, 0 after the timeout, -1 when it ended (error: errno, 0 at
/// end of file).
long read_some(int fd, std::uint8_t* buffer, std::size_t capacity, int timeout_ms, int& error);

}  // namespace srpctl::hostsim::detail
