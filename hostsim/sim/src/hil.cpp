// hostsim hil: the loop with the firmware behind the link (hil.hpp, docs/hostsim.md, docs/protocol.md).
#include "srpctl/hostsim/hil.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <utility>

#include "fly.hpp"
#include "peer_link.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/loop_report.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/hostsim/output.hpp"

namespace srpctl::hostsim {
namespace {

namespace ln = srpctl::link;

std::string hex(const std::uint8_t* bytes, std::size_t n) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (std::size_t i = 0; i < n; ++i) {
    out += digits[bytes[i] >> 4];
    out += digits[bytes[i] & 0xF];
  }
  return out;
}

// The link's lane numbers are mission::Arithmetic's values (names.hpp).
static_assert(static_cast<int>(ln::Arith::kDouble) == static_cast<int>(mission::Arithmetic::float64) &&
              static_cast<int>(ln::Arith::kFloat) == static_cast<int>(mission::Arithmetic::float32) &&
              static_cast<int>(ln::Arith::kQ31) == static_cast<int>(mission::Arithmetic::q31));

std::string arith_name(ln::Arith a) { return std::string(mission::to_string(static_cast<mission::Arithmetic>(a))); }

std::string arith_list(std::uint8_t mask) {
  std::string out;
  for (const auto& [name, a] : mission::Keywords<mission::Arithmetic>::kAll)
    if ((mask & (1u << static_cast<unsigned>(a))) != 0) out += std::string(out.empty() ? "" : ", ") + std::string(name);
  return out.empty() ? "none" : out;
}

using Clock = std::chrono::steady_clock;  // CLOCK_MONOTONIC

// The peer's name in messages: the program of an exec: peer (as before addresses), else the address.
std::string peer_name(const HilOptions& o) {
  if (o.peer.kind == PeerAddress::Kind::exec) return o.peer_command.empty() ? "?" : o.peer_command.front();
  return o.peer.text;
}

// The host's end of the link: frames through the fault injector to and from the peer's channel, replies
// matched to the request by sequence number and type.
class LinkClient {
 public:
  LinkClient(const HilOptions& o, HostLinkCounters& counters)
      : options_(o), peer_(detail::open_peer_link(o)), injector_(o.faults), counters_(counters) {}

  void set_sample(long k) { injector_.set_sample(k); }
  const LinkFaultInjector& injector() const { return injector_; }

  /// Frames and sends a message; returns the frame's length on the wire (before faults).
  std::size_t send(const std::uint8_t* payload, std::size_t n) {
    std::uint8_t frame[ln::kMaxFrame];
    const std::size_t length = ln::encode_frame(payload, n, frame, sizeof frame);
    if (length == 0) throw std::logic_error("hil: a message does not fit a frame");
    const std::string bytes =
        injector_.apply(LinkDirection::tx, std::string(reinterpret_cast<const char*>(frame), length));
    ++counters_.sent;
    counters_.bytes_sent += bytes.size();
    if (!bytes.empty() &&
        !peer_->write(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), options_.timeout_ms))
      peer_gone();
    return length;
  }

  /// From now on TIMED_COMMANDs are of releases after the flight (board clock): counted after_flight, dropped.
  void flight_over() {
    flight_over_ = true;
    counters_.after_flight += static_cast<std::uint32_t>(early_.size());
    early_.clear();
  }
  /// Board clock: a TIMED_COMMAND of a later sample than the one awaited is kept for it, not dropped: the board
  /// releases on its own time and is ahead of a host that waited for a lost command.
  void keep_early_replies() { keep_early_ = true; }
  /// Whether await's last reply was one kept early (its arrival is not the time await returned it).
  bool last_was_early() const { return last_early_; }

  /// A real-time sample's request that missed its deadline: a reply to it is late, not stale.
  void missed(std::uint32_t seq) { missed_.insert(seq); }
  /// Whether a late reply came since the last call (the peer is slow, not silent).
  bool late_reply_seen() { return std::exchange(late_seen_, false); }

  /// Waits until `deadline` for the reply of type `want` to sequence number `seq`; false on timeout.
  /// An ERROR reply to `seq` is returned too (type kError).
  bool await(std::uint32_t seq, ln::Type want, std::vector<std::uint8_t>& reply, ln::Type& type,
             Clock::time_point deadline) {
    if (const auto kept = early_.find(seq); kept != early_.end()) {
      reply = std::move(kept->second);
      early_.erase(early_.begin(), std::next(kept));  // and those of samples before it, given up
      answered_.accept(seq);
      type = ln::Type::kTimedCommand;
      last_early_ = true;
      return true;
    }
    last_early_ = false;
    for (;;) {
      while (!ready_.empty()) {
        std::vector<std::uint8_t> p = std::move(ready_.front());
        ready_.erase(ready_.begin());
        ln::Header h;
        if (!ln::read_header(p.data(), p.size(), h) || h.version != ln::kVersion) {
          ++counters_.malformed;
          continue;
        }
        ++counters_.received;
        if (flight_over_ && h.type == ln::Type::kTimedCommand) {
          ++counters_.after_flight;
          continue;
        }
        const ln::SequenceFilter::Verdict v = answered_.check(h.seq);
        if (v == ln::SequenceFilter::Verdict::kRepeat) {
          ++counters_.duplicates;
          continue;
        }
        if (v == ln::SequenceFilter::Verdict::kStale || h.seq < seq) {
          if (missed_.erase(h.seq) != 0) {
            ++counters_.late;
            late_seen_ = true;
          } else {
            ++counters_.stale;
          }
          continue;
        }
        if (keep_early_ && h.seq > seq && h.type == ln::Type::kTimedCommand) {
          early_[h.seq] = std::move(p);
          continue;
        }
        if (h.seq != seq || (h.type != want && h.type != ln::Type::kError)) {
          ++counters_.unexpected;
          continue;
        }
        answered_.accept(seq);
        reply = std::move(p);
        type = h.type;
        return true;
      }
      const auto left = deadline - Clock::now();
      if (left.count() <= 0) return false;
      // Rounded up to the next millisecond (poll's unit); a reply after the deadline is the caller's to judge.
      const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
      std::uint8_t buffer[512];
      const long n = peer_->read(buffer, sizeof buffer, static_cast<int>(std::min<long long>(ms, 600000)));
      if (n < 0) peer_gone();
      counters_.bytes_received += static_cast<std::uint64_t>(n);
      for (long i = 0; i < n; ++i) take(buffer[i]);
    }
  }

 private:
  // Splits the peer's bytes into frames at the delimiters, passes each through the injector and the
  // decoder. A run without a delimiter longer than any frame goes to the decoder as it is (oversized).
  void take(std::uint8_t b) {
    if (b != 0) {
      partial_ += static_cast<char>(b);
      if (partial_.size() > 2 * ln::kMaxFrame) {
        for (const char c : partial_) decode(static_cast<std::uint8_t>(c));
        partial_.clear();
      }
      return;
    }
    if (partial_.empty()) return;  // a leading delimiter
    const std::string frame =
        injector_.apply(LinkDirection::rx, std::string(1, '\0') + partial_ + std::string(1, '\0'));
    partial_.clear();
    for (const char c : frame) decode(static_cast<std::uint8_t>(c));
  }

  void decode(std::uint8_t b) {
    if (decoder_.push(b) == ln::FrameDecoder::Event::kFrame)
      ready_.emplace_back(decoder_.payload(), decoder_.payload() + decoder_.size());
    counters_.frame = decoder_.counters();
  }

  [[noreturn]] void peer_gone() { throw HilLinkError("the peer (" + peer_name(options_) + ") " + peer_->gone(1000)); }

  const HilOptions& options_;
  std::unique_ptr<detail::PeerLink> peer_;
  LinkFaultInjector injector_;
  HostLinkCounters& counters_;
  ln::FrameDecoder decoder_;
  std::string partial_;
  std::vector<std::vector<std::uint8_t>> ready_;
  ln::SequenceFilter answered_;  // the replies accepted
  std::set<std::uint32_t> missed_;
  bool late_seen_ = false;
  bool flight_over_ = false;
  bool keep_early_ = false, last_early_ = false;
  std::map<std::uint32_t, std::vector<std::uint8_t>> early_;  // board clock: replies of later samples, by number
};

std::uint32_t next_seq(std::uint32_t& seq) { return seq++; }

// One request without a body after the last sample (RESET, BOARD_STATUS), sent up to `attempts` times and each time
// awaited for `timeout_ms`; `take(reply, type)` judges a reply (false: malformed, ask again). False when none was
// taken, and when the session's sequence numbers are used up (a session of 2^32 - 2 samples): not asked.
template <typename Take>
bool request_after_flight(LinkClient& client, const HilOptions& o, std::uint32_t& seq, long k, ln::Type request,
                          ln::Type want, HostLinkCounters& c, const Take& take) {
  if (seq == 0) return false;  // wrapped
  const std::uint32_t s = next_seq(seq);
  std::uint8_t payload[ln::kMaxPayload];
  const std::size_t n = ln::encode_empty(request, s, payload, sizeof payload);
  client.set_sample(k);
  std::vector<std::uint8_t> reply;
  ln::Type type{};
  for (int attempt = 0; attempt < o.attempts; ++attempt) {
    if (attempt > 0) ++c.retries;
    client.send(payload, n);
    if (!client.await(s, want, reply, type, Clock::now() + std::chrono::milliseconds(o.timeout_ms))) {
      ++c.timeouts;
      continue;
    }
    if (take(reply, type)) return true;
    ++c.malformed;
  }
  return false;
}

// BOARD_STATUS after the flight (docs/protocol.md): the peer's clock and what its board counted, with the samples'
// attempts and timeout. A peer that does not answer (one older than the message) leaves them unreported
// (metrics.json "board": null); the flight stands.
void board_status(LinkClient& client, const HilOptions& o, std::uint32_t& seq, long k, HilLinkReport& report) {
  (void)request_after_flight(
      client, o, seq, k, ln::Type::kBoardStatus, ln::Type::kBoardReport, report.host,
      [&](const std::vector<std::uint8_t>& reply, ln::Type type) {
        ln::BoardReport board;
        if (type != ln::Type::kBoardReport || !ln::decode_board_report(reply.data(), reply.size(), board)) return false;
        report.board = board;
        return true;
      });
}

// After a board-clocked flight: RESET stops the board's clock (docs/protocol.md), so that it stops releasing steps
// without measurements; the TIMED_COMMANDs it sent meanwhile are dropped (after_flight). A peer that does not answer
// leaves the flight as it stands.
void stop_board_clock(LinkClient& client, const HilOptions& o, std::uint32_t& seq, long k, HostLinkCounters& c) {
  client.flight_over();
  (void)request_after_flight(client, o, seq, k, ln::Type::kReset, ln::Type::kResetAck, c,
                             [](const std::vector<std::uint8_t>&, ln::Type) { return true; });
}

ln::HelloAck handshake(LinkClient& client, const HilOptions& o, ln::Arith arith, std::uint32_t period_us,
                       std::uint32_t& seq, HostLinkCounters& c) {
  const std::uint32_t s = next_seq(seq);
  std::uint8_t payload[ln::kMaxPayload];
  const std::size_t n = ln::encode_hello(s, ln::Hello{arith, period_us}, payload, sizeof payload);
  client.set_sample(-1);
  std::vector<std::uint8_t> reply;
  ln::Type type{};
  for (int attempt = 0; attempt < o.attempts; ++attempt) {
    if (attempt > 0) ++c.retries;
    client.send(payload, n);
    if (!client.await(s, ln::Type::kHelloAck, reply, type,
                      Clock::now() + std::chrono::milliseconds(o.hello_timeout_ms))) {
      ++c.timeouts;
      continue;
    }
    if (type == ln::Type::kError) {
      ln::Error e;
      if (!ln::decode_error(reply.data(), reply.size(), e)) {
        ++c.malformed;
        continue;
      }
      if (e.code == ln::ErrorCode::kArithmetic)
        throw Unsupported(std::string("--arith ") + arith_name(arith) + ": the peer image has no such tables (it has " +
                          arith_list(static_cast<std::uint8_t>(e.detail)) + ")");
      throw HilLinkError("the peer refused HELLO: error " + std::to_string(static_cast<int>(e.code)) + " (detail " +
                         std::to_string(e.detail) + "; docs/protocol.md)");
    }
    ln::HelloAck ack;
    if (!ln::decode_hello_ack(reply.data(), reply.size(), ack)) {
      ++c.malformed;
      continue;
    }
    return ack;
  }
  throw HilLinkError(
      "the peer is silent: no HELLO_ACK to " + std::to_string(o.attempts) + " HELLOs of " +
      std::to_string(o.hello_timeout_ms) + " ms each" +
      (period_us != 0 ? " (with --board-clock: a peer older than board-clocked sessions drops them)" : ""));
}

}  // namespace

Method hil_method(const mission::Mission& m) { return own_method(m); }

HilRun fly_hil(const Scenario& s, const mission::Mission& m, Method method, mission::Arithmetic a,
               const std::string& tables_sha256, const HilOptions& o) {
  const Method own = hil_method(m);
  if (method != own)
    throw Unsupported(std::string("--method ") + to_string(method) +
                      ": the peer's tables are the mission's own design, method " + to_string(own) +
                      " (docs/hostsim.md); run other methods with hostsim run");
  // HELLO is request 1, sample k request k + 2: the u32 sequence numbers do not wrap (docs/protocol.md).
  constexpr long kMostSamples = 4294967294L;  // k = 0 ... 2^32 - 3
  if (s.samples + 1 > kMostSamples)
    throw Unsupported("the horizon has " + std::to_string(s.samples + 1) + " samples; a HIL session carries at most " +
                      std::to_string(kMostSamples) +
                      " (32-bit sequence numbers, which do not wrap: docs/protocol.md): fly fewer with --steps");
  const ln::Arith arith = a == mission::Arithmetic::float64   ? ln::Arith::kDouble
                          : a == mission::Arithmetic::float32 ? ln::Arith::kFloat
                                                              : ln::Arith::kQ31;
  HilRun run;
  HilLinkReport& report = run.link;
  HostLinkCounters& c = report.host;
  report.address = o.peer.kind == PeerAddress::Kind::exec ? peer_name(o) : o.peer.text;
  LinkClient client(o, c);
  // A child process is new: HELLO is request 1. A board or a server lives on across sessions, and the
  // peer takes a HELLO with its session's sequence number for a repeat (docs/protocol.md): start at a
  // number of our own, drawn so that the session's numbers still do not wrap.
  std::uint32_t seq = 1;
  if (o.peer.kind != PeerAddress::Kind::exec) {
    const std::uint64_t room = 4294967295ULL - static_cast<std::uint64_t>(s.samples + 1);  // >= 1 (checked above)
    std::random_device entropy;
    seq = static_cast<std::uint32_t>(1 + (static_cast<std::uint64_t>(entropy()) % room));
  }
  const RealtimeOptions& rt = o.realtime;
  // The board's period in whole microseconds (HELLO's field), at least 1.
  const double board_period_s = rt.period_s > 0 ? rt.period_s : s.sample_time_s;
  if (rt.board_clock && !(board_period_s * 1e6 >= 0.5 && board_period_s * 1e6 < 4294967295.5))
    throw Unsupported("--board-clock: a period of " + std::to_string(board_period_s) +
                      " s is not 1 us to 4294 s (HELLO carries it in microseconds, docs/protocol.md)");
  const auto period_us = rt.board_clock ? static_cast<std::uint32_t>(std::llround(board_period_s * 1e6)) : 0u;
  const ln::HelloAck ack = handshake(client, o, arith, period_us, seq, c);
  report.peer_mission.assign(ack.name, ack.name_length);
  report.peer_tables_sha256 = hex(ack.tables_sha256, 32);
  const std::size_t nx = ack.nx, nd = ack.nd, nu = ack.nu, ny = ack.ny, nz = nx + nd;
  // Firmware is identified by what it flies: the SHA-256 of its tables (gaingen::tables_sha256), not of the
  // mission file, so a comment, a seed or a Monte Carlo sigma changes nothing.
  if (report.peer_tables_sha256 != tables_sha256) {
    const std::string peer_dims = std::to_string(nx) + "+" + std::to_string(nd) + " states, " + std::to_string(nu) +
                                  " inputs, " + std::to_string(ny) + " outputs";
    const std::string dims = std::to_string(s.n) + " plant states, " + std::to_string(s.nu) + " inputs, " +
                             std::to_string(s.ny) + " outputs";
    throw Unsupported(
        "the peer flies other tables than this mission's design: the peer's are of mission \"" + report.peer_mission +
        "\" (" + peer_dims + ", tables sha256 " + report.peer_tables_sha256 + "), this mission's \"" + m.mission.name +
        "\" (" + dims + ", tables sha256 " + tables_sha256 + ")" +
        (static_cast<Eigen::Index>(ny) != s.ny || static_cast<Eigen::Index>(nu) != s.nu
             ? ": the dimensions differ"
             : ": the gains, limits or Q formats differ") +
        "; rebuild the peer from this mission file (srpctl_add_mission) or give the mission it was built from");
  }
  if (static_cast<Eigen::Index>(ny) != s.ny || static_cast<Eigen::Index>(nu) != s.nu)
    throw Unsupported("the peer's tables have " + std::to_string(ny) + " outputs and " + std::to_string(nu) +
                      " inputs, the mission " + std::to_string(s.ny) + " and " + std::to_string(s.nu));
  // SI per stored unit of each estimate component, as software in the loop converts it (fly.hpp).
  std::vector<double> unit(nz, 1.0);
  if (a == mission::Arithmetic::q31) {
    const gaingen::Design d = gaingen::design(own == Method::observer_lqr ? gaingen::without_disturbance_states(m) : m);
    const gaingen::QuantizedDesign q = gaingen::quantize(d, m);
    for (std::size_t i = 0; i < nz; ++i) unit[i] = q.state_range(static_cast<Eigen::Index>(i));
  }
  detail::StepOutput last;  // the policy's command for a lost sample: the last one (zero before any)
  last.command = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nu));
  last.estimate = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(nz));
  long k = 0;
  long lost_in_row = 0;
  // Real time: sample k released at t0 + k period (absolute: no drift), its command accepted until
  // release + deadline; lock-step: each attempt waits timeout_ms, as long as it takes.
  HilTiming& timing = report.timing;
  timing.realtime = rt.enabled;
  timing.board_clock = rt.board_clock;
  timing.sample_time_s = s.sample_time_s;
  timing.period_s = rt.enabled       ? (rt.period_s > 0 ? rt.period_s : s.sample_time_s)
                    : rt.board_clock ? period_us / 1e6
                                     : 0.0;
  timing.deadline_s = rt.enabled ? (rt.deadline_s > 0 ? rt.deadline_s : timing.period_s) : 0.0;
  timing.grace_samples = rt.grace_samples;
  timing.max_overruns = rt.max_overruns;
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timing.period_s));
  const auto deadline_after =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timing.deadline_s));
  Clock::time_point t0{};
  const auto seconds = [](Clock::duration d) { return std::chrono::duration<double>(d).count(); };
  const auto sleep_until = [](Clock::time_point t) {
    // clock_nanosleep on CLOCK_MONOTONIC with an absolute time (steady_clock is CLOCK_MONOTONIC on Linux)
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(t.time_since_epoch()).count();
    timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
  };
  const auto note_command_bytes = [&](const std::vector<std::uint8_t>& reply) {
    if (timing.command_bytes != 0) return;
    std::uint8_t frame[ln::kMaxFrame];
    timing.command_bytes = ln::encode_frame(reply.data(), reply.size(), frame, sizeof frame);
  };
  // Sample k's command taken: the step's output, the counters it reports, the next sample.
  const auto take = [&](const ln::Command& cmd) -> detail::StepOutput {
    detail::StepOutput out;
    out.command.resize(static_cast<Eigen::Index>(nu));
    for (std::size_t j = 0; j < nu; ++j) out.command(static_cast<Eigen::Index>(j)) = cmd.u[j];
    out.estimate.resize(static_cast<Eigen::Index>(nz));
    for (std::size_t i = 0; i < nz; ++i) out.estimate(static_cast<Eigen::Index>(i)) = cmd.z[i] * unit[i];
    const fw::StepStatus st = fw::status_from_word(cmd.status);
    out.used = st.measurement_used;
    out.rejection = static_cast<std::uint8_t>(st.rejection);
    out.degraded = st.degraded;
    out.saturated = static_cast<std::uint32_t>(st.saturated);
    out.status_word = cmd.status;
    for (std::size_t i = 0; i < ln::kStepCounterCount; ++i) report.firmware[i] = cmd.step_counters[i];
    for (std::size_t i = 0; i < ln::kPeerCounterCount; ++i) report.peer[i] = cmd.peer_counters[i];
    last = out;
    lost_in_row = 0;
    ++k;
    return out;
  };
  // No command for sample k: the policy holds the last one; nothing was measured.
  const auto hold = [&]() -> detail::StepOutput {
    ++k;
    detail::StepOutput held = last;
    held.used = false;
    held.rejection = 0;
    held.saturated = 0;
    return held;
  };
  Clock::time_point last_command{};  // board clock: when the last TIMED_COMMAND was decoded
  if (rt.board_clock) client.keep_early_replies();
  // Board clock: MEASUREMENT k sent once, at once (the board releases it), its TIMED_COMMAND awaited for the period
  // and the timeout; none is a lost sample (hold the last command). No retry: the board answers at its release
  // whether the measurement came or not, and a repeat would come too late for it.
  const auto board_step = [&](const ln::Measurement& meas, std::uint32_t sq, const std::uint8_t* payload,
                              std::size_t n) -> detail::StepOutput {
    const Clock::time_point sent = Clock::now();
    const std::size_t wire = client.send(payload, n);
    if (timing.measurement_bytes == 0) timing.measurement_bytes = wire;
    std::vector<std::uint8_t> reply;
    ln::Type type{};
    const auto wait = period + std::chrono::milliseconds(o.timeout_ms);
    for (Clock::time_point until = sent + wait; client.await(sq, ln::Type::kTimedCommand, reply, type, until);) {
      if (type == ln::Type::kError)
        throw HilLinkError("the peer answered sample " + std::to_string(k) + " with an error");
      ln::Command cmd;
      ln::ReleaseTiming bt;
      if (!ln::decode_timed_command(reply.data(), reply.size(), cmd, bt) || cmd.k != meas.k || cmd.nu != nu ||
          cmd.n != nz) {
        ++c.malformed;
        continue;
      }
      const Clock::time_point answered = Clock::now();
      note_command_bytes(reply);
      timing.round_trip_s.push_back(seconds(answered - sent));
      // The interval between two commands received as they came (one kept early came before it was awaited).
      const bool early = client.last_was_early();
      if (k > 0 && !early && last_command != Clock::time_point{})
        timing.interval_s.push_back(seconds(answered - last_command));
      last_command = early ? Clock::time_point{} : answered;
      timing.step_s.push_back(bt.step_ns * 1e-9);
      timing.board_lateness_s.push_back(bt.lateness_ns * 1e-9);
      if (!bt.measured && timing.first_missed < 0) timing.first_missed = k;
      timing.board_withheld.resize(static_cast<std::size_t>(k) + 1);
      timing.board_withheld[static_cast<std::size_t>(k)] = !bt.measured;
      timing.board_missed = bt.missed;
      const std::uint32_t new_overruns = bt.overruns - timing.board_overruns;
      timing.board_overruns = bt.overruns;
      if (new_overruns != 0 && k >= rt.grace_samples) {
        timing.overruns += new_overruns;
        if (rt.max_overruns > 0 && timing.overruns >= rt.max_overruns)
          throw HilLinkError("halted after " + std::to_string(timing.overruns) + " board overruns (--max-overruns " +
                             std::to_string(rt.max_overruns) + "): the board's step of sample " + std::to_string(k) +
                             " ended after the next release (docs/hil.md, \"When a deadline is missed\")");
      } else if (new_overruns != 0) {
        timing.grace_misses += new_overruns;
      }
      return take(cmd);
    }
    ++c.timeouts;
    ++c.lost_samples;
    if (++lost_in_row >= o.max_lost)
      throw HilLinkError("the peer is silent: no TIMED_COMMAND for " + std::to_string(lost_in_row) +
                         " samples in a row (up to k = " + std::to_string(k) + ", " + std::to_string(o.timeout_ms) +
                         " ms after each period of the board's clock)");
    return hold();
  };
  const auto step = [&](const detail::MeasurementVector& y, const detail::MeasurementVector&,
                        bool valid) -> detail::StepOutput {
    ln::Measurement meas;
    meas.k = static_cast<std::uint32_t>(k);
    meas.valid = valid;
    meas.ny = static_cast<std::uint8_t>(ny);
    for (std::size_t i = 0; i < ny; ++i) meas.y[i] = y(static_cast<Eigen::Index>(i));
    const std::uint32_t sq = next_seq(seq);
    std::uint8_t payload[ln::kMaxPayload];
    const std::size_t n = ln::encode_measurement(sq, meas, payload, sizeof payload);
    client.set_sample(k);
    if (rt.board_clock) return board_step(meas, sq, payload, n);
    Clock::time_point release = Clock::now(), deadline = Clock::time_point::max();
    if (rt.enabled) {
      if (k == 0) t0 = Clock::now();
      release = t0 + k * period;
      sleep_until(release);
      deadline = release + deadline_after;
      timing.lateness_s.push_back(seconds(Clock::now() - release));
    }
    std::vector<std::uint8_t> reply;
    ln::Type type{};
    const Clock::time_point sent = Clock::now();
    bool asked = false;  // false: released after its deadline (the host is behind), nothing sent
    for (int attempt = 0; attempt < o.attempts && Clock::now() < deadline; ++attempt) {
      asked = true;
      if (attempt > 0) ++c.retries;
      const std::size_t wire = client.send(payload, n);
      if (timing.measurement_bytes == 0) timing.measurement_bytes = wire;
      if (!client.await(sq, ln::Type::kCommand, reply, type,
                        std::min(deadline, Clock::now() + std::chrono::milliseconds(o.timeout_ms)))) {
        ++c.timeouts;
        continue;
      }
      const Clock::time_point answered = Clock::now();
      ln::Command cmd;
      if (type == ln::Type::kError) {
        ln::Error e;
        const bool parsed = ln::decode_error(reply.data(), reply.size(), e);
        throw HilLinkError("the peer answered sample " + std::to_string(k) + " with error " +
                           (parsed ? std::to_string(static_cast<int>(e.code)) : std::string("(malformed)")));
      }
      if (!ln::decode_command(reply.data(), reply.size(), cmd) || cmd.k != meas.k || cmd.nu != nu || cmd.n != nz) {
        ++c.malformed;
        continue;
      }
      if (answered > deadline) break;  // decoded after the deadline: a miss like no reply at all
      note_command_bytes(reply);
      timing.round_trip_s.push_back(seconds(answered - sent));
      if (rt.enabled) timing.response_s.push_back(seconds(answered - release));
      return take(cmd);
    }
    if (rt.enabled) {
      // Policy as for a lost sample (hold the last command), counted as a deadline miss; a reply that comes
      // later is dropped as late, and shows the peer is slow rather than silent.
      client.missed(sq);
      ++timing.deadline_misses;
      if (k < rt.grace_samples) {
        ++timing.grace_misses;
      } else if (++timing.overruns, rt.max_overruns > 0 && timing.overruns >= rt.max_overruns) {
        std::string d;
        append_number(d, timing.deadline_s * 1e3);
        throw HilLinkError("halted after " + std::to_string(timing.overruns) + " overruns (--max-overruns " +
                           std::to_string(rt.max_overruns) + "): no command within the deadline of " + d +
                           " ms at sample " + std::to_string(k) + " (docs/hil.md, \"When a deadline is missed\")");
      }
      if (client.late_reply_seen()) lost_in_row = 0;
    } else {
      ++c.lost_samples;
    }
    if (asked && ++lost_in_row >= o.max_lost)
      throw HilLinkError("the peer is silent: no COMMAND for " + std::to_string(lost_in_row) +
                         " samples in a row (up to k = " + std::to_string(k) + ", " + std::to_string(o.attempts) +
                         " attempts of " + std::to_string(o.timeout_ms) + " ms each" +
                         (rt.enabled ? ", or until the deadline" : "") + ")");
    return hold();
  };
  run.result.method = method;
  run.result.arithmetic = a;
  run.result.gains_source = "hil peer " +
                            (o.peer.kind == PeerAddress::Kind::exec ? o.peer_command.back() : o.peer.text) + " (" +
                            report.peer_mission + ", " + arith_name(arith) + ")";
  try {
    detail::fly(s, false, static_cast<Eigen::Index>(nz), static_cast<Eigen::Index>(nd), step, run.result, {});
  } catch (HilLinkError& e) {
    report.injected = client.injector().injected();
    report.silenced = client.injector().silenced();
    e.partial = std::make_shared<const HilRun>(run);  // the rows of the samples flown before (fly appends after a step)
    throw;
  }
  try {
    if (rt.board_clock) stop_board_clock(client, o, seq, k, c);
    board_status(client, o, seq, k, report);
  } catch (const HilLinkError&) {  // the peer went away after its last command: the flight is whole, its board unread
  }
  report.injected = client.injector().injected();
  report.silenced = client.injector().silenced();
  return run;
}

std::string first_difference(const Scenario& s, const Trace& h, const Trace& r) {
  if (h.rows != r.rows)
    return "the runs have " + std::to_string(h.rows) + " and " + std::to_string(r.rows) + " samples";
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (long k = 0; k < h.rows; ++k) {
    const auto row = static_cast<std::size_t>(k);
    std::string field;
    double a = 0, b = 0;
    const auto group = [&](const char* name, const std::vector<double>& x, const std::vector<double>& y,
                           Eigen::Index width) {
      if (!field.empty() || width == 0) return;
      for (std::size_t i = 0; i < static_cast<std::size_t>(width); ++i) {
        const std::size_t at = row * static_cast<std::size_t>(width) + i;
        if (at >= x.size() || at >= y.size() || !same(x[at], y[at])) {
          field = std::string(name) + "[" + std::to_string(i) + "]";
          a = at < x.size() ? x[at] : 0.0;
          b = at < y.size() ? y[at] : 0.0;
          return;
        }
      }
    };
    const auto flags = [&](const char* name, const auto& x, const auto& y) {
      if (!field.empty() || row >= x.size() || row >= y.size() || x[row] == y[row]) return;
      field = name;
      a = static_cast<double>(x[row]);
      b = static_cast<double>(y[row]);
    };
    group("t", h.t, r.t, 1);
    group("state", h.x, r.x, h.n);
    group("estimate", h.z, r.z, h.nz);
    group("command", h.command, r.command, h.nu);
    group("applied", h.u, r.u, h.nu);
    group("measurement", h.y, r.y, h.ny);
    flags("valid", h.valid, r.valid);
    flags("used", h.used, r.used);
    flags("rejection", h.rejection, r.rejection);
    flags("degraded", h.degraded, r.degraded);
    flags("saturated", h.saturated, r.saturated);
    if (!field.empty()) {
      std::string out = "step " + std::to_string(k) + " (t = ";
      append_number(out, static_cast<double>(k) * s.sample_time_s);
      out += " s): " + field + ": hil ";
      append_number(out, a);
      out += ", sil ";
      append_number(out, b);
      return out;
    }
  }
  return "";
}

long lowest_baud(std::size_t bytes, double seconds) {
  static constexpr long kRates[] = {1200,   2400,   4800,   9600,   19200,   38400,   57600,   115200,  230400,
                                    460800, 500000, 576000, 921600, 1000000, 1500000, 2000000, 3000000, 4000000};
  for (const long b : kRates)
    if (static_cast<double>(bytes) * 10.0 / static_cast<double>(b) <= seconds) return b;
  return 0;
}

namespace {

// Nearest-rank percentiles of a sample's values [s], with the mean and a histogram of 10 bins a decade
// (edges 10^(i/10) s), only the bins that hold values: {count, min, median, p90, p99, max, mean, histogram}.
nlohmann::ordered_json distribution(std::vector<double> v) {
  nlohmann::ordered_json j;
  j["count"] = v.size();
  if (v.empty()) return j;
  std::sort(v.begin(), v.end());
  const auto rank = [&](double p) {
    const auto i = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(v.size())));
    return v[std::min(v.size(), std::max<std::size_t>(i, 1)) - 1];
  };
  double sum = 0.0;
  for (const double x : v) sum += x;
  j["min"] = v.front();
  j["median"] = rank(50);
  j["p90"] = rank(90);
  j["p99"] = rank(99);
  j["max"] = v.back();
  j["mean"] = sum / static_cast<double>(v.size());
  nlohmann::ordered_json bins = nlohmann::ordered_json::array();
  std::size_t at = 0;
  for (int e = -70; e < 30 && at < v.size(); ++e) {  // 0.1 us ... 1000 s; below and above: the end bins
    const double hi = std::pow(10.0, (e + 1) / 10.0);
    std::size_t count = 0;
    while (at < v.size() && (v[at] < hi || e == 29)) {
      ++at;
      ++count;
    }
    if (count > 0) bins.push_back({std::pow(10.0, e / 10.0), hi, count});
  }
  j["histogram"] = bins;  // [from, to, count] per bin [s]
  return j;
}

}  // namespace

std::string link_json(const HilLinkReport& r) {
  nlohmann::ordered_json j;
  const HostLinkCounters& c = r.host;
  nlohmann::ordered_json host;
  host["frames"] = c.frame.frames;
  host["empty"] = c.frame.empty;
  host["oversized"] = c.frame.oversized;
  host["truncated"] = c.frame.truncated;
  host["crc_errors"] = c.frame.crc_errors;
  host["malformed"] = c.malformed;
  host["duplicates"] = c.duplicates;
  host["stale"] = c.stale;
  host["unexpected"] = c.unexpected;
  host["sent"] = c.sent;
  host["received"] = c.received;
  host["timeouts"] = c.timeouts;
  host["retries"] = c.retries;
  host["lost_samples"] = c.lost_samples;
  host["late"] = c.late;
  host["after_flight"] = c.after_flight;
  host["bytes_sent"] = c.bytes_sent;
  host["bytes_received"] = c.bytes_received;
  j["host"] = host;
  if (r.board) {
    nlohmann::ordered_json board;
    board["core_hz"] = r.board->core_hz;
    static const char* kClock[] = {"fixed", "internal", "pll"};  // platform::ClockSource (decode_board_report checks)
    board["clock_source"] = kClock[r.board->clock_source];
    for (std::size_t i = 0; i < ln::kBoardCounterCount; ++i) board[ln::kBoardCounterNames[i]] = r.board->counters[i];
    j["board"] = board;
  } else {
    j["board"] = nullptr;
  }
  nlohmann::ordered_json peer;
  for (std::size_t i = 0; i < ln::kPeerCounterCount; ++i) peer[ln::kPeerCounterNames[i]] = r.peer[i];
  j["peer"] = peer;
  static const char* kFirmware[ln::kStepCounterCount] = {
      "steps",           "measurements_used", "flagged_invalid",    "not_finite",       "out_of_range",
      "innovation_gate", "saturated_steps",   "norm_limited_steps", "degraded_entries", "consecutive_rejections",
      "resets"};
  nlohmann::ordered_json fw;
  for (std::size_t i = 0; i < ln::kStepCounterCount; ++i) fw[kFirmware[i]] = r.firmware[i];
  j["firmware"] = fw;
  nlohmann::ordered_json injected;
  for (const LinkDirection d : {LinkDirection::tx, LinkDirection::rx}) {
    nlohmann::ordered_json dir;
    for (const LinkFault f : kAllLinkFaults)
      dir[to_string(f)] = r.injected[static_cast<std::size_t>(d)][static_cast<std::size_t>(f)];
    injected[d == LinkDirection::tx ? "tx" : "rx"] = dir;
  }
  injected["silenced"] = r.silenced;
  j["injected"] = injected;
  j["peer_mission"] = r.peer_mission;
  j["peer_tables_sha256"] = r.peer_tables_sha256;
  j["address"] = r.address;
  const HilTiming& t = r.timing;
  nlohmann::ordered_json timing;
  timing["mode"] = t.realtime ? "realtime" : t.board_clock ? "board-clock" : "lock-step";
  timing["sample_time_s"] = t.sample_time_s;
  // One exchange on the wire (framed MEASUREMENT + COMMAND) and the line it needs: 8N1, 10 bits a byte.
  const std::size_t exchange = t.measurement_bytes + t.command_bytes;
  timing["measurement_bytes"] = t.measurement_bytes;
  timing["command_bytes"] = t.command_bytes;
  timing["exchange_bytes"] = exchange;
  timing["line_time_115200_s"] = static_cast<double>(exchange) * 10.0 / 115200.0;
  timing["lowest_baud"] = lowest_baud(exchange, t.sample_time_s);
  if (t.realtime) {
    timing["period_s"] = t.period_s;
    timing["deadline_s"] = t.deadline_s;
    timing["grace_samples"] = t.grace_samples;
    timing["max_overruns"] = t.max_overruns;
    timing["deadline_misses"] = t.deadline_misses;
    timing["grace_misses"] = t.grace_misses;
    timing["overruns"] = t.overruns;
  }
  if (t.board_clock) {
    timing["period_s"] = t.period_s;
    timing["grace_samples"] = t.grace_samples;
    timing["max_overruns"] = t.max_overruns;
    timing["board_overruns"] = t.board_overruns;  // the board's count, the grace period's included
    timing["overruns"] = t.overruns;              // after the grace period
    timing["grace_overruns"] = t.grace_misses;
    timing["board_missed"] = t.board_missed;
    timing["first_missed"] = t.first_missed >= 0 ? nlohmann::ordered_json(t.first_missed) : nlohmann::ordered_json();
    timing["step_s"] = distribution(t.step_s);
    timing["board_lateness_s"] = distribution(t.board_lateness_s);
    timing["interval_s"] = distribution(t.interval_s);
  }
  timing["round_trip_s"] = distribution(t.round_trip_s);
  if (t.realtime) {
    timing["response_s"] = distribution(t.response_s);
    timing["release_lateness_s"] = distribution(t.lateness_s);
  }
  j["timing"] = timing;
  return j.dump(2);
}

}  // namespace srpctl::hostsim
