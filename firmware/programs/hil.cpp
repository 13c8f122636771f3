// The HIL peer (docs/protocol.md): one mission's firmware step behind the link, every emitted
// arithmetic compiled in (the generated header's Lanes), the one to fly chosen by the host's HELLO.
// Compiled once per mission (srpctl_add_mission): "srpctl/mission.hpp" names the mission's generated
// header as srpctl::mission. HELLO_ACK reports the mission's name and the SHA-256 of its tables
// (kTablesSha256), which hostsim matches. The link is platform::link_* (the board's: stdin/stdout on Linux, a UART on
// the bare-metal boards); nothing else is written to it. A flight image (srpctl_target_program FLIGHT): it brings up
// the board's clocks (board_init), measures every step against its deadline on the board's tick clock and counts a
// step that ends after it (board.hpp), and reports the clock and the board's counters on BOARD_STATUS. Runs until
// the input ends (Linux; exit status 0) or forever (bare metal: the host ends the emulator).
//
// Two kinds of session (docs/protocol.md, "Board-clocked sessions"): lock-step, a step per MEASUREMENT, its
// deadline the mission's sample time after it; board-clocked (HELLO with a period), the board's clock releasing
// step k at t0 + k period, t0 the first MEASUREMENT's arrival, each step with the MEASUREMENT of its sample if it
// came by then and without one (propagation) if not, answered with a TIMED_COMMAND that carries the step's execution
// time, its start's lateness and the session's overruns and missed measurements.
//
// Per message (docs/protocol.md, "The peer"):
//   HELLO        a new session (fresh controller, expect k = 0) unless it repeats the session's HELLO;
//                HELLO_ACK, or ERROR when the version or the arithmetic is not served;
//   MEASUREMENT  seq == last: the cached reply again, no step (a duplicate or the host's retry);
//                seq < last: dropped (stale, reordered); new, lock-step: the steps k_expected .. k-1 that never
//                arrived run without a measurement (valid = false: propagation, as designed), then
//                step k, COMMAND; board-clocked: a new one kept for its release (dropped as stale when its release
//                has passed; the first one starts the clock), a repeat dropped (duplicates);
//   RESET        controller reset() (and the guidance's, a retargeted arc forgotten), expect k = 0, the board's
//                clock stopped until the next MEASUREMENT, RESET_ACK (cached like a COMMAND);
//   BOARD_STATUS BOARD_REPORT: the clock board_init() brought up and the board's counters (cached like a COMMAND
//                within a session; before HELLO too, uncached);
//   anything else counted and ignored. Bad frames are counted by the decoder and skipped.
#include <cstddef>
#include <cstdint>
#include <utility>

#include "mission_step.hpp"
#include "srpctl/firmware/controller.hpp"
#include "srpctl/firmware/lanes.hpp"
#include "srpctl/link/messages.hpp"
#include "srpctl/mission.hpp"
#include "srpctl/platform/board.hpp"
#include "srpctl/platform/link_transport.hpp"

namespace {

namespace gains = srpctl::mission;
namespace link = srpctl::link;
namespace platform = srpctl::platform;
using srpctl::fw::Vec;
using srpctl::mission_step::step_measured;

constexpr std::size_t NX = gains::kPlantStates;
constexpr std::size_t ND = gains::kDisturbanceStates;
constexpr std::size_t NU = gains::kInputs;
constexpr std::size_t NY = gains::kOutputs;
static_assert(NY <= link::kMaxOutputs && NU <= link::kMaxInputs && NX + ND <= link::kMaxStates,
              "hil: the mission's dimensions exceed the protocol's limits (docs/protocol.md)");

constexpr int hex_digit(char c) { return c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10 : -1; }

// The tables' SHA-256 as 32 bytes, from the generated header's 64 hex digits.
struct Sha256 {
  std::uint8_t bytes[32] = {};
  constexpr explicit Sha256(const char (&hex)[65]) {
    for (std::size_t i = 0; i < 32; ++i)
      bytes[i] = static_cast<std::uint8_t>(hex_digit(hex[2 * i]) * 16 + hex_digit(hex[2 * i + 1]));
  }
};
static_assert(sizeof gains::kTablesSha256 == 65 && hex_digit(gains::kTablesSha256[0]) >= 0,
              "kTablesSha256: 64 lower-case hex digits");
constexpr Sha256 kSha{gains::kTablesSha256};

// One step of a lane's controller, its command, estimate (stored units) and counters into `out`.
template <typename Controller>
std::uint32_t step_lane(Controller& controller, srpctl::mission_step::Guidance& guidance, std::uint32_t k,
                        const Vec<double, NY>& y, bool valid, link::Command& out) {
  Vec<double, NU> u{};
  const srpctl::fw::StepStatus status = step_measured(controller, guidance, k, y, valid, u);
  for (std::size_t j = 0; j < NU; ++j) out.u[j] = u[j];
  const auto& z = controller.estimate();
  for (std::size_t i = 0; i < NX + ND; ++i) out.z[i] = srpctl::fw::to_double(z[i]);  // stored units
  const srpctl::fw::StepCounters& c = controller.counters();
  std::size_t i = 0;  // link version 1 carries the first kStepCounterCount (docs/protocol.md)
  srpctl::fw::for_each_counter(c, [&](std::uint32_t v) {
    if (i < link::kStepCounterCount) out.step_counters[i++] = v;
  });
  return srpctl::fw::status_word(status);
}

class Peer {
 public:
  void run() {
    clock_ = platform::board_init();  // reported on BOARD_STATUS
    platform::link_open();
    platform::sample_timer_start(kSamplePeriodUs);
    std::uint8_t input[64];
    for (;;) {
      const long n = platform::link_read(input, sizeof input, armed_ ? release_ : platform::kNoDeadline);
      if (n < 0) return;
      for (long i = 0; i < n; ++i) {
        if (decoder_.push(input[i]) == link::FrameDecoder::Event::kFrame) handle(decoder_.payload(), decoder_.size());
      }
      if (armed_ && platform::clock_ticks() >= release_) release();
    }
  }

 private:
  static_assert(gains::kSampleTime_s > 0.0 && gains::kSampleTime_s < 4294.0, "the sample timer's period in us");
  static constexpr auto kSamplePeriodUs = static_cast<std::uint32_t>(gains::kSampleTime_s * 1e6);
  using Lanes = gains::Lanes;
  static constexpr std::uint8_t kArithMask = Lanes::kMask;
  static_assert(static_cast<unsigned>(link::Arith::kDouble) == static_cast<unsigned>(srpctl::fw::Arithmetic::kDouble) &&
                    static_cast<unsigned>(link::Arith::kFloat) ==
                        static_cast<unsigned>(srpctl::fw::Arithmetic::kFloat) &&
                    static_cast<unsigned>(link::Arith::kQ31) == static_cast<unsigned>(srpctl::fw::Arithmetic::kQ31),
                "the link numbers the arithmetics as fw::Arithmetic");

  static srpctl::fw::Arithmetic arithmetic(link::Arith a) { return static_cast<srpctl::fw::Arithmetic>(a); }

  void handle(const std::uint8_t* p, std::size_t n) {
    link::Header h;
    if (!link::read_header(p, n, h)) {
      ++counters_.malformed;
      return;
    }
    if (h.version != link::kVersion) {
      send_error(h.seq, link::ErrorCode::kBadVersion, link::kVersion);
      return;
    }
    switch (h.type) {
      case link::Type::kHello:
        hello(h.seq, p, n);
        break;
      case link::Type::kMeasurement:
        measurement(h.seq, p, n);
        break;
      case link::Type::kReset:
        reset(h.seq, n);
        break;
      case link::Type::kBoardStatus:
        board_status(h.seq, n);
        break;
      default:
        ++counters_.unexpected;
        break;
    }
  }

  void hello(std::uint32_t seq, const std::uint8_t* p, std::size_t n) {
    link::Hello m;
    if (!link::decode_hello(p, n, m)) {
      ++counters_.malformed;
      return;
    }
    const auto a = static_cast<std::uint8_t>(m.arith);
    if ((kArithMask & (1u << a)) == 0) {
      send_error(seq, link::ErrorCode::kArithmetic, kArithMask);
      return;
    }
    const bool repeat = session_ && seq == hello_seq_ && m.arith == arith_ && m.period_us == period_us_;
    if (!repeat) {  // a new session
      session_ = true;
      hello_seq_ = seq;
      arith_ = m.arith;
      period_us_ = m.period_us;
      period_ticks_ = static_cast<std::uint64_t>(m.period_us) * platform::clock_ticks_per_us();
      platform::sample_timer_start(m.period_us != 0 ? m.period_us : kSamplePeriodUs);
      overruns_ = 0;
      missed_ = 0;
      sequence_.clear();
      stop_clock();
      restart();
    }
    link::HelloAck ack;
    ack.arith_mask = kArithMask;
    ack.nx = static_cast<std::uint8_t>(NX);
    ack.nd = static_cast<std::uint8_t>(ND);
    ack.nu = static_cast<std::uint8_t>(NU);
    ack.ny = static_cast<std::uint8_t>(NY);
    for (std::size_t i = 0; i < 32; ++i) ack.tables_sha256[i] = kSha.bytes[i];
    const char* name = gains::kMissionName;
    while (name[ack.name_length] != '\0' && ack.name_length < link::kMaxName) {
      ack.name[ack.name_length] = name[ack.name_length];
      ++ack.name_length;
    }
    std::uint8_t payload[link::kMaxPayload];
    send(payload, link::encode_hello_ack(seq, ack, payload, sizeof payload), false);
  }

  // Sequence rules shared by MEASUREMENT and RESET. True when the message is new and must be served.
  bool fresh(std::uint32_t seq) {
    switch (sequence_.check(seq)) {
      case link::SequenceFilter::Verdict::kRepeat:
        ++counters_.duplicates;
        platform::link_write(cached_, cached_length_);
        return false;
      case link::SequenceFilter::Verdict::kStale:
        ++counters_.stale;
        return false;
      case link::SequenceFilter::Verdict::kNew:
        break;
    }
    return true;
  }

  void measurement(std::uint32_t seq, const std::uint8_t* p, std::size_t n) {
    link::Measurement m;
    if (!link::decode_measurement(p, n, m)) {
      ++counters_.malformed;
      return;
    }
    if (!session_) {
      send_error(seq, link::ErrorCode::kNotReady, 0);
      return;
    }
    if (m.ny != NY) {
      send_error(seq, link::ErrorCode::kDimensions, static_cast<std::uint32_t>(NY));
      return;
    }
    if (period_us_ != 0) {
      keep_for_release(seq, m);
      return;
    }
    if (!fresh(seq)) return;
    if (m.k < expected_k_) {  // a new sequence number for a sample already stepped: not ours to redo
      ++counters_.unexpected;
      return;
    }
    link::Command c;
    Vec<double, NY> y{};
    while (expected_k_ < m.k) {  // the measurements that never arrived: propagate without correction
      step(expected_k_, y, false, c);
      ++counters_.gap_steps;
      ++expected_k_;
    }
    for (std::size_t i = 0; i < NY; ++i) y[i] = m.y[i];
    platform::step_begin();
    c.status = step(m.k, y, m.valid, c);
    (void)platform::step_end();  // an overrun is counted in board_counters()
    c.k = m.k;
    c.nu = static_cast<std::uint8_t>(NU);
    c.n = static_cast<std::uint8_t>(NX + ND);
    expected_k_ = m.k + 1;
    sequence_.accept(seq);
    counters_.frame = decoder_.counters();
    link::pack_peer_counters(counters_, c.peer_counters);
    std::uint8_t payload[link::kMaxPayload];
    send(payload, link::encode_command(seq, c, payload, sizeof payload), true);
  }

  void reset(std::uint32_t seq, std::size_t n) {
    if (!link::decode_empty(n)) {
      ++counters_.malformed;
      return;
    }
    if (!session_) {
      send_error(seq, link::ErrorCode::kNotReady, 0);
      return;
    }
    if (!fresh(seq)) return;
    (void)Lanes::with(arithmetic(arith_), controllers_, [](auto& controller) { controller.reset(); });
    guidance_.clear();
    stop_clock();
    sequence_.accept(seq);
    std::uint8_t payload[link::kMaxPayload];
    send(payload, link::encode_empty(link::Type::kResetAck, seq, payload, sizeof payload), true);
  }

  // Board-clocked: a MEASUREMENT waits for the release of its sample. The first one after HELLO or RESET starts the
  // clock, placed so that its own sample is released now (the samples before it, lost on the way, are then due
  // too and step without a measurement). A repeat is dropped (the reply comes at the release, not on request).
  void keep_for_release(std::uint32_t seq, const link::Measurement& m) {
    switch (sequence_.check(seq)) {
      case link::SequenceFilter::Verdict::kRepeat:
        ++counters_.duplicates;
        return;
      case link::SequenceFilter::Verdict::kStale:
        ++counters_.stale;
        return;
      case link::SequenceFilter::Verdict::kNew:
        break;
    }
    sequence_.accept(seq);
    if (armed_ && m.k < release_k_) {  // its release has passed: that step ran without it
      ++counters_.stale;
      return;
    }
    if (!armed_) {
      const std::uint64_t now = platform::clock_ticks(), before = static_cast<std::uint64_t>(m.k) * period_ticks_;
      release_ = now > before ? now - before : 0u;
      release_k_ = 0;
      armed_ = true;
    }
    pending_ = m;
    have_pending_ = true;
  }

  // Board-clocked: the step of release release_k_, at or after release_ (board ticks), and its TIMED_COMMAND.
  void release() {
    const std::uint32_t k = release_k_;
    const bool measured = have_pending_ && pending_.k == k;
    if (have_pending_ && pending_.k <= k) have_pending_ = false;  // used, or older than this release
    Vec<double, NY> y{};
    if (measured)
      for (std::size_t i = 0; i < NY; ++i) y[i] = pending_.y[i];
    else
      ++missed_;
    link::Command c;
    platform::step_begin(release_);
    c.status = step(k, y, measured && pending_.valid, c);
    const platform::StepTiming t = platform::step_end();
    if (t.overrun) ++overruns_;
    c.k = k;
    c.nu = static_cast<std::uint8_t>(NU);
    c.n = static_cast<std::uint8_t>(NX + ND);
    expected_k_ = k + 1;
    counters_.frame = decoder_.counters();
    link::pack_peer_counters(counters_, c.peer_counters);
    link::ReleaseTiming timing;
    timing.measured = measured;
    timing.step_ns = platform::ticks_to_ns(t.end - t.begin);
    timing.lateness_ns = platform::ticks_to_ns(t.begin - release_);
    timing.overruns = overruns_;
    timing.missed = missed_;
    std::uint8_t payload[link::kMaxPayload];
    // The number the host gives sample k's MEASUREMENT (docs/protocol.md): the reply is sample k's, arrived or not.
    // Not cached: a repeated MEASUREMENT gets no reply in this session, and RESET's or BOARD_STATUS's must stay.
    send(payload, link::encode_timed_command(hello_seq_ + 1u + k, c, timing, payload, sizeof payload), false);
    release_ += period_ticks_;
    ++release_k_;
  }

  void stop_clock() {
    armed_ = false;
    have_pending_ = false;
    expected_k_ = 0;
  }

  void board_status(std::uint32_t seq, std::size_t n) {
    if (!link::decode_empty(n)) {
      ++counters_.malformed;
      return;
    }
    if (session_) {
      if (!fresh(seq)) return;
      sequence_.accept(seq);
    }
    link::BoardReport r;
    r.core_hz = clock_.core_hz;
    r.clock_source = static_cast<std::uint8_t>(clock_.source);
    const platform::BoardCounters b = platform::board_counters();
    const std::uint32_t counters[link::kBoardCounterCount] = {b.timer_overruns, b.uart_overruns, b.uart_framing,
                                                              b.uart_noise};
    for (std::size_t i = 0; i < link::kBoardCounterCount; ++i) r.counters[i] = counters[i];
    std::uint8_t payload[link::kMaxPayload];
    send(payload, link::encode_board_report(seq, r, payload, sizeof payload), session_);
  }

  // The session's arithmetic is one the peer serves (hello() refuses the others).
  std::uint32_t step(std::uint32_t k, const Vec<double, NY>& y, bool valid, link::Command& c) {
    std::uint32_t status = 0;
    (void)Lanes::with(arithmetic(arith_), controllers_,
                      [&](auto& controller) { status = step_lane(controller, guidance_, k, y, valid, c); });
    return status;
  }

  void restart() {
    controllers_ = Lanes::make();
    guidance_.clear();
  }

  void send_error(std::uint32_t seq, link::ErrorCode code, std::uint32_t detail) {
    std::uint8_t payload[link::kMaxPayload];
    send(payload, link::encode_error(seq, link::Error{code, detail}, payload, sizeof payload), false);
  }

  // Frames and writes one message; `cache`: kept as the reply to a repeat of its sequence number.
  void send(const std::uint8_t* payload, std::size_t n, bool cache) {
    std::uint8_t frame[link::kMaxFrame];
    const std::size_t length = link::encode_frame(payload, n, frame, sizeof frame);
    if (length == 0) return;  // cannot happen: every message of version 1 fits (static limits above)
    if (cache) {
      for (std::size_t i = 0; i < length; ++i) cached_[i] = frame[i];
      cached_length_ = length;
    }
    platform::link_write(frame, length);
  }

  platform::Clock clock_{};
  link::FrameDecoder decoder_;
  link::PeerCounters counters_{};  // .frame is filled from the decoder's when a COMMAND is sent
  Lanes::Controllers controllers_ = Lanes::make();
  srpctl::mission_step::Guidance guidance_;  // the lanes' guidance between samples (a retargeted arc)
  bool session_ = false;
  std::uint32_t hello_seq_ = 0;
  link::Arith arith_ = link::Arith::kDouble;
  link::SequenceFilter sequence_;  // MEASUREMENT and RESET of the session
  std::uint32_t expected_k_ = 0;
  // Board-clocked sessions (period_us_ > 0): the clock runs once armed, the next release at release_ [ticks].
  std::uint32_t period_us_ = 0;
  std::uint64_t period_ticks_ = 0;
  bool armed_ = false;
  std::uint64_t release_ = 0;
  std::uint32_t release_k_ = 0;
  link::Measurement pending_{};  // the last MEASUREMENT kept for its release
  bool have_pending_ = false;
  std::uint32_t overruns_ = 0, missed_ = 0;
  std::uint8_t cached_[link::kMaxFrame] = {};
  std::size_t cached_length_ = 0;
};

Peer g_peer;  // static storage: the peer's buffers and controllers are not on the (small) bare-metal stack

}  // namespace

int main() {
  g_peer.run();
  return 0;
}
