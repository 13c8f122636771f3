// CRC-32 as in IEEE 802.3 / zlib / PNG ("CRC-32/ISO-HDLC"): polynomial 0x04C11DB7 reflected
// (0xEDB88320), initial value 0xFFFFFFFF, input and output reflected, final XOR 0xFFFFFFFF; check value
// crc32("123456789") = 0xCBF43926. Nibble-table form: 16 words of table (64 B of flash), two lookups
// per byte. Dependency-free, no heap, constexpr.
#pragma once

#include <cstddef>
#include <cstdint>

namespace srpctl::link {

namespace detail {
// kCrc32Nibble[i] = the reflected CRC register after shifting in the 4 bits of i (i = 0..15).
inline constexpr std::uint32_t kCrc32Nibble[16] = {
    0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu, 0x76DC4190u, 0x6B6B51F4u, 0x4DB26158u, 0x5005713Cu,
    0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu, 0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu};
}  // namespace detail

/// Continues a CRC-32: `crc` is a previous result (0 to start), the result is the CRC of everything so far.
constexpr std::uint32_t crc32_update(std::uint32_t crc, const std::uint8_t* data, std::size_t length) {
  std::uint32_t r = ~crc;
  for (std::size_t i = 0; i < length; ++i) {
    r ^= data[i];
    r = (r >> 4) ^ detail::kCrc32Nibble[r & 0xFu];
    r = (r >> 4) ^ detail::kCrc32Nibble[r & 0xFu];
  }
  return ~r;
}

/// CRC-32 (IEEE, reflected) of `length` bytes.
constexpr std::uint32_t crc32(const std::uint8_t* data, std::size_t length) { return crc32_update(0, data, length); }

}  // namespace srpctl::link
