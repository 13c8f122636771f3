// A dependency-free test runner for target images (bare metal and Linux): named checks, a digest of
// every output bit, a one-line verdict, and main's return value as the run's exit status.
// No stdio, no heap, no exceptions: it links into the same images as the firmware.
#pragma once

#include <cstdint>
#include <cstring>

#include "srpctl/firmware/digest.hpp"
#include "srpctl/platform/console.hpp"

namespace srpctl::target_test {

/// FNV-1a over every output bit (srpctl/firmware/digest.hpp).
using Digest = fw::Digest;

class Runner {
 public:
  explicit Runner(const char* suite) : suite_(suite) {}

  void check(bool ok, const char* what) {
    ++checks_;
    if (ok) return;
    ++failures_;
    platform::console_print("FAIL ");
    platform::console_print(suite_);
    platform::console_print(": ");
    platform::console_print(what);
    platform::console_print("\n");
  }

  Digest& digest() { return digest_; }

  /// Prints "<suite> digest <16 hex> values <n> checks <n> failures <n>" and returns the exit status.
  int finish() {
    platform::console_print(suite_);
    platform::console_print(" digest ");
    platform::console_print_hex64(digest_.value());
    platform::console_print(" values ");
    platform::console_print_u64(digest_.count());
    platform::console_print(" checks ");
    platform::console_print_u64(checks_);
    platform::console_print(" failures ");
    platform::console_print_u64(failures_);
    platform::console_print("\n");
    return failures_ == 0 ? 0 : 1;
  }

 private:
  const char* suite_;
  Digest digest_{};
  std::uint64_t checks_ = 0;
  std::uint64_t failures_ = 0;
};

/// SplitMix64 (Steele, Lea, Flood 2014): integer-only, so identical on every target.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform in [-1, 1) with 53 random bits; exact in double on every target.
  double symmetric_unit() {
    const double u = static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
    return 2.0 * u - 1.0;
  }

 private:
  std::uint64_t state_;
};

}  // namespace srpctl::target_test
