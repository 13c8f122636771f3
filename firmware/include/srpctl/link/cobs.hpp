// Consistent Overhead Byte Stuffing (Cheshire & Baker, "Consistent Overhead Byte Stuffing", IEEE/ACM
// Trans. Networking 7(2), 1999): removes every 0x00 from a block so that 0x00 can delimit frames. The
// block is split at its zeros into runs; each run is sent as one code byte (run length + 1, at most
// 0xFF) followed by its non-zero bytes; a code of 0xFF means a run of 254 non-zero bytes not followed by
// a zero. Overhead: at most 1 + floor(n / 254) bytes. Dependency-free, no heap.
#pragma once

#include <cstddef>
#include <cstdint>

namespace srpctl::link {

/// Largest encoding of n bytes.
constexpr std::size_t cobs_max_encoded(std::size_t n) { return n + n / 254 + 1; }

/// Encodes `in[0..n)` into `out` (capacity `capacity`), without a delimiter. Returns the encoded
/// length (>= 1), or 0 when `capacity` is smaller than cobs_max_encoded(n) (nothing useful written).
constexpr std::size_t cobs_encode(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t capacity) {
  if (capacity < cobs_max_encoded(n)) return 0;
  std::size_t code_at = 0;  // where the current run's code byte goes
  std::size_t o = 1;
  std::uint8_t code = 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (in[i] == 0) {
      out[code_at] = code;
      code_at = o++;
      code = 1;
    } else {
      out[o++] = in[i];
      ++code;
      if (code == 0xFF && i + 1 < n) {  // a full run of 254 with more to come: its code says no zero follows
        out[code_at] = code;
        code_at = o++;
        code = 1;
      }
    }
  }
  out[code_at] = code;
  return o;
}

enum class CobsStatus : std::uint8_t {
  kOk = 0,
  kZeroByte,   // a 0x00 inside the encoding (the delimiter is not part of it)
  kTruncated,  // a code byte announces more bytes than the encoding has
  kTooLong,    // the decoded block does not fit the output
};

/// Decodes `in[0..n)` (one frame without its delimiter) into `out`; `decoded` receives its length.
/// The trailing run's implicit zero is dropped, as the encoder appends none. n = 0 decodes to nothing.
constexpr CobsStatus cobs_decode(const std::uint8_t* in, std::size_t n, std::uint8_t* out, std::size_t capacity,
                                 std::size_t& decoded) {
  decoded = 0;
  std::size_t i = 0;
  std::size_t o = 0;
  while (i < n) {
    const std::uint8_t code = in[i++];
    if (code == 0) return CobsStatus::kZeroByte;
    const std::size_t run = static_cast<std::size_t>(code) - 1u;
    if (run > n - i) return CobsStatus::kTruncated;
    if (run > capacity - o) return CobsStatus::kTooLong;
    for (std::size_t j = 0; j < run; ++j) {
      if (in[i] == 0) return CobsStatus::kZeroByte;
      out[o++] = in[i++];
    }
    if (code != 0xFF && i < n) {  // the run ended at a zero of the block
      if (o == capacity) return CobsStatus::kTooLong;
      out[o++] = 0;
    }
  }
  decoded = o;
  return CobsStatus::kOk;
}

}  // namespace srpctl::link
