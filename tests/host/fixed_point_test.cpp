// Q-format fixed point (firmware/include/srpctl/firmware/fixed_point.hpp) against independent
// references: std::floor(x + 1/2) in long double (to nearest, ties toward +infinity) for conversions, native
// __int128 for exact products
// and sums, x87 long double (64-bit significand: exact for one int32*int32) for the 0.5 LSB bound.
#include "srpctl/firmware/fixed_point.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include "srpctl/test/matrix_ops.hpp"

namespace {

using srpctl::fw::Q;
__extension__ using i128 = __int128;  // GCC extension, host-only reference
__extension__ using u128 = unsigned __int128;

constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
constexpr std::int32_t kMax = std::numeric_limits<std::int32_t>::max();

std::int32_t clamp_i128(i128 v) {
  if (v > kMax) return kMax;
  if (v < kMin) return kMin;
  return static_cast<std::int32_t>(v);
}

// round(v / 2^s) = floor((v + 2^(s-1)) / 2^s), to nearest, ties toward +infinity, by native 128-bit
// arithmetic (an arithmetic shift is a floor division in GCC): the reference for the firmware's
// hand-built 128-bit accumulator.
i128 round_shift_ref(i128 v, int s) {
  if (s == 0) return v;
  return (v + (i128{1} << (s - 1))) >> s;
}

std::int32_t random_raw(std::mt19937_64& rng) {
  // A mix of uniform raws and raws near the ends and near zero, where saturation and ties live.
  const std::uint64_t pick = rng() % 4u;
  const auto r = static_cast<std::int32_t>(static_cast<std::uint32_t>(rng()));
  if (pick == 0) return kMin + static_cast<std::int32_t>(rng() % 4u);
  if (pick == 1) return kMax - static_cast<std::int32_t>(rng() % 4u);
  if (pick == 2) return static_cast<std::int32_t>(rng() % 9u) - 4;
  return r;
}

}  // namespace

TEMPLATE_TEST_CASE("from_double rounds to nearest, ties toward plus infinity", "[fixed]", Q<31>, Q<24>, Q<20>, Q<15>,
                   Q<0>) {
  constexpr int F = TestType::kFracBits;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const double v = unit(rng) * std::ldexp(1.0, 31 - F) * 0.999;
    // x87 long double: v 2^F + 1/2 is exact (64-bit significand), so floor is the true rounding.
    const auto expected = static_cast<long long>(std::floor(std::ldexp(static_cast<long double>(v), F) + 0.5L));
    REQUIRE(TestType::from_double(v).raw() == expected);
  }
  for (std::int64_t k = -1000; k <= 1000; ++k) {  // exact ties k + 1/2 LSB: up to k + 1, also below zero
    const double tie = std::ldexp(static_cast<double>(k) + 0.5, -F);
    REQUIRE(TestType::from_double(tie).raw() == k + 1);
    // and just off the tie, to the nearer neighbour on each side
    REQUIRE(TestType::from_double(std::nextafter(tie, -1e9)).raw() == k);
  }
}

TEMPLATE_TEST_CASE("from_double saturates at both ends and maps NaN to zero", "[fixed]", Q<31>, Q<20>, Q<0>) {
  constexpr int F = TestType::kFracBits;
  const double top = std::ldexp(static_cast<double>(kMax), -F);
  const double bottom = std::ldexp(static_cast<double>(kMin), -F);
  CHECK(TestType::from_double(top).raw() == kMax);
  CHECK(TestType::from_double(top + std::ldexp(0.49, -F)).raw() == kMax);
  CHECK(TestType::from_double(top + std::ldexp(1.0, -F)).raw() == kMax);
  CHECK(TestType::from_double(1e300).raw() == kMax);
  CHECK(TestType::from_double(std::numeric_limits<double>::infinity()).raw() == kMax);
  CHECK(TestType::from_double(bottom).raw() == kMin);
  CHECK(TestType::from_double(bottom - std::ldexp(1.0, -F)).raw() == kMin);
  CHECK(TestType::from_double(-1e300).raw() == kMin);
  CHECK(TestType::from_double(-std::numeric_limits<double>::infinity()).raw() == kMin);
  CHECK(TestType::from_double(std::numeric_limits<double>::quiet_NaN()).raw() == 0);
  CHECK_FALSE(TestType::fits(std::numeric_limits<double>::quiet_NaN()));
  CHECK_FALSE(TestType::fits(top + std::ldexp(1.0, -F)));
  CHECK(TestType::fits(top));
  CHECK(TestType::fits(bottom));
  CHECK(TestType::max_value() == top);
  CHECK(TestType::min_value() == bottom);
}

TEMPLATE_TEST_CASE("to_double is exact and round-trips every raw value", "[fixed]", Q<31>, Q<20>, Q<0>) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 20000; ++i) {
    const auto q = TestType::from_raw(random_raw(rng));
    REQUIRE(q.to_double() == std::ldexp(static_cast<double>(q.raw()), -TestType::kFracBits));
    REQUIRE(TestType::from_double(q.to_double()) == q);
  }
  CHECK(TestType::from_double(-0.0).raw() == 0);
  CHECK(TestType{}.raw() == 0);
}

TEMPLATE_TEST_CASE("sum, difference and negation saturate instead of wrapping", "[fixed]", Q<31>, Q<15>) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 20000; ++i) {
    const auto a = TestType::from_raw(random_raw(rng));
    const auto b = TestType::from_raw(random_raw(rng));
    REQUIRE((a + b).raw() == clamp_i128(i128{a.raw()} + b.raw()));
    REQUIRE((a - b).raw() == clamp_i128(i128{a.raw()} - b.raw()));
    REQUIRE((-a).raw() == clamp_i128(-i128{a.raw()}));
  }
  CHECK((-TestType::min()) == TestType::max());
  CHECK((TestType::min() - TestType::max()) == TestType::min());
  CHECK((TestType::max() + TestType::max()) == TestType::max());
}

TEMPLATE_TEST_CASE("products round once to 0.5 LSB of the output and saturate", "[fixed]", (std::pair<Q<31>, Q<31>>),
                   (std::pair<Q<20>, Q<31>>), (std::pair<Q<15>, Q<27>>), (std::pair<Q<0>, Q<31>>),
                   (std::pair<Q<31>, Q<0>>)) {
  using A = typename TestType::first_type;
  using B = typename TestType::second_type;
  constexpr int kOut = A::kFracBits <= B::kFracBits ? A::kFracBits : B::kFracBits;
  using Out = Q<kOut>;
  constexpr int shift = A::kFracBits + B::kFracBits - kOut;
  std::mt19937_64 rng(4);
  for (int i = 0; i < 50000; ++i) {
    const auto a = A::from_raw(random_raw(rng));
    const auto b = B::from_raw(random_raw(rng));
    const Out p = srpctl::fw::mul<Out>(a, b);
    const i128 exact = i128{a.raw()} * b.raw();
    REQUIRE(p.raw() == clamp_i128(round_shift_ref(exact, shift)));
    // The promised bound, against the real product (exact in long double: 62 significant bits).
    const long double real = static_cast<long double>(a.to_double()) * static_cast<long double>(b.to_double());
    if (real < static_cast<long double>(Out::max_value()) && real > static_cast<long double>(Out::min_value())) {
      REQUIRE(std::fabs(static_cast<long double>(p.to_double()) - real) <= std::ldexp(0.5L, -kOut));
    }
  }
}

TEST_CASE("product ties round toward plus infinity", "[fixed]") {
  const auto half = Q<31>::from_raw(1 << 30);  // 0.5
  for (std::int32_t k = -50; k <= 50; ++k) {
    const auto odd = Q<31>::from_raw(2 * k + 1);  // (2k+1) LSB; times 0.5 is the tie k + 1/2
    REQUIRE(srpctl::fw::mul<Q<31>>(half, odd).raw() == k + 1);
  }
}

TEST_CASE("the most negative value: min*min saturates, min*(-LSB) is exact", "[fixed]") {
  CHECK(srpctl::fw::mul<Q<31>>(Q<31>::min(), Q<31>::min()) == Q<31>::max());
  CHECK(srpctl::fw::mul<Q<0>>(Q<0>::min(), Q<0>::from_raw(-1)) == Q<0>::max());
  CHECK(srpctl::fw::mul<Q<0>>(Q<0>::min(), Q<0>::from_raw(1)) == Q<0>::min());
  CHECK(srpctl::fw::mul<Q<31>>(Q<31>::min(), Q<31>::max()).raw() == -(kMax));  // -(2^31-1) LSB exactly
  CHECK(srpctl::fw::mul<Q<31>>(Q<31>::min(), Q<31>{}).raw() == 0);
}

TEMPLATE_TEST_CASE("dot products are exact sums rounded once, for any partial sum", "[fixed]", Q<31>, Q<24>, Q<12>) {
  constexpr int F = TestType::kFracBits;
  std::mt19937_64 rng(5);
  for (int i = 0; i < 20000; ++i) {
    srpctl::fw::Vec<TestType, 9> a{};
    srpctl::fw::Vec<TestType, 9> b{};
    i128 exact = 0;
    for (std::size_t k = 0; k < 9; ++k) {
      a[k] = TestType::from_raw(random_raw(rng));
      b[k] = TestType::from_raw(random_raw(rng));
      exact += i128{a[k].raw()} * b[k].raw();
    }
    REQUIRE(srpctl::test::dot<TestType>(a, b).raw() == clamp_i128(round_shift_ref(exact, F)));
  }
  // Nine products of min*min: every partial sum beyond the second exceeds int64.
  srpctl::fw::Vec<TestType, 9> mins{};
  mins.fill(TestType::min());
  CHECK(srpctl::test::dot<TestType>(mins, mins) == TestType::max());
  srpctl::fw::Vec<TestType, 9> neg = mins;
  for (std::size_t k = 0; k < 9; ++k) neg[k] = k % 2 == 0 ? TestType::min() : TestType::max();
  i128 exact = 0;
  for (std::size_t k = 0; k < 9; ++k) exact += i128{mins[k].raw()} * neg[k].raw();
  CHECK(srpctl::test::dot<TestType>(mins, neg).raw() == clamp_i128(round_shift_ref(exact, F)));
}

TEST_CASE("format conversion rounds when narrowing and saturates when widening", "[fixed]") {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 20000; ++i) {
    const auto v = Q<20>::from_raw(random_raw(rng));
    REQUIRE(srpctl::fw::convert<Q<12>>(v).raw() == clamp_i128(round_shift_ref(v.raw(), 8)));
    REQUIRE(srpctl::fw::convert<Q<28>>(v).raw() == clamp_i128(i128{v.raw()} * 256));
    REQUIRE(srpctl::fw::convert<Q<20>>(v) == v);
  }
}

// The step's int64 accumulator against the exact 128-bit reference, at the headroom bound of
// fixed_point.hpp with every signal at its most negative raw value.
TEST_CASE("int64 headroom sums equal the exact sums up to the bound, most negative operands included", "[fixed]") {
  using srpctl::fw::QHeadroomAccumulator;
  // Q30 value + Q31 * Q30 products at F = 61, result Q30 (shift 31): bound sum <= 2^63 - 1 - 2^30.
  // Value term -2^31 (2^62 in sum units) and one product INT32_MAX * INT32_MIN: |sum| = 2^63 - 2^31.
  QHeadroomAccumulator<61, 30> fast(Q<30>::from_raw(kMin));
  srpctl::fw::QAccumulator<61> exact;
  exact.add(Q<30>::from_raw(kMin));
  fast.mac(Q<31>::from_raw(kMax), Q<30>::from_raw(kMin));
  exact.mac(Q<31>::from_raw(kMax), Q<30>::from_raw(kMin));
  CHECK(fast.result<Q<30>>() == exact.result<Q<30>>());
  CHECK(fast.result<Q<30>>() == Q<30>::min());  // -2^32 + 1 in Q30: saturates
  // The same magnitude positive, through the subtracted sum: -(INT32_MIN * INT32_MAX) - INT32_MIN.
  QHeadroomAccumulator<61, 30> fast_neg(Q<30>::from_raw(kMax));
  fast_neg.msc(Q<31>::from_raw(kMin), Q<30>::from_raw(kMax));
  srpctl::fw::QAccumulator<61> exact_neg;
  exact_neg.add(Q<30>::from_raw(kMax));
  exact_neg.msc(Q<31>::from_raw(kMin), Q<30>::from_raw(kMax));
  CHECK(fast_neg.result<Q<30>>() == exact_neg.result<Q<30>>());
  CHECK(fast_neg.result<Q<30>>() == Q<30>::max());
  // Random operands within the bound (two products, |raw| < 2^30 each): every rounding, ties and
  // both signs, equal to the exact reference; the value term as the start of the sum (the step's
  // form, rounding constant or-ed in) and added later, for result shifts 31 and 32.
  std::mt19937_64 rng(0x4EAD5EEDull);
  for (int trial = 0; trial < 20000; ++trial) {
    const auto a = Q<31>::from_raw(random_raw(rng) / 2);
    const auto b = Q<31>::from_raw(random_raw(rng) / 2);
    const auto x = Q<30>::from_raw(random_raw(rng));
    const auto y = Q<30>::from_raw(random_raw(rng));
    const auto v = Q<30>::from_raw(random_raw(rng));
    srpctl::fw::QAccumulator<61> e;
    e.add(v);
    e.mac(a, x);
    e.msc(b, y);
    QHeadroomAccumulator<61, 30> started(v);
    started.mac(a, x);
    started.msc(b, y);
    REQUIRE(started.result<Q<30>>() == e.result<Q<30>>());
    QHeadroomAccumulator<61, 29> added;
    added.mac(a, x);
    added.add(v);
    added.msc(b, y);
    REQUIRE(added.result<Q<29>>() == e.result<Q<29>>());
  }
}

// A word-boundary sum (result shift 32): the value term stays out of the int64 sum and is added to the
// rounded products with one saturating add. Q29 value + Q32 * Q29 products at F = 61, as the step's
// prediction with Q29 states: the products' bound is 2^63 - 1 - 2^31.
TEST_CASE("word-boundary sums equal the exact sums at the headroom bound and saturate at both ends", "[fixed]") {
  using srpctl::fw::QHeadroomAccumulator;
  static_assert(QHeadroomAccumulator<61, 29>::value_outside<29>() &&
                    !QHeadroomAccumulator<61, 29>::value_outside<30>() &&
                    !QHeadroomAccumulator<61, 30>::value_outside<30>(),
                "only a value in the result's format of a shift-32 sum stays out");
  const auto check = [](Q<29> v, auto&& terms) {
    QHeadroomAccumulator<61, 29> fast(v);
    srpctl::fw::QAccumulator<61> exact;
    exact.add(v);
    terms(fast);
    terms(exact);
    REQUIRE(fast.result<Q<29>>() == exact.result<Q<29>>());
    return fast.result<Q<29>>().raw();
  };
  // Products 2^62 + (2^31 - 1)^2 = 2^63 - 2^32 + 1 (within the bound): p = 2^31 - 1, the int32 end.
  const auto top = [](auto& acc) {
    acc.mac(Q<32>::from_raw(kMin), Q<29>::from_raw(kMin));
    acc.mac(Q<32>::from_raw(kMax), Q<29>::from_raw(kMax));
  };
  const auto bottom = [](auto& acc) {  // the same through the subtracted sum: p = -2^31 + 1
    acc.msc(Q<32>::from_raw(kMin), Q<29>::from_raw(kMin));
    acc.msc(Q<32>::from_raw(kMax), Q<29>::from_raw(kMax));
  };
  CHECK(check(Q<29>::from_raw(0), top) == kMax);
  CHECK(check(Q<29>::from_raw(1), top) == kMax);  // saturates
  CHECK(check(Q<29>::from_raw(kMin), top) == -1);
  CHECK(check(Q<29>::from_raw(0), bottom) == kMin + 1);
  CHECK(check(Q<29>::from_raw(-2), bottom) == kMin);  // saturates
  CHECK(check(Q<29>::from_raw(kMax), bottom) == 0);
  // A tie at the word boundary: v - 1/2 LSB rounds to v (toward +infinity), for both signs of v.
  for (std::int32_t v : {kMin, -7, 0, 7, kMax}) {
    CHECK(check(Q<29>::from_raw(v), [](auto& acc) { acc.mac(Q<32>::from_raw(kMin), Q<29>::from_raw(1)); }) == v);
    CHECK(check(Q<29>::from_raw(v), [](auto& acc) { acc.mac(Q<32>::from_raw(1 << 30), Q<29>::from_raw(2)); }) ==
          (v == kMax ? kMax : v + 1));  // v + 1/2 LSB: up, saturated at the top
  }
  std::mt19937_64 rng(0xB0DA12ull);
  for (int trial = 0; trial < 20000; ++trial) {
    const auto v = Q<29>::from_raw(random_raw(rng));
    const auto a = Q<32>::from_raw(random_raw(rng) / 2);  // two products of at most 2^61: within the bound
    const auto b = Q<32>::from_raw(random_raw(rng) / 2);
    const auto x = Q<29>::from_raw(random_raw(rng));
    const auto y = Q<29>::from_raw(random_raw(rng));
    check(v, [&](auto& acc) {
      acc.mac(a, x);
      acc.msc(b, y);
    });
  }
}

TEST_CASE("int64 headroom sums round ties toward plus infinity at every result shift", "[fixed]") {
  using srpctl::fw::QHeadroomAccumulator;
  // Sums that are exact ties k + 1/2 (and k/2 + 1/4, no tie) at result shifts 0 (no rounding), 1, 31,
  // 32 (the high word) and 40.
  const auto one = Q<0>::from_raw(1);
  for (std::int32_t k = -40; k <= 40; ++k) {
    QHeadroomAccumulator<31, 0> s31;
    s31.mac(Q<0>::from_raw(2 * k + 1), Q<31>::from_raw(1 << 30));  // (2k+1) 2^30 / 2^31 = k + 1/2
    REQUIRE(s31.result<Q<0>>().raw() == k + 1);
    QHeadroomAccumulator<1, 0> s1;
    s1.mac(one, Q<1>::from_raw(2 * k + 1));  // k + 1/2
    REQUIRE(s1.result<Q<0>>().raw() == k + 1);
    QHeadroomAccumulator<32, 0> s32;
    s32.mac(Q<1>::from_raw(2 * k + 1), Q<31>::from_raw(1 << 30));  // (2k+1) 2^30 / 2^32: k/2 + 1/4 ...
    REQUIRE(s32.result<Q<0>>().raw() ==
            static_cast<std::int32_t>(round_shift_ref((2 * i128{k} + 1) * (i128{1} << 30), 32)));
    QHeadroomAccumulator<32, 0> s32_tie(Q<0>::from_raw(k));
    s32_tie.mac(Q<1>::from_raw(1), Q<31>::from_raw(kMin));  // k - 1/2 exactly: a tie at the high word
    REQUIRE(s32_tie.result<Q<0>>().raw() == k);
    QHeadroomAccumulator<40, 0> s40;
    s40.mac(Q<9>::from_raw((2 * k + 1) * 256), Q<31>::from_raw(kMin));  // -(2k+1) 2^39 / 2^40 = -k - 1/2
    REQUIRE(s40.result<Q<0>>().raw() == -k);
    QHeadroomAccumulator<0, 0> s0(Q<0>::from_raw(k));
    s0.mac(one, one);
    REQUIRE(s0.result<Q<0>>().raw() == k + 1);
  }
  // Shift 32 and more never saturate: the extremes of the int64 sum land on the int32 ends.
  QHeadroomAccumulator<62, 30> top;
  top.mac(Q<31>::from_raw(kMin), Q<31>::from_raw(kMin));  // 2^62: 2^62 / 2^32 = 2^30
  CHECK(top.result<Q<30>>().raw() == 1 << 30);
}

TEST_CASE("magnitude_exceeds is |raw| > bound for every raw, at the ends of both ranges", "[fixed]") {
  using srpctl::fw::magnitude_exceeds;
  const auto reference = [](std::int32_t raw, std::int32_t bound) {
    return (raw < 0 ? -std::int64_t{raw} : std::int64_t{raw}) > bound;
  };
  const std::int32_t bounds[] = {0, 1, 2, 1 << 30, kMax - 1, kMax};
  for (std::int32_t bound : bounds) {
    for (std::int64_t d = -2; d <= 2; ++d) {  // around -bound, 0, bound and the int32 ends
      for (std::int64_t base : {-std::int64_t{bound}, std::int64_t{0}, std::int64_t{bound}, std::int64_t{kMin} + 2,
                                std::int64_t{kMax} - 2}) {
        const auto raw = static_cast<std::int32_t>(base + d);
        INFO("raw " << raw << " bound " << bound);
        REQUIRE(magnitude_exceeds(raw, bound) == reference(raw, bound));
      }
    }
  }
  std::mt19937_64 rng(0x6A7Eull);
  for (int trial = 0; trial < 20000; ++trial) {
    const std::int32_t raw = random_raw(rng);
    const auto bound = static_cast<std::int32_t>(static_cast<std::uint32_t>(rng()) >> 1);
    REQUIRE(magnitude_exceeds(raw, bound) == reference(raw, bound));
  }
}

TEST_CASE("sqrt_ceil and ratio_q32 are exact at their ends", "[fixed]") {
  using srpctl::fw::ratio_q32;
  using srpctl::fw::sqrt_ceil;
  CHECK(sqrt_ceil(0) == 0);
  CHECK(sqrt_ceil(1) == 1);
  CHECK(sqrt_ceil(2) == 2);
  CHECK(sqrt_ceil(4) == 2);
  CHECK(sqrt_ceil(5) == 3);
  CHECK(sqrt_ceil(std::uint64_t{1} << 62) == std::uint64_t{1} << 31);
  CHECK(sqrt_ceil((std::uint64_t{1} << 62) + 1) == (std::uint64_t{1} << 31) + 1);
  CHECK(sqrt_ceil(~std::uint64_t{0}) == std::uint64_t{1} << 32);
  std::mt19937_64 rng(0x5A127ull);
  for (int trial = 0; trial < 20000; ++trial) {
    const std::uint64_t n = rng() >> (rng() % 64u);
    const std::uint64_t r = sqrt_ceil(n);
    // r = ceil(sqrt(n)): (r - 1)^2 < n <= r^2, in 128 bits.
    REQUIRE(static_cast<u128>(r) * r >= n);
    if (r > 0) REQUIRE(static_cast<u128>(r - 1) * (r - 1) < n);
    const auto d = static_cast<std::uint32_t>(rng() | 1u);
    const auto num = static_cast<std::uint32_t>(rng() % d);
    const std::uint32_t q = ratio_q32(num, d);
    // q = floor(num 2^32 / d): q d <= num 2^32 < (q + 1) d.
    const u128 scaled = static_cast<u128>(num) << 32;
    REQUIRE(static_cast<u128>(q) * d <= scaled);
    REQUIRE((static_cast<u128>(q) + 1) * d > scaled);
  }
  CHECK(ratio_q32(0xFFFFFFFEu, 0xFFFFFFFFu) == 0xFFFFFFFEu);
  CHECK(ratio_q32(0, 1) == 0);
}
