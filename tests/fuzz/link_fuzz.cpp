// libFuzzer target: the HIL link's frame decoder and message decoders (docs/protocol.md) on arbitrary
// bytes. Besides the sanitizers' findings (out-of-bounds, overflow, undefined behaviour), it checks two
// properties and traps when one fails:
//   - every delivered payload has a CRC that matches and re-frames to bytes the decoder delivers again;
//   - every message that decodes re-encodes to exactly the payload it came from (one encoding per message);
//   - COBS decodes its own encoding of the input back to the input.
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "srpctl/link/messages.hpp"

namespace ln = srpctl::link;

namespace {

void check(bool ok) {
  if (!ok) __builtin_trap();
}

void reencodes(const std::uint8_t* p, std::size_t n, std::size_t m, const std::uint8_t* again) {
  check(m == n && std::memcmp(p, again, n) == 0);
}

void message(const std::uint8_t* p, std::size_t n) {
  ln::Header h;
  if (!ln::read_header(p, n, h) || h.version != ln::kVersion) return;
  std::uint8_t out[ln::kMaxPayload];
  switch (h.type) {
    case ln::Type::kHello: {
      ln::Hello m;
      if (ln::decode_hello(p, n, m)) reencodes(p, n, ln::encode_hello(h.seq, m, out, sizeof out), out);
      break;
    }
    case ln::Type::kHelloAck: {
      ln::HelloAck m;
      if (ln::decode_hello_ack(p, n, m)) reencodes(p, n, ln::encode_hello_ack(h.seq, m, out, sizeof out), out);
      break;
    }
    case ln::Type::kMeasurement: {
      ln::Measurement m;
      if (ln::decode_measurement(p, n, m)) reencodes(p, n, ln::encode_measurement(h.seq, m, out, sizeof out), out);
      break;
    }
    case ln::Type::kCommand: {
      ln::Command m;
      if (ln::decode_command(p, n, m)) reencodes(p, n, ln::encode_command(h.seq, m, out, sizeof out), out);
      break;
    }
    case ln::Type::kReset:
    case ln::Type::kResetAck:
    case ln::Type::kBoardStatus:
      if (ln::decode_empty(n)) reencodes(p, n, ln::encode_empty(h.type, h.seq, out, sizeof out), out);
      break;
    case ln::Type::kError: {
      ln::Error m;
      if (ln::decode_error(p, n, m)) reencodes(p, n, ln::encode_error(h.seq, m, out, sizeof out), out);
      break;
    }
    case ln::Type::kTimedCommand: {
      ln::Command m;
      ln::ReleaseTiming t;
      if (ln::decode_timed_command(p, n, m, t))
        reencodes(p, n, ln::encode_timed_command(h.seq, m, t, out, sizeof out), out);
      break;
    }
    case ln::Type::kBoardReport: {
      ln::BoardReport m;
      if (ln::decode_board_report(p, n, m)) reencodes(p, n, ln::encode_board_report(h.seq, m, out, sizeof out), out);
      break;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ln::FrameDecoder decoder;
  for (std::size_t i = 0; i < size; ++i) {
    if (decoder.push(data[i]) != ln::FrameDecoder::Event::kFrame) continue;
    const std::uint8_t* p = decoder.payload();
    const std::size_t n = decoder.size();
    check(n <= ln::kMaxPayload);
    std::uint8_t copy[ln::kMaxPayload];
    std::memcpy(copy, p, n);
    message(copy, n);
    std::uint8_t frame[ln::kMaxFrame];
    const std::size_t length = ln::encode_frame(copy, n, frame, sizeof frame);
    check(length >= 2);
    ln::FrameDecoder again;
    std::size_t delivered = 0;
    for (std::size_t j = 0; j < length; ++j)
      if (again.push(frame[j]) == ln::FrameDecoder::Event::kFrame) {
        check(again.size() == n && std::memcmp(again.payload(), copy, n) == 0);
        ++delivered;
      }
    check(delivered == 1);
  }
  const ln::FrameCounters& c = decoder.counters();
  check(c.frames + c.errors() + c.empty <= size);
  if (size <= 1024) {
    std::uint8_t encoded[ln::cobs_max_encoded(1024)];
    const std::size_t m = ln::cobs_encode(data, size, encoded, sizeof encoded);
    check(m >= 1);
    std::uint8_t decoded[1024];
    std::size_t k = 0;
    check(ln::cobs_decode(encoded, m, decoded, sizeof decoded, k) == ln::CobsStatus::kOk);
    check(k == size && (size == 0 || std::memcmp(decoded, data, size) == 0));
  }
  return 0;
}
