// The HIL link (docs/protocol.md): CRC-32 and COBS against published vectors, frames through every
// fault the decoder must survive (one test each), the sequence rule, and the messages' byte layout.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "srpctl/link/messages.hpp"

namespace ln = srpctl::link;
using Bytes = std::vector<std::uint8_t>;

namespace {

Bytes cobs(const Bytes& in) {
  Bytes out(ln::cobs_max_encoded(in.size()));
  out.resize(ln::cobs_encode(in.data(), in.size(), out.data(), out.size()));
  return out;
}

Bytes uncobs(const Bytes& in, ln::CobsStatus expected = ln::CobsStatus::kOk) {
  Bytes out(in.size() + 1);
  std::size_t n = 0;
  REQUIRE(ln::cobs_decode(in.data(), in.size(), out.data(), out.size(), n) == expected);
  out.resize(n);
  return out;
}

Bytes range(int first, int last) {  // first .. last inclusive
  Bytes b;
  for (int v = first; v <= last; ++v) b.push_back(static_cast<std::uint8_t>(v));
  return b;
}

Bytes concat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Bytes frame_of(const Bytes& payload) {
  Bytes f(ln::kMaxFrame);
  f.resize(ln::encode_frame(payload.data(), payload.size(), f.data(), f.size()));
  REQUIRE(!f.empty());
  return f;
}

// Feeds bytes to a decoder; returns the payloads delivered.
std::vector<Bytes> feed(ln::FrameDecoder& d, const Bytes& bytes) {
  std::vector<Bytes> out;
  for (const std::uint8_t b : bytes)
    if (d.push(b) == ln::FrameDecoder::Event::kFrame) out.emplace_back(d.payload(), d.payload() + d.size());
  return out;
}

Bytes measurement_payload(std::uint32_t seq, std::uint32_t k) {
  ln::Measurement m;
  m.k = k;
  m.valid = true;
  m.ny = 2;
  m.y[0] = 1.5;
  m.y[1] = -0.0;
  Bytes p(ln::kMaxPayload);
  p.resize(ln::encode_measurement(seq, m, p.data(), p.size()));
  return p;
}

}  // namespace

TEST_CASE("crc32 gives the published check value of 123456789") {
  const char* text = "123456789";
  CHECK(ln::crc32(reinterpret_cast<const std::uint8_t*>(text), 9) == 0xCBF43926u);
  CHECK(ln::crc32(nullptr, 0) == 0u);
  // Continued in two parts it is the same CRC.
  const auto* p = reinterpret_cast<const std::uint8_t*>(text);
  CHECK(ln::crc32_update(ln::crc32(p, 4), p + 4, 5) == 0xCBF43926u);
  // "The quick brown fox jumps over the lazy dog": 0x414FA339 (zlib, IEEE 802.3).
  const char* fox = "The quick brown fox jumps over the lazy dog";
  CHECK(ln::crc32(reinterpret_cast<const std::uint8_t*>(fox), std::strlen(fox)) == 0x414FA339u);
}

TEST_CASE("cobs encodes the published examples of Cheshire and Baker") {
  // The examples of the COBS article's table (Wikipedia, after Cheshire & Baker 1999).
  CHECK(cobs({0x00}) == Bytes{0x01, 0x01});
  CHECK(cobs({0x00, 0x00}) == Bytes{0x01, 0x01, 0x01});
  CHECK(cobs({0x00, 0x11, 0x00}) == Bytes{0x01, 0x02, 0x11, 0x01});
  CHECK(cobs({0x11, 0x22, 0x00, 0x33}) == Bytes{0x03, 0x11, 0x22, 0x02, 0x33});
  CHECK(cobs({0x11, 0x22, 0x33, 0x44}) == Bytes{0x05, 0x11, 0x22, 0x33, 0x44});
  CHECK(cobs({0x11, 0x00, 0x00, 0x00}) == Bytes{0x02, 0x11, 0x01, 0x01, 0x01});
  CHECK(cobs(range(0x01, 0xFE)) == concat({{0xFF}, range(0x01, 0xFE)}));
  CHECK(cobs(range(0x00, 0xFE)) == concat({{0x01, 0xFF}, range(0x01, 0xFE)}));
  CHECK(cobs(range(0x01, 0xFF)) == concat({{0xFF}, range(0x01, 0xFE), {0x02, 0xFF}}));
  CHECK(cobs(concat({range(0x02, 0xFF), {0x00}})) == concat({{0xFF}, range(0x02, 0xFF), {0x01, 0x01}}));
  CHECK(cobs(concat({range(0x03, 0xFF), {0x00, 0x01}})) == concat({{0xFE}, range(0x03, 0xFF), {0x02, 0x01}}));
  CHECK(cobs({}) == Bytes{0x01});
}

TEST_CASE("cobs decodes what it encodes for every length up to 600 and every zero pattern tried") {
  for (std::size_t n = 0; n <= 600; ++n) {
    for (int pattern = 0; pattern < 4; ++pattern) {
      Bytes in(n);
      for (std::size_t i = 0; i < n; ++i)
        in[i] = pattern == 0 ? 0
                : pattern == 1
                    ? static_cast<std::uint8_t>(1 + i % 255)
                    : static_cast<std::uint8_t>((i * 37 + static_cast<std::size_t>(pattern)) % 7 == 0 ? 0 : i);
      const Bytes e = cobs(in);
      REQUIRE(e.size() <= ln::cobs_max_encoded(n));
      for (const std::uint8_t b : e) REQUIRE(b != 0);
      REQUIRE(uncobs(e) == in);
    }
  }
}

TEST_CASE("cobs refuses a zero byte, a missing tail and a full output") {
  uncobs({0x03, 0x11, 0x00}, ln::CobsStatus::kZeroByte);
  uncobs({0x05, 0x11, 0x22}, ln::CobsStatus::kTruncated);
  std::uint8_t out[1];
  std::size_t n = 0;
  const std::uint8_t in[] = {0x03, 0x11, 0x22};
  CHECK(ln::cobs_decode(in, 3, out, 1, n) == ln::CobsStatus::kTooLong);
  std::uint8_t small[2];
  CHECK(ln::cobs_encode(in, 3, small, 2) == 0);
}

TEST_CASE("a frame is delimited, COBS-encoded and carries the payload's CRC-32 little-endian") {
  const Bytes payload{0x01, 0x00, 0x02};
  const Bytes f = frame_of(payload);
  REQUIRE(f.front() == 0x00);
  REQUIRE(f.back() == 0x00);
  const Bytes block = uncobs(Bytes(f.begin() + 1, f.end() - 1));
  REQUIRE(block.size() == payload.size() + 4);
  const std::uint32_t crc = ln::crc32(payload.data(), payload.size());
  for (std::size_t i = 0; i < 4; ++i) CHECK(block[payload.size() + i] == static_cast<std::uint8_t>(crc >> (8 * i)));
  ln::FrameDecoder d;
  const auto got = feed(d, f);
  REQUIRE(got.size() == 1);
  CHECK(got[0] == payload);
  CHECK(d.counters().frames == 1);
  CHECK(d.counters().errors() == 0);
}

TEST_CASE("frame decoder rejects a corrupted byte by its CRC and delivers the next frame") {
  const Bytes good = frame_of(measurement_payload(2, 1));
  for (std::size_t at = 1; at + 1 < good.size(); ++at) {
    for (int bit = 0; bit < 8; ++bit) {
      Bytes bad = frame_of(measurement_payload(1, 0));
      bad[at] = static_cast<std::uint8_t>(bad[at] ^ (1u << bit));
      ln::FrameDecoder d;
      const auto got = feed(d, concat({bad, good}));
      // A flipped bit never yields a wrong payload: the corrupted frame is rejected (CRC, COBS or split
      // in two at a new zero), the next one is delivered.
      REQUIRE(got.size() == 1);
      REQUIRE(got[0] == measurement_payload(2, 1));
      REQUIRE(d.counters().errors() >= 1);
    }
  }
  // A data byte (not a COBS code byte) changed for another non-zero one: the CRC tells.
  ln::FrameDecoder d;
  Bytes bad = frame_of({'A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'});
  REQUIRE(bad[2] == 'A');  // bad[1] is the first run's code byte
  bad[2] = 'B';
  CHECK(feed(d, bad).empty());
  CHECK(d.counters().crc_errors == 1);
}

TEST_CASE("frame decoder counts a truncated frame and resynchronizes at the next delimiter") {
  const Bytes full = frame_of(measurement_payload(1, 0));
  ln::FrameDecoder d;
  const Bytes cut(full.begin(), full.begin() + 4);  // 0x00 and three encoded bytes, then the next frame's 0x00
  const auto got = feed(d, concat({cut, frame_of(measurement_payload(2, 1))}));
  REQUIRE(got.size() == 1);
  CHECK(got[0] == measurement_payload(2, 1));
  CHECK(d.counters().truncated + d.counters().crc_errors == 1);
  // Shorter than a CRC: truncated.
  ln::FrameDecoder e;
  feed(e, {0x00, 0x03, 0x11, 0x22, 0x00});
  CHECK(e.counters().truncated == 1);
}

TEST_CASE("frame decoder discards an oversized frame up to its delimiter") {
  Bytes junk(ln::kMaxEncoded + 100, 0x55);
  ln::FrameDecoder d;
  const auto got = feed(d, concat({{0x00}, junk, frame_of(measurement_payload(2, 1))}));
  REQUIRE(got.size() == 1);
  CHECK(got[0] == measurement_payload(2, 1));
  CHECK(d.counters().oversized == 1);
  // The largest payload fits; one byte more is refused by the encoder.
  Bytes big(ln::kMaxPayload, 0xAB);
  ln::FrameDecoder e;
  CHECK(feed(e, frame_of(big)).size() == 1);
  Bytes too_big(ln::kMaxPayload + 1, 0xAB);
  Bytes out(ln::kMaxFrame);
  CHECK(ln::encode_frame(too_big.data(), too_big.size(), out.data(), out.size()) == 0);
}

TEST_CASE("frame decoder delivers a duplicated frame twice and the sequence rule calls the second a repeat") {
  const Bytes f = frame_of(measurement_payload(7, 3));
  ln::FrameDecoder d;
  const auto got = feed(d, concat({f, f}));
  REQUIRE(got.size() == 2);
  ln::SequenceFilter s;
  ln::Header h;
  REQUIRE(ln::read_header(got[0].data(), got[0].size(), h));
  REQUIRE(s.check(h.seq) == ln::SequenceFilter::Verdict::kNew);
  s.accept(h.seq);
  REQUIRE(ln::read_header(got[1].data(), got[1].size(), h));
  CHECK(s.check(h.seq) == ln::SequenceFilter::Verdict::kRepeat);
}

TEST_CASE("the sequence rule drops a reordered frame as stale") {
  ln::SequenceFilter s;
  s.accept(5);
  s.accept(6);  // 6 overtook 5's retry
  CHECK(s.check(5) == ln::SequenceFilter::Verdict::kStale);
  CHECK(s.check(6) == ln::SequenceFilter::Verdict::kRepeat);
  CHECK(s.check(7) == ln::SequenceFilter::Verdict::kNew);
  s.clear();
  CHECK(s.check(1) == ln::SequenceFilter::Verdict::kNew);
}

TEST_CASE("sequence numbers do not wrap: after 4294967295 the wrapped 0 is stale") {
  // docs/protocol.md: a session carries at most 2^32 - 1 requests (hostsim hil refuses longer horizons).
  ln::SequenceFilter s;
  s.accept(4294967294u);
  CHECK(s.check(4294967295u) == ln::SequenceFilter::Verdict::kNew);
  s.accept(4294967295u);
  CHECK(s.check(4294967295u) == ln::SequenceFilter::Verdict::kRepeat);
  CHECK(s.check(0u) == ln::SequenceFilter::Verdict::kStale);
  CHECK(s.check(1u) == ln::SequenceFilter::Verdict::kStale);
  s.clear();  // a new session (HELLO): numbering starts again
  CHECK(s.check(1u) == ln::SequenceFilter::Verdict::kNew);
}

TEST_CASE("a dropped frame leaves a gap in k that the next measurement shows") {
  ln::FrameDecoder d;
  // k = 4 never arrives: the decoder sees k = 3, then k = 5 (the peer steps k = 4 without a measurement).
  const auto got = feed(d, concat({frame_of(measurement_payload(4, 3)), frame_of(measurement_payload(6, 5))}));
  REQUIRE(got.size() == 2);
  ln::Measurement a, b;
  REQUIRE(ln::decode_measurement(got[0].data(), got[0].size(), a));
  REQUIRE(ln::decode_measurement(got[1].data(), got[1].size(), b));
  CHECK(b.k - a.k - 1 == 1u);
  CHECK(d.counters().errors() == 0);
}

TEST_CASE("frame decoder survives garbage between frames") {
  Bytes garbage;
  for (int i = 0; i < 300; ++i) garbage.push_back(static_cast<std::uint8_t>((i * 91 + 7) % 256));  // zeros included
  ln::FrameDecoder d;
  const auto got = feed(d, concat({frame_of(measurement_payload(1, 0)), garbage, frame_of(measurement_payload(2, 1))}));
  REQUIRE(got.size() == 2);
  CHECK(got[0] == measurement_payload(1, 0));
  CHECK(got[1] == measurement_payload(2, 1));
  CHECK(d.counters().errors() >= 1);
}

TEST_CASE("frame decoder ignores empty frames") {
  ln::FrameDecoder d;
  const auto got = feed(d, concat({{0x00, 0x00, 0x00}, frame_of(measurement_payload(1, 0)), {0x00, 0x00}}));
  REQUIRE(got.size() == 1);
  CHECK(d.counters().errors() == 0);
  CHECK(d.counters().empty >= 3);
}

// docs/firmware.md, "The counters at the top of their range": each counter is a uint32 counted modulo 2^32, so
// 4294967295 is followed by 0, and the events between two readings are their difference in uint32 arithmetic.
TEST_CASE("every frame decoder counter wraps from 4294967295 to 0, the difference of two readings still exact") {
  constexpr std::uint32_t top = 0xFFFFFFFFu;
  ln::FrameDecoder d;
  d.resume_counters({top, top, top, top, top});
  const ln::FrameCounters before = d.counters();
  Bytes good = frame_of(measurement_payload(1, 0));
  good.erase(good.begin());  // the leading delimiter: the decoder sits after one already
  Bytes corrupted = good;
  corrupted[3] ^= 0x40;
  const Bytes oversized = concat({Bytes(ln::kMaxEncoded + 1, 0x11), {0x00}});
  const Bytes truncated = {0x05, 0x01, 0x00};  // the code announces 4 bytes, 1 follows
  CHECK(feed(d, concat({{0x00}, good, corrupted, oversized, truncated})).size() == 1);
  const ln::FrameCounters after = d.counters();
  CHECK(after.frames == 0u);
  CHECK(after.empty == 0u);
  CHECK(after.crc_errors == 0u);
  CHECK(after.oversized == 0u);
  CHECK(after.truncated == 0u);
  CHECK(static_cast<std::uint32_t>(after.errors() - before.errors()) == 3u);  // errors() is a uint32 sum too
  feed(d, good);
  CHECK(static_cast<std::uint32_t>(d.counters().frames - before.frames) == 2u);
}

TEST_CASE("the peer's counters at the top of their range and at 0 cross the wire exactly, in wire order") {
  ln::PeerCounters c;
  c.frame = {0xFFFFFFFFu, 0u, 0xFFFFFFFEu, 1u, 0x80000000u};
  c.malformed = 0xFFFFFFFFu;
  c.duplicates = 0u;
  c.stale = 0x7FFFFFFFu;
  c.gap_steps = 0xFFFFFFFFu;
  c.unexpected = 0u;
  ln::Command cmd;
  cmd.nu = 1;
  cmd.n = 1;
  ln::pack_peer_counters(c, cmd.peer_counters);
  Bytes p(ln::kMaxPayload);
  p.resize(ln::encode_command(4294967295u, cmd, p.data(), p.size()));
  ln::Command got;
  REQUIRE(ln::decode_command(p.data(), p.size(), got));
  const std::uint32_t want[ln::kPeerCounterCount] = {0xFFFFFFFFu, 0u, 0xFFFFFFFEu, 1u,          0x80000000u,
                                                     0xFFFFFFFFu, 0u, 0x7FFFFFFFu, 0xFFFFFFFFu, 0u};
  for (std::size_t i = 0; i < ln::kPeerCounterCount; ++i) CHECK(got.peer_counters[i] == want[i]);
}

TEST_CASE("messages have the byte layout of docs/protocol.md") {
  // MEASUREMENT seq 0x01020304, k 0x0A0B0C0D, valid, y = [1.5, -0.0].
  ln::Measurement m;
  m.k = 0x0A0B0C0Du;
  m.valid = true;
  m.ny = 2;
  m.y[0] = 1.5;   // 0x3FF8000000000000
  m.y[1] = -0.0;  // 0x8000000000000000
  Bytes p(ln::kMaxPayload);
  p.resize(ln::encode_measurement(0x01020304u, m, p.data(), p.size()));
  const Bytes expected{0x01, 0x03, 0x04, 0x03, 0x02, 0x01, 0x0D, 0x0C, 0x0B, 0x0A, 0x01, 0x02, 0, 0,
                       0,    0,    0,    0,    0xF8, 0x3F, 0,    0,    0,    0,    0,    0,    0, 0x80};
  CHECK(p == expected);
  ln::Measurement back;
  REQUIRE(ln::decode_measurement(p.data(), p.size(), back));
  CHECK(back.k == m.k);
  CHECK(back.valid);
  CHECK(std::signbit(back.y[1]));
  // One byte more or less is not a MEASUREMENT.
  Bytes longer = p;
  longer.push_back(0);
  CHECK_FALSE(ln::decode_measurement(longer.data(), longer.size(), back));
  CHECK_FALSE(ln::decode_measurement(p.data(), p.size() - 1, back));
}

TEST_CASE("COMMAND, HELLO_ACK and ERROR decode what they encode, NaN bits included") {
  ln::Command c;
  c.k = 42;
  c.status = 0x00060102u;
  c.nu = 2;
  c.n = 6;
  std::uint64_t nan_bits = 0x7FF8000000000123ull;
  std::memcpy(&c.u[0], &nan_bits, 8);
  c.u[1] = -1e-300;
  for (int i = 0; i < 6; ++i) c.z[i] = i * 0.1;
  for (std::size_t i = 0; i < ln::kStepCounterCount; ++i) c.step_counters[i] = static_cast<std::uint32_t>(i * 1000);
  for (std::size_t i = 0; i < ln::kPeerCounterCount; ++i) c.peer_counters[i] = static_cast<std::uint32_t>(i + 7);
  Bytes p(ln::kMaxPayload);
  p.resize(ln::encode_command(9, c, p.data(), p.size()));
  CHECK(p.size() == 6 + 10 + 8 * 8 + 4 * 21);
  ln::Command d;
  REQUIRE(ln::decode_command(p.data(), p.size(), d));
  std::uint64_t bits = 0;
  std::memcpy(&bits, &d.u[0], 8);
  CHECK(bits == nan_bits);
  CHECK(d.u[1] == -1e-300);
  CHECK(d.step_counters[10] == 10000u);
  CHECK(d.peer_counters[9] == 16u);

  ln::HelloAck a;
  a.arith_mask = 7;
  a.nx = 4;
  a.nd = 2;
  a.nu = 2;
  a.ny = 2;
  for (int i = 0; i < 32; ++i) a.tables_sha256[i] = static_cast<std::uint8_t>(i * 8);
  a.name_length = 5;
  std::memcpy(a.name, "paper", 5);
  p.assign(ln::kMaxPayload, 0);
  p.resize(ln::encode_hello_ack(1, a, p.data(), p.size()));
  ln::HelloAck b;
  REQUIRE(ln::decode_hello_ack(p.data(), p.size(), b));
  CHECK(std::string(b.name, b.name_length) == "paper");
  CHECK(b.tables_sha256[31] == 248);

  ln::Error e{ln::ErrorCode::kArithmetic, 3};
  p.assign(ln::kMaxPayload, 0);
  p.resize(ln::encode_error(2, e, p.data(), p.size()));
  ln::Error f;
  REQUIRE(ln::decode_error(p.data(), p.size(), f));
  CHECK(f.code == ln::ErrorCode::kArithmetic);
  CHECK(f.detail == 3u);
}

TEST_CASE("read_header refuses short payloads and unknown types") {
  ln::Header h;
  const std::uint8_t short_one[] = {1, 3, 0, 0, 0};
  CHECK_FALSE(ln::read_header(short_one, 5, h));
  const std::uint8_t unknown[] = {1, 99, 0, 0, 0, 0};
  CHECK_FALSE(ln::read_header(unknown, 6, h));
  const std::uint8_t reset[] = {1, 5, 1, 0, 0, 0};
  REQUIRE(ln::read_header(reset, 6, h));
  CHECK(h.type == ln::Type::kReset);
  CHECK(h.seq == 1u);
}

TEST_CASE("BOARD_REPORT has the byte layout of docs/protocol.md and refuses an unknown clock source") {
  ln::BoardReport r;
  r.core_hz = 16000000u;  // 0x00F42400
  r.clock_source = 1;     // internal
  r.counters[0] = 2u;
  r.counters[3] = 0xFFFFFFFFu;
  std::vector<std::uint8_t> p(ln::kMaxPayload, 0);
  p.resize(ln::encode_board_report(0x01020304u, r, p.data(), p.size()));
  const std::vector<std::uint8_t> expected = {1,    9,    0x04, 0x03, 0x02, 0x01,  // header: version, type 9, seq
                                              0x00, 0x24, 0xF4, 0x00,              // core_hz little-endian
                                              1,                                   // clock source
                                              2,    0,    0,    0,    0,    0,    0,    0,
                                              0,    0,    0,    0,    0xFF, 0xFF, 0xFF, 0xFF};
  CHECK(p == expected);
  ln::Header h;
  REQUIRE(ln::read_header(p.data(), p.size(), h));
  CHECK(h.type == ln::Type::kBoardReport);
  ln::BoardReport back;
  REQUIRE(ln::decode_board_report(p.data(), p.size(), back));
  CHECK(back.core_hz == r.core_hz);
  CHECK(back.clock_source == 1);
  CHECK(back.counters[0] == 2u);
  CHECK(back.counters[3] == 0xFFFFFFFFu);
  p[10] = 3;  // no such clock source
  CHECK_FALSE(ln::decode_board_report(p.data(), p.size(), back));
  p.pop_back();  // one byte short
  CHECK_FALSE(ln::decode_board_report(p.data(), p.size(), back));
  const std::uint8_t board_status[] = {1, 8, 7, 0, 0, 0};
  REQUIRE(ln::read_header(board_status, 6, h));
  CHECK(h.type == ln::Type::kBoardStatus);
  CHECK(ln::decode_empty(6));
}

TEST_CASE("HELLO: one byte is lock-step, five a board-clocked session with its period; nothing else decodes") {
  std::vector<std::uint8_t> p(ln::kMaxPayload, 0);
  p.resize(ln::encode_hello(7, ln::Hello{ln::Arith::kQ31, 0}, p.data(), p.size()));
  CHECK(p == std::vector<std::uint8_t>{1, 1, 7, 0, 0, 0, 2});  // the original HELLO, byte for byte
  ln::Hello h;
  REQUIRE(ln::decode_hello(p.data(), p.size(), h));
  CHECK(h.period_us == 0u);
  p.assign(ln::kMaxPayload, 0);
  p.resize(ln::encode_hello(7, ln::Hello{ln::Arith::kFloat, 100000u}, p.data(), p.size()));  // 0x000186A0
  CHECK(p == std::vector<std::uint8_t>{1, 1, 7, 0, 0, 0, 1, 0xA0, 0x86, 0x01, 0x00});
  REQUIRE(ln::decode_hello(p.data(), p.size(), h));
  CHECK(h.arith == ln::Arith::kFloat);
  CHECK(h.period_us == 100000u);
  const std::vector<std::uint8_t> zero_period = {1, 1, 7, 0, 0, 0, 1, 0, 0, 0, 0};
  CHECK_FALSE(ln::decode_hello(zero_period.data(), zero_period.size(), h));  // a period of 0 is no period
  for (const std::size_t body : {std::size_t{0}, std::size_t{2}, std::size_t{4}, std::size_t{6}}) {
    const std::vector<std::uint8_t> other(6 + body, 1);
    CHECK_FALSE(ln::decode_hello(other.data(), other.size(), h));
  }
}

TEST_CASE("TIMED_COMMAND is COMMAND's body and the release's timing, in the layout of docs/protocol.md") {
  ln::Command c;
  c.k = 3;
  c.status = 1u << 17;
  c.nu = 1;
  c.n = 1;
  c.u[0] = 1.0;   // 0x3FF0000000000000
  c.z[0] = -2.0;  // 0xC000000000000000
  ln::ReleaseTiming t;
  t.measured = true;
  t.step_ns = 0x01020304u;
  t.lateness_ns = 5u;
  t.overruns = 6u;
  t.missed = 0xFFFFFFFFu;
  std::vector<std::uint8_t> p(ln::kMaxPayload, 0);
  p.resize(ln::encode_timed_command(0x11u, c, t, p.data(), p.size()));
  std::vector<std::uint8_t> expected = {1, 10, 0x11, 0, 0, 0,              // header: version, type 10, seq
                                        3, 0,  0,    0,                    // k
                                        0, 0,  2,    0,                    // status: bit 17
                                        1, 1,                              // NU, N
                                        0, 0,  0,    0, 0, 0, 0xF0, 0x3F,  // u
                                        0, 0,  0,    0, 0, 0, 0,    0xC0};
  expected.insert(expected.end(), 4 * (ln::kStepCounterCount + ln::kPeerCounterCount), 0);  // the counters
  const std::vector<std::uint8_t> timing = {1, 4, 3, 2, 1, 5, 0, 0, 0, 6, 0, 0, 0, 0xFF, 0xFF, 0xFF, 0xFF};
  expected.insert(expected.end(), timing.begin(), timing.end());
  CHECK(p == expected);
  ln::Command d;
  ln::ReleaseTiming u;
  REQUIRE(ln::decode_timed_command(p.data(), p.size(), d, u));
  CHECK(d.k == 3u);
  CHECK(d.z[0] == -2.0);
  CHECK(u.measured);
  CHECK(u.step_ns == 0x01020304u);
  CHECK(u.lateness_ns == 5u);
  CHECK(u.overruns == 6u);
  CHECK(u.missed == 0xFFFFFFFFu);
  CHECK_FALSE(ln::decode_command(p.data(), p.size(), d));  // not a COMMAND: 17 bytes too long
  p[p.size() - 17] = 2;                                    // measured is 0 or 1
  CHECK_FALSE(ln::decode_timed_command(p.data(), p.size(), d, u));
  p[p.size() - 17] = 0;
  p.pop_back();
  CHECK_FALSE(ln::decode_timed_command(p.data(), p.size(), d, u));
}
