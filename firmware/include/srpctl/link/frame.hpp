// Frames (docs/protocol.md): 0x00, COBS(payload || CRC-32(payload) little-endian), 0x00. The leading
// delimiter closes whatever noise preceded the frame, so garbage on the line costs no good frame; the
// decoder ignores the empty frame between two delimiters (counted as `empty`, not an error).
//
// FrameDecoder is a byte-at-a-time state machine with a fixed buffer: every byte is either part of the
// frame being collected or a delimiter; at a delimiter the collected bytes are decoded, checked and
// delivered or counted as one kind of error, and the decoder starts over: one bad frame never costs
// the next one (resynchronisation on 0x00). Dependency-free, no heap.
#pragma once

#include <cstddef>
#include <cstdint>

#include "srpctl/link/cobs.hpp"
#include "srpctl/link/crc.hpp"

namespace srpctl::link {

/// Largest payload (message) of protocol version 1 (docs/protocol.md).
inline constexpr std::size_t kMaxPayload = 256;
/// CRC bytes after the payload.
inline constexpr std::size_t kCrcBytes = 4;
/// Largest COBS encoding of a frame's payload and CRC (without delimiters).
inline constexpr std::size_t kMaxEncoded = cobs_max_encoded(kMaxPayload + kCrcBytes);
/// Largest frame on the wire, both delimiters included.
inline constexpr std::size_t kMaxFrame = kMaxEncoded + 2;

/// Writes the frame of `payload[0..n)` into `out`: returns its length (delimiters included), 0 when
/// n > kMaxPayload or `capacity` < kMaxFrame.
constexpr std::size_t encode_frame(const std::uint8_t* payload, std::size_t n, std::uint8_t* out,
                                   std::size_t capacity) {
  if (n > kMaxPayload || capacity < kMaxFrame) return 0;
  std::uint8_t block[kMaxPayload + kCrcBytes] = {};
  for (std::size_t i = 0; i < n; ++i) block[i] = payload[i];
  const std::uint32_t crc = crc32(payload, n);
  for (std::size_t i = 0; i < kCrcBytes; ++i) block[n + i] = static_cast<std::uint8_t>(crc >> (8u * i));
  out[0] = 0;
  const std::size_t m = cobs_encode(block, n + kCrcBytes, out + 1, capacity - 2);
  out[1 + m] = 0;
  return m + 2;
}

/// What the decoder saw, one counter per kind (docs/protocol.md).
struct FrameCounters {
  std::uint32_t frames = 0;      // delivered: COBS and CRC good
  std::uint32_t empty = 0;       // two delimiters in a row (every frame's leading delimiter after a frame)
  std::uint32_t oversized = 0;   // more than kMaxEncoded bytes before a delimiter: discarded up to it
  std::uint32_t truncated = 0;   // COBS announces bytes that are missing, or shorter than a CRC
  std::uint32_t crc_errors = 0;  // decoded, but the CRC differs: a corrupted byte
  std::uint32_t errors() const { return oversized + truncated + crc_errors; }
};

class FrameDecoder {
 public:
  enum class Event : std::uint8_t { kNone, kFrame, kError };

  /// Takes one byte. kFrame: payload()/size() hold a checked payload until the next push.
  Event push(std::uint8_t byte) {
    if (byte != 0) {
      if (length_ < kMaxEncoded) {
        encoded_[length_++] = byte;
      } else {
        discarding_ = true;
      }
      return Event::kNone;
    }
    // A delimiter: the bytes since the previous one are a frame.
    const std::size_t length = length_;
    const bool discarded = discarding_;
    length_ = 0;
    discarding_ = false;
    size_ = 0;
    if (discarded) {
      ++counters_.oversized;
      return Event::kError;
    }
    if (length == 0) {
      ++counters_.empty;
      return Event::kNone;
    }
    std::size_t n = 0;
    const CobsStatus st = cobs_decode(encoded_, length, decoded_, sizeof decoded_, n);
    if (st == CobsStatus::kTooLong) {
      ++counters_.oversized;
      return Event::kError;
    }
    if (st != CobsStatus::kOk || n < kCrcBytes) {
      ++counters_.truncated;
      return Event::kError;
    }
    const std::size_t payload = n - kCrcBytes;
    std::uint32_t sent = 0;
    for (std::size_t i = 0; i < kCrcBytes; ++i) sent |= static_cast<std::uint32_t>(decoded_[payload + i]) << (8u * i);
    if (crc32(decoded_, payload) != sent) {
      ++counters_.crc_errors;
      return Event::kError;
    }
    ++counters_.frames;
    size_ = payload;
    return Event::kFrame;
  }

  const std::uint8_t* payload() const { return decoded_; }
  std::size_t size() const { return size_; }
  const FrameCounters& counters() const { return counters_; }
  /// Continues counting from `kept` (counters kept across a restart, as the firmware's resume_counters). Each
  /// counter is a uint32 counted modulo 2^32 (docs/firmware.md, "The counters at the top of their range").
  void resume_counters(const FrameCounters& kept) { counters_ = kept; }

 private:
  std::uint8_t encoded_[kMaxEncoded] = {};
  std::uint8_t decoded_[kMaxPayload + kCrcBytes] = {};
  std::size_t length_ = 0;
  std::size_t size_ = 0;
  bool discarding_ = false;
  FrameCounters counters_{};
};

}  // namespace srpctl::link
