// The messages of the HIL link, protocol version 1 (docs/protocol.md has the byte tables). Every field
// is written byte by byte, little-endian, binary64 as its IEEE bit pattern: never a struct copied as
// bytes, so the encoding is the same on every target whatever its padding or byte order. Decoders check
// the version, the type and the exact length before reading a field. Dependency-free, no heap.
#pragma once

#include <cstddef>
#include <cstdint>

#include "srpctl/firmware/ieee_bits.hpp"
#include "srpctl/link/frame.hpp"

namespace srpctl::link {

inline constexpr std::uint8_t kVersion = 1;

enum class Type : std::uint8_t {
  kHello = 1,          // host -> peer: arithmetic requested
  kHelloAck = 2,       // peer -> host: mission, sha256, dimensions, arithmetics
  kMeasurement = 3,    // host -> peer: one sample
  kCommand = 4,        // peer -> host: the step's command, status, estimate, counters
  kReset = 5,          // host -> peer: forget the estimate, expect k = 0
  kResetAck = 6,       // peer -> host
  kError = 7,          // peer -> host: a request that cannot be served
  kBoardStatus = 8,    // host -> peer: what the board counted (added in version 1: an older peer drops it)
  kBoardReport = 9,    // peer -> host: its clock and the board's counters
  kTimedCommand = 10,  // peer -> host, a board-clocked session: COMMAND and what the board's clock measured
};

/// Arithmetic lanes (HELLO's request, HELLO_ACK's bit mask 1 << value).
enum class Arith : std::uint8_t { kDouble = 0, kFloat = 1, kQ31 = 2 };

enum class ErrorCode : std::uint8_t {
  kBadVersion = 1,  // the peer speaks another version (detail: its version)
  kArithmetic = 2,  // the requested arithmetic is not compiled in (detail: the mask available)
  kNotReady = 3,    // a MEASUREMENT or RESET before HELLO
  kDimensions = 4,  // a MEASUREMENT with another NY (detail: the peer's NY)
};

/// Dimension limits of version 1 (the payload must fit kMaxPayload).
inline constexpr std::size_t kMaxOutputs = 8;
inline constexpr std::size_t kMaxInputs = 4;
inline constexpr std::size_t kMaxStates = 12;
inline constexpr std::size_t kMaxName = 32;
inline constexpr std::size_t kHeaderBytes = 6;  // version, type, sequence (u32)

struct Header {
  std::uint8_t version = kVersion;
  Type type = Type::kHello;
  std::uint32_t seq = 0;
};

struct Hello {
  Arith arith = Arith::kDouble;
  // 0: lock-step, a step per MEASUREMENT (a 1-byte body, the original HELLO); > 0: a board-clocked session, the
  // board's timer releasing a step every period_us [us] (a 5-byte body; added in version 1: an older peer drops it)
  std::uint32_t period_us = 0;
};

struct HelloAck {
  std::uint8_t arith_mask = 0;  // bit a: lane a compiled in
  std::uint8_t nx = 0, nd = 0, nu = 0, ny = 0;
  std::uint8_t tables_sha256[32] = {};
  std::uint8_t name_length = 0;
  char name[kMaxName] = {};
};

struct Measurement {
  std::uint32_t k = 0;  // sample index
  bool valid = false;
  std::uint8_t ny = 0;
  double y[kMaxOutputs] = {};  // [SI]
};

/// The firmware's StepCounters, in their declaration order (controller.hpp).
inline constexpr std::size_t kStepCounterCount = 11;

/// The peer's link counters (docs/protocol.md): its decoder's, then the message layer's.
struct PeerCounters {
  FrameCounters frame;
  std::uint32_t malformed = 0;   // a good frame whose message is not one of version 1 (length, type, version)
  std::uint32_t duplicates = 0;  // MEASUREMENT with the last sequence number: the cached COMMAND resent
  std::uint32_t stale = 0;       // MEASUREMENT older than the last: dropped
  std::uint32_t gap_steps = 0;   // steps run without a measurement for lost MEASUREMENTs (k jumped)
  std::uint32_t unexpected = 0;  // other messages out of place (a peer -> host type, before HELLO)
};
inline constexpr std::size_t kPeerCounterCount = 10;

struct Command {
  std::uint32_t k = 0;
  std::uint32_t status = 0;  // fw::status_word
  std::uint8_t nu = 0, n = 0;
  double u[kMaxInputs] = {};  // command [SI]
  double z[kMaxStates] = {};  // estimate in stored units (SI for double/float; the signal format for q31)
  std::uint32_t step_counters[kStepCounterCount] = {};
  std::uint32_t peer_counters[kPeerCounterCount] = {};
};

/// What the board's clock measured for one release of a board-clocked session (TIMED_COMMAND).
struct ReleaseTiming {
  bool measured = false;          // the sample's MEASUREMENT had arrived by its release: the step used it
  std::uint32_t step_ns = 0;      // the step's execution time, begin to end [ns] (saturated at 2^32 - 1)
  std::uint32_t lateness_ns = 0;  // how long after its release the step began [ns] (saturated)
  std::uint32_t overruns = 0;     // the session's steps so far that ended after the next release (this one included)
  std::uint32_t missed = 0;       // the session's releases so far without their MEASUREMENT (this one included)
};

/// The board under the peer (srpctl/platform/board.hpp): its core clock, where the clock comes from, and what the
/// board counted and survived since it started, in kBoardCounterNames' order.
inline constexpr std::size_t kBoardCounterCount = 4;
struct BoardReport {
  std::uint32_t core_hz = 0;      // [Hz], 0: unknown (Linux)
  std::uint8_t clock_source = 0;  // platform::ClockSource: 0 fixed, 1 internal oscillator, 2 crystal + PLL
  std::uint32_t counters[kBoardCounterCount] = {};
};

/// Names of the board counters in wire order (metrics.json), platform::BoardCounters' fields.
inline constexpr const char* kBoardCounterNames[kBoardCounterCount] = {"timer_overruns", "uart_overruns",
                                                                       "uart_framing", "uart_noise"};

struct Error {
  ErrorCode code = ErrorCode::kBadVersion;
  std::uint32_t detail = 0;
};

/// The sequence rule of both ends (docs/protocol.md "Sequence numbers"): against the last accepted
/// number, a message is new (larger: serve it), a repeat (equal: the peer resends its cached reply, the
/// host drops it) or stale (smaller: reordered or late, dropped). Numbers are not expected to wrap: a run
/// of 2^32 - 1 messages is 13 years at 10 Hz.
class SequenceFilter {
 public:
  enum class Verdict : std::uint8_t { kNew, kRepeat, kStale };
  Verdict check(std::uint32_t seq) const {
    if (!have_) return Verdict::kNew;
    if (seq == last_) return Verdict::kRepeat;
    return seq < last_ ? Verdict::kStale : Verdict::kNew;
  }
  void accept(std::uint32_t seq) {
    have_ = true;
    last_ = seq;
  }
  void clear() { have_ = false; }

 private:
  bool have_ = false;
  std::uint32_t last_ = 0;
};

/// Bounded little-endian writer; `ok()` turns false (and stays) when a field does not fit.
class Writer {
 public:
  Writer(std::uint8_t* out, std::size_t capacity) : out_(out), capacity_(capacity) {}
  void u8(std::uint8_t v) {
    if (length_ >= capacity_) {
      ok_ = false;
      return;
    }
    out_[length_++] = v;
  }
  void u32(std::uint32_t v) {
    for (unsigned i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8u * i)));
  }
  void f64(double v) {
    const std::uint64_t bits = fw::ieee_bits(v);
    for (unsigned i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(bits >> (8u * i)));
  }
  std::size_t length() const { return ok_ ? length_ : 0; }
  bool ok() const { return ok_; }

 private:
  std::uint8_t* out_;
  std::size_t capacity_;
  std::size_t length_ = 0;
  bool ok_ = true;
};

/// Bounded little-endian reader; `ok()` turns false when a field would read past the end.
class Reader {
 public:
  Reader(const std::uint8_t* in, std::size_t n) : in_(in), n_(n) {}
  std::uint8_t u8() {
    if (at_ >= n_) {
      ok_ = false;
      return 0;
    }
    return in_[at_++];
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (unsigned i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(u8()) << (8u * i);
    return v;
  }
  double f64() {
    std::uint64_t bits = 0;
    for (unsigned i = 0; i < 8; ++i) bits |= static_cast<std::uint64_t>(u8()) << (8u * i);
    return fw::ieee_value<double>(bits);
  }
  /// Everything read, nothing left over.
  bool done() const { return ok_ && at_ == n_; }
  bool ok() const { return ok_; }

 private:
  const std::uint8_t* in_;
  std::size_t n_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

inline void put_header(Writer& w, Type type, std::uint32_t seq) {
  w.u8(kVersion);
  w.u8(static_cast<std::uint8_t>(type));
  w.u32(seq);
}

/// Reads the header of a payload. False when it is shorter than a header or the type is unknown; the
/// version is returned as sent (the caller answers another version with ERROR kBadVersion).
inline bool read_header(const std::uint8_t* p, std::size_t n, Header& h) {
  if (n < kHeaderBytes) return false;
  Reader r(p, n);
  h.version = r.u8();
  const std::uint8_t t = r.u8();
  h.seq = r.u32();
  if (t < static_cast<std::uint8_t>(Type::kHello) || t > static_cast<std::uint8_t>(Type::kTimedCommand)) return false;
  h.type = static_cast<Type>(t);
  return true;
}

// Each encode_* writes one whole message (header included) into out and returns its length, 0 when it
// does not fit or a count exceeds the version's limits. Each decode_* parses the body after the header
// and is true only for a body of exactly the right length with counts within the limits.

inline std::size_t encode_hello(std::uint32_t seq, const Hello& m, std::uint8_t* out, std::size_t cap) {
  Writer w(out, cap);
  put_header(w, Type::kHello, seq);
  w.u8(static_cast<std::uint8_t>(m.arith));
  if (m.period_us != 0) w.u32(m.period_us);
  return w.length();
}
/// A 1-byte body (lock-step) or a 5-byte one with a period > 0 (board-clocked).
inline bool decode_hello(const std::uint8_t* p, std::size_t n, Hello& m) {
  if (n < kHeaderBytes) return false;
  Reader r(p + kHeaderBytes, n - kHeaderBytes);
  const std::uint8_t a = r.u8();
  m.period_us = n - kHeaderBytes == 5 ? r.u32() : 0u;
  if (!r.done() || a > static_cast<std::uint8_t>(Arith::kQ31) || (n - kHeaderBytes == 5 && m.period_us == 0))
    return false;
  m.arith = static_cast<Arith>(a);
  return true;
}

inline std::size_t encode_hello_ack(std::uint32_t seq, const HelloAck& m, std::uint8_t* out, std::size_t cap) {
  if (m.name_length > kMaxName) return 0;
  Writer w(out, cap);
  put_header(w, Type::kHelloAck, seq);
  w.u8(m.arith_mask);
  w.u8(m.nx);
  w.u8(m.nd);
  w.u8(m.nu);
  w.u8(m.ny);
  for (const std::uint8_t b : m.tables_sha256) w.u8(b);
  w.u8(m.name_length);
  for (std::size_t i = 0; i < m.name_length; ++i) w.u8(static_cast<std::uint8_t>(m.name[i]));
  return w.length();
}
inline bool decode_hello_ack(const std::uint8_t* p, std::size_t n, HelloAck& m) {
  if (n < kHeaderBytes) return false;
  Reader r(p + kHeaderBytes, n - kHeaderBytes);
  m.arith_mask = r.u8();
  m.nx = r.u8();
  m.nd = r.u8();
  m.nu = r.u8();
  m.ny = r.u8();
  for (std::uint8_t& b : m.tables_sha256) b = r.u8();
  m.name_length = r.u8();
  if (!r.ok() || m.name_length > kMaxName) return false;
  for (std::size_t i = 0; i < kMaxName; ++i) m.name[i] = i < m.name_length ? static_cast<char>(r.u8()) : '\0';
  return r.done() && m.ny <= kMaxOutputs && m.nu <= kMaxInputs && std::size_t{m.nx} + m.nd <= kMaxStates;
}

inline std::size_t encode_measurement(std::uint32_t seq, const Measurement& m, std::uint8_t* out, std::size_t cap) {
  if (m.ny > kMaxOutputs) return 0;
  Writer w(out, cap);
  put_header(w, Type::kMeasurement, seq);
  w.u32(m.k);
  w.u8(m.valid ? 1 : 0);
  w.u8(m.ny);
  for (std::size_t i = 0; i < m.ny; ++i) w.f64(m.y[i]);
  return w.length();
}
inline bool decode_measurement(const std::uint8_t* p, std::size_t n, Measurement& m) {
  if (n < kHeaderBytes) return false;
  Reader r(p + kHeaderBytes, n - kHeaderBytes);
  m.k = r.u32();
  const std::uint8_t valid = r.u8();
  m.ny = r.u8();
  if (!r.ok() || valid > 1 || m.ny > kMaxOutputs) return false;
  m.valid = valid == 1;
  for (std::size_t i = 0; i < m.ny; ++i) m.y[i] = r.f64();
  return r.done();
}

namespace detail {
inline void put_command_body(Writer& w, const Command& m) {
  w.u32(m.k);
  w.u32(m.status);
  w.u8(m.nu);
  w.u8(m.n);
  for (std::size_t j = 0; j < m.nu; ++j) w.f64(m.u[j]);
  for (std::size_t i = 0; i < m.n; ++i) w.f64(m.z[i]);
  for (const std::uint32_t c : m.step_counters) w.u32(c);
  for (const std::uint32_t c : m.peer_counters) w.u32(c);
}
inline bool read_command_body(Reader& r, Command& m) {
  m.k = r.u32();
  m.status = r.u32();
  m.nu = r.u8();
  m.n = r.u8();
  if (!r.ok() || m.nu > kMaxInputs || m.n > kMaxStates) return false;
  for (std::size_t j = 0; j < m.nu; ++j) m.u[j] = r.f64();
  for (std::size_t i = 0; i < m.n; ++i) m.z[i] = r.f64();
  for (std::uint32_t& c : m.step_counters) c = r.u32();
  for (std::uint32_t& c : m.peer_counters) c = r.u32();
  return r.ok();
}
}  // namespace detail

inline std::size_t encode_command(std::uint32_t seq, const Command& m, std::uint8_t* out, std::size_t cap) {
  if (m.nu > kMaxInputs || m.n > kMaxStates) return 0;
  Writer w(out, cap);
  put_header(w, Type::kCommand, seq);
  detail::put_command_body(w, m);
  return w.length();
}
inline bool decode_command(const std::uint8_t* p, std::size_t n, Command& m) {
  if (n < kHeaderBytes) return false;
  Reader r(p + kHeaderBytes, n - kHeaderBytes);
  return detail::read_command_body(r, m) && r.done();
}

/// TIMED_COMMAND: COMMAND's body, then the release's timing: measured u8 (0 or 1), step_ns, lateness_ns,
/// overruns, missed (u32 each).
inline std::size_t encode_timed_command(std::uint32_t seq, const Command& m, const ReleaseTiming& t, std::uint8_t* out,
                                        std::size_t cap) {
  if (m.nu > kMaxInputs || m.n > kMaxStates) return 0;
  Writer w(out, cap);
  put_header(w, Type::kTimedCommand, seq);
  detail::put_command_body(w, m);
  w.u8(t.measured ? 1 : 0);
  w.u32(t.step_ns);
  w.u32(t.lateness_ns);
  w.u32(t.overruns);
  w.u32(t.missed);
  return w.length();
}
inline bool decode_timed_command(const std::uint8_t* p, std::size_t n, Command& m, ReleaseTiming& t) {
  if (n < kHeaderBytes) return false;
  Reader r(p + kHeaderBytes, n - kHeaderBytes);
  if (!detail::read_command_body(r, m)) return false;
  const std::uint8_t measured = r.u8();
  t.step_ns = r.u32();
  t.lateness_ns = r.u32();
  t.overruns = r.u32();
  t.missed = r.u32();
  t.measured = measured == 1;
  return r.done() && measured <= 1;
}

/// RESET and RESET_ACK have no body.
inline std::size_t encode_empty(Type type, std::uint32_t seq, std::uint8_t* out, std::size_t cap) {
  Writer w(out, cap);
  put_header(w, type, seq);
  return w.length();
}
inline bool decode_empty(std::size_t n) { return n == kHeaderBytes; }

inline std::size_t encode_error(std::uint32_t seq, const Error& m, std::uint8_t* out, std::size_t cap) {
  Writer w(out, cap);
  put_header(w, Type::kError, seq);
  w.u8(static_cast<std::uint8_t>(m.code));
  w.u32(m.detail);
  return w.length();
}
inline bool decode_error(const std::uint8_t* p, std::size_t n, Error& m) {
  if (n < kHeaderBytes) return false;
  Reader r(p + kHeaderBytes, n - kHeaderBytes);
  const std::uint8_t c = r.u8();
  m.detail = r.u32();
  if (!r.done() || c < 1 || c > 4) return false;
  m.code = static_cast<ErrorCode>(c);
  return true;
}

/// BOARD_STATUS has no body (encode_empty); BOARD_REPORT: core_hz, clock_source, the board counters.
inline std::size_t encode_board_report(std::uint32_t seq, const BoardReport& m, std::uint8_t* out, std::size_t cap) {
  Writer w(out, cap);
  put_header(w, Type::kBoardReport, seq);
  w.u32(m.core_hz);
  w.u8(m.clock_source);
  for (const std::uint32_t c : m.counters) w.u32(c);
  return w.length();
}
inline bool decode_board_report(const std::uint8_t* p, std::size_t n, BoardReport& m) {
  if (n < kHeaderBytes) return false;
  Reader r(p + kHeaderBytes, n - kHeaderBytes);
  m.core_hz = r.u32();
  m.clock_source = r.u8();
  for (std::uint32_t& c : m.counters) c = r.u32();
  return r.done() && m.clock_source <= 2;
}

/// The peer counters in their wire order (docs/protocol.md).
inline void pack_peer_counters(const PeerCounters& c, std::uint32_t (&out)[kPeerCounterCount]) {
  const std::uint32_t v[kPeerCounterCount] = {c.frame.frames,     c.frame.empty, c.frame.oversized, c.frame.truncated,
                                              c.frame.crc_errors, c.malformed,   c.duplicates,      c.stale,
                                              c.gap_steps,        c.unexpected};
  for (std::size_t i = 0; i < kPeerCounterCount; ++i) out[i] = v[i];
}

/// Names of the peer counters in wire order (metrics.json).
inline constexpr const char* kPeerCounterNames[kPeerCounterCount] = {
    "frames",    "empty",      "oversized", "truncated", "crc_errors",
    "malformed", "duplicates", "stale",     "gap_steps", "unexpected"};

}  // namespace srpctl::link
