// What the firmware makes of values whose bytes differ between byte orders, checked on a little-endian
// host so that a byte-order dependence shows without a big-endian machine: the status word against its
// fields (step_status.hpp, on every word of bits 0-21, both constructions of status_from_word), and the
// digest (digest.hpp) against hand-written little-endian bytes folded by FNV-1a. The link's encodings are
// checked against hand-written little-endian bytes in tests/host/link/link_test.cpp; the big-endian target
// itself (preset powerpc-linux) replays and flies every mission against the host's digests.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <vector>

#include "srpctl/firmware/c_api.h"
#include "srpctl/firmware/digest.hpp"
#include "srpctl/firmware/ieee_bits.hpp"
#include "srpctl/firmware/step_status.hpp"

namespace {

namespace fw = srpctl::fw;

// Words of bits 0-21, where status_from_word's fields disagree with c_api.h's encoding of w (its
// SRPCTL_STATUS_* macros, written independently of status_bit) or status_word does not give w back.
template <typename FromWord>
std::uint32_t status_mismatches(FromWord from_word) {
  std::uint32_t mismatches = 0;
  for (std::uint32_t w = 0; w < (1u << 22); ++w) {
    const fw::StepStatus s = from_word(w);
    const bool fields = static_cast<std::uint32_t>(s.rejection) == SRPCTL_STATUS_REJECTION(w) &&
                        s.saturated == SRPCTL_STATUS_SATURATION(w) &&
                        s.degraded == ((w & SRPCTL_STATUS_DEGRADED) != 0) &&
                        s.measurement_used == ((w & SRPCTL_STATUS_MEASUREMENT_USED) != 0) &&
                        s.initialized == ((w & SRPCTL_STATUS_INITIALIZED) != 0) &&
                        s.norm_limited == ((w & SRPCTL_STATUS_NORM_LIMITED) != 0) &&
                        s.tables_rejected == ((w & SRPCTL_STATUS_TABLES_REJECTED) != 0) &&
                        s.range_exceeded == ((w & SRPCTL_STATUS_RANGE_EXCEEDED) != 0);
    if (!fields || fw::status_word(s) != w) ++mismatches;
  }
  return mismatches;
}

// FNV-1a, 64-bit, of a byte string: the reference the digest is checked against.
std::uint64_t fnv1a_64(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (const std::uint8_t b : bytes) {
    h ^= b;
    h *= 0x100000001B3ull;
  }
  return h;
}

}  // namespace

TEST_CASE("the status word and StepStatus's fields agree on every word of bits 0-21, both constructions",
          "[controller]") {
  CHECK(status_mismatches([](std::uint32_t w) { return fw::status_from_word(w); }) == 0);
  // The construction of big-endian targets (and Clang), exercised here on the little-endian host.
  CHECK(status_mismatches([](std::uint32_t w) { return fw::detail::status_fields_of_word(w); }) == 0);
}

// step_status.hpp proves the layout at compile time where the compiler can (GCC); here it is measured, the
// word's bytes copied into StepStatus, for every host build.
TEST_CASE("status_from_word is the word's bytes exactly where the bit-field layout is the word's", "[controller]") {
  bool layout_is_word = true;
  for (unsigned b = 0; b <= fw::status_bit::kRangeExceeded; ++b) {
    const std::uint32_t w = 1u << b;
    fw::StepStatus s;
    std::memcpy(static_cast<void*>(&s), &w, sizeof s);  // StepStatus is trivially copyable
    layout_is_word = layout_is_word && fw::status_word(s) == w;
  }
  // A proof that held (the one move is taken only where the layout is the word's).
  if (fw::kStatusFromWordIsBitCast) CHECK(layout_is_word);
#if !defined(__clang__)
  // GCC proves whenever the layout is the word's: the one move is not lost where it would be right.
  CHECK(fw::kStatusFromWordIsBitCast == layout_is_word);
#endif
}

// The published FNV-1a 64 vectors of the empty string, "a" and "foobar" (Fowler, Noll, Vo; the test suite
// of Landon Curt Noll's FNV reference code and draft-eastlake-fnv).
TEST_CASE("the FNV-1a reference gives the published vectors", "[digest]") {
  CHECK(fnv1a_64({}) == 0xCBF29CE484222325ull);
  CHECK(fnv1a_64({'a'}) == 0xAF63DC4C8601EC8Cull);
  CHECK(fnv1a_64({'f', 'o', 'o', 'b', 'a', 'r'}) == 0x85944171F73967E8ull);
}

TEST_CASE("the digest folds each value's bits as 8 little-endian bytes", "[digest]") {
  fw::Digest d;
  d.add(std::uint32_t{0x04030201u});
  d.add(std::int32_t{-2});
  d.add(1.0f);  // binary32 0x3F800000
  d.add(-2.5);  // binary64 0xC004000000000000
  CHECK(d.count() == 4);
  CHECK(d.value() == fnv1a_64({0x01, 0x02, 0x03, 0x04, 0, 0, 0,    0,        // 0x04030201
                               0xFE, 0xFF, 0xFF, 0xFF, 0, 0, 0,    0,        // -2 as uint32
                               0x00, 0x00, 0x80, 0x3F, 0, 0, 0,    0,        // 1.0f
                               0,    0,    0,    0,    0, 0, 0x04, 0xC0}));  // -2.5
}

TEST_CASE("ieee_bits is the IEEE 754 pattern as an integer, and ieee_value its inverse", "[digest]") {
  CHECK(fw::ieee_bits(1.0) == 0x3FF0000000000000ull);
  CHECK(fw::ieee_bits(-0.0) == 0x8000000000000000ull);
  CHECK(fw::ieee_bits(1.0f) == 0x3F800000u);
  CHECK(fw::ieee_value<double>(0x400921FB54442D18ull) == 3.141592653589793);
  CHECK(fw::ieee_value<float>(0xC0490FDBu) == -3.14159274f);
}
