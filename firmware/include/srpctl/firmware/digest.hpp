// The digest of a stream of output values: FNV-1a, 64-bit (Fowler, Noll, Vo), folded byte by byte
// (little-endian order of each value's bits: shifts of the value's IEEE pattern or integer, the same
// bytes on every byte order). Order-sensitive, so the digests of two streams are equal
// only if every value, in order, is equal. The one definition used by the target images (replay, test
// runner) and by hostsim when it writes what a replay must print (docs/trace-format.md).
#pragma once

#include <cstdint>

#include "srpctl/firmware/ieee_bits.hpp"

namespace srpctl::fw {

class Digest {
 public:
  void add_u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      state_ ^= (v >> (8 * i)) & 0xFFu;
      state_ *= 0x100000001B3ull;
    }
    ++count_;
  }
  void add(float v) { add_u64(ieee_bits(v)); }
  void add(double v) { add_u64(ieee_bits(v)); }
  void add(std::int32_t v) { add_u64(static_cast<std::uint32_t>(v)); }
  void add(std::uint32_t v) { add_u64(v); }

  std::uint64_t value() const { return state_; }
  std::uint64_t count() const { return count_; }

 private:
  std::uint64_t state_ = 0xCBF29CE484222325ull;
  std::uint64_t count_ = 0;
};

}  // namespace srpctl::fw
