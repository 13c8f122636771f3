// Random numbers that are the same bits on every platform and standard library (docs/design.md 4):
// std::normal_distribution's algorithm is unspecified and libm's log differs by an ulp between
// libraries, so both the generator and the normal transform are written out here, using only
// IEEE-exact operations (+, -, *, /, sqrt, frexp/ldexp) under -ffp-contract=off.
//
//   seeding    SplitMix64 (Steele, Lea, Flood, "Fast splittable pseudorandom number generators",
//              OOPSLA 2014; the seeding Vigna recommends for xoshiro): s_i = splitmix64(seed) i = 0..3.
//   generator  xoshiro256** 1.0 (Blackman & Vigna, "Scrambled linear pseudorandom number generators",
//              ACM TOMS 47(4), 2021; reference code prng.di.unimi.it/xoshiro256starstar.c).
//   uniform    u = (x >> 11) * 2^-53 in [0, 1), every multiple of 2^-53 equally likely.
//   normal     Marsaglia's polar method (Marsaglia & Bray, SIAM Review 6(3), 1964): v_i = 2u_i - 1 until
//              0 < s = v1² + v2² < 1, then v_i sqrt(-2 ln(s)/s) are two independent N(0, 1); the second is
//              kept for the next call.
//   ln         deterministic_log below, |error| <= 2 ulp (tested against std::log).
// tests/reference/hostsim/rng_reference.py implements the same in Python floats; the first numbers for
// a seed are committed and compared bit for bit (tests/host/hostsim/random_test.cpp).
#pragma once

#include <array>
#include <cstdint>

namespace srpctl::hostsim {

/// One step of SplitMix64: advances `state` by the golden-ratio increment and returns the mixed value.
std::uint64_t splitmix64(std::uint64_t& state);

/// ln(x) for finite x > 0 by argument reduction x = m 2^e, m in [1/sqrt2, sqrt2), and the odd series
/// ln m = 2 atanh(t) = 2 (t + t³/3 + ... + t^25/25), t = (m - 1)/(m + 1), |t| <= 0.1716 (truncation
/// < 1e-20), plus e ln2 with ln2 split into an exact high part and a low part. x <= 0 or not finite:
/// not allowed (the polar method only passes s in (0, 1)).
double deterministic_log(double x);

class Random {
 public:
  explicit Random(std::uint64_t seed);

  std::uint64_t next_u64();  // xoshiro256**
  double uniform();          // [0, 1)
  double normal();           // N(0, 1), polar method

 private:
  std::array<std::uint64_t, 4> s_{};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace srpctl::hostsim
