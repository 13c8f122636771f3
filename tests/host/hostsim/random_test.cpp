// hostsim's reproducible random numbers against the independent Python implementation
// (tests/reference/hostsim/rng_reference.py, its printed numbers in rng_reference.inc), bit for bit.
#include "srpctl/hostsim/random.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "rng_reference.inc"

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace

TEST_CASE("xoshiro256** seeded by SplitMix64 gives the Python reference's first outputs", "[random]") {
  srpctl::hostsim::Random r(kRngSeed);
  for (const unsigned long long v : kRngU64) CHECK(r.next_u64() == v);
}

TEST_CASE("uniform numbers equal the Python reference bit for bit", "[random]") {
  srpctl::hostsim::Random r(kRngSeed);
  for (const double v : kRngUniform) {
    const double u = r.uniform();
    CHECK(same_bits(u, v));
    CHECK(u >= 0.0);
    CHECK(u < 1.0);
  }
}

TEST_CASE("polar-method normals equal the Python reference bit for bit", "[random]") {
  srpctl::hostsim::Random r(kRngSeed);
  for (const double v : kRngNormal) CHECK(same_bits(r.normal(), v));
}

TEST_CASE("deterministic_log equals the Python reference bit for bit and std::log within 2 ulp", "[random]") {
  for (std::size_t i = 0; i < sizeof kLogArguments / sizeof kLogArguments[0]; ++i) {
    const double x = kLogArguments[i];
    const double l = srpctl::hostsim::deterministic_log(x);
    CHECK(same_bits(l, kLogValues[i]));
    CHECK(std::abs(l - std::log(x)) <= 2.0 * std::abs(std::log(x)) * 2.2204460492503131e-16);
  }
  double worst = 0.0;
  for (int i = 1; i < 100000; ++i) {
    const double x = static_cast<double>(i) / 100000.0 * 3.0;  // across several binades and 1
    if (x == 1.0) continue;
    worst = std::max(worst, std::abs(srpctl::hostsim::deterministic_log(x) - std::log(x)) / std::abs(std::log(x)));
  }
  CHECK(worst <= 4.5e-16);
}

TEST_CASE("normals have zero mean and unit variance within sampling error", "[random]") {
  srpctl::hostsim::Random r(7);
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = r.normal();
    sum += v;
    sum2 += v * v;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  CHECK(std::abs(mean) <= 5.0 / std::sqrt(n));             // 5 sigma of the sample mean
  CHECK(std::abs(var - 1.0) <= 5.0 * std::sqrt(2.0 / n));  // 5 sigma of the sample variance
}

TEST_CASE("different seeds give different streams and the same seed the same", "[random]") {
  srpctl::hostsim::Random a(1), b(1), c(2);
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t va = a.next_u64();
    CHECK(va == b.next_u64());
    CHECK(va != c.next_u64());
  }
}
