// The matrix-vector kernels of the tests (tests/support/srpctl/test/matrix_ops.hpp) and the saturation of
// the firmware (linalg.hpp) for float, double and Q formats against a long-double reference of the same real products,
// at the bound each promises:
//   IEEE: |y - y_ref| <= gamma_n * sum|terms|, gamma_n = n u / (1 - n u) (Higham, eq. 3.5);
//   Q:    |y - y_ref| <= 0.5 LSB of the output format (exact sum, one rounding), when not saturated.
#include "srpctl/firmware/linalg.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>

#include "srpctl/test/matrix_ops.hpp"

namespace {

using srpctl::fw::Mat;
using srpctl::fw::Q;
using srpctl::fw::Vec;

template <typename M, typename X, typename Y>
struct Types {
  using TM = M;
  using TX = X;
  using TY = Y;
};

template <typename T>
long double ld(T v) {
  return static_cast<long double>(srpctl::fw::to_double(v));
}

// The bound for an output element with `terms` summands whose magnitudes sum to `magnitude`.
template <typename TY>
long double bound(std::size_t terms, long double magnitude) {
  if constexpr (srpctl::fw::is_q_v<TY>) {
    (void)terms;
    (void)magnitude;
    return std::ldexp(0.5L, -TY::kFracBits);
  } else {
    const long double u = std::numeric_limits<TY>::epsilon() / 2;
    const long double n = static_cast<long double>(terms);
    return n * u / (1 - n * u) * magnitude;
  }
}

template <typename TY>
bool representable(long double v) {
  if constexpr (srpctl::fw::is_q_v<TY>) {
    return v < static_cast<long double>(TY::max_value()) && v > static_cast<long double>(TY::min_value());
  } else {
    return std::fabs(v) < static_cast<long double>(std::numeric_limits<TY>::max());
  }
}

template <typename T>
T draw(std::mt19937_64& rng, double scale) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  return srpctl::fw::from_double<T>(unit(rng) * scale);
}

}  // namespace

TEMPLATE_TEST_CASE("mul, mul_add, mul_sub and dot meet the bound of their arithmetic", "[linalg]",
                   (Types<float, float, float>), (Types<double, double, double>), (Types<Q<31>, Q<31>, Q<31>>),
                   (Types<Q<28>, Q<20>, Q<20>>), (Types<Q<15>, Q<24>, Q<10>>)) {
  using TM = typename TestType::TM;
  using TX = typename TestType::TX;
  using TY = typename TestType::TY;
  constexpr std::size_t R = 6;
  constexpr std::size_t C = 8;
  // Scales that use each format's range without saturating the results.
  const double m_scale = srpctl::fw::is_q_v<TM> ? 0.9 * srpctl::fw::to_double(srpctl::fw::highest<TM>()) : 3.0;
  const double x_scale =
      srpctl::fw::is_q_v<TX> ? 0.9 * srpctl::fw::to_double(srpctl::fw::highest<TX>()) / (m_scale * C) * 0.5 : 100.0;
  const double y_scale = srpctl::fw::is_q_v<TY> ? 0.4 * srpctl::fw::to_double(srpctl::fw::highest<TY>()) : 100.0;
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    Mat<TM, R, C> m{};
    Vec<TX, C> x{};
    Vec<TY, R> y0{};
    for (auto& row : m)
      for (auto& e : row) e = draw<TM>(rng, m_scale);
    for (auto& e : x) e = draw<TX>(rng, x_scale);
    for (auto& e : y0) e = draw<TY>(rng, y_scale);
    const Vec<TY, R> y = srpctl::test::mul<TY>(m, x);
    const Vec<TY, R> ya = srpctl::test::mul_add<TY>(y0, m, x);
    const Vec<TY, R> ys = srpctl::test::mul_sub<TY>(y0, m, x);
    for (std::size_t r = 0; r < R; ++r) {
      long double exact = 0;
      long double magnitude = 0;
      for (std::size_t c = 0; c < C; ++c) {
        exact += ld(m[r][c]) * ld(x[c]);
        magnitude += std::fabs(ld(m[r][c]) * ld(x[c]));
      }
      const long double y0r = ld(y0[r]);
      REQUIRE(representable<TY>(exact));
      REQUIRE(std::fabs(ld(y[r]) - exact) <= bound<TY>(C, magnitude));
      REQUIRE(std::fabs(ld(ya[r]) - (y0r + exact)) <= bound<TY>(C + 1, magnitude + std::fabs(y0r)));
      REQUIRE(std::fabs(ld(ys[r]) - (y0r - exact)) <= bound<TY>(C + 1, magnitude + std::fabs(y0r)));
    }
    const TY d = srpctl::test::dot<TY>(m[0], x);
    REQUIRE(d == y[0]);
  }
}

TEMPLATE_TEST_CASE("saturate clamps per element, reports a mask and never passes NaN", "[linalg]", float, double, Q<31>,
                   Q<20>) {
  using T = TestType;
  const auto v = [](double d) { return srpctl::fw::from_double<T>(d); };
  Vec<T, 4> lo{v(-0.5), v(-0.5), v(0.1), v(-0.5)};
  Vec<T, 4> hi{v(0.5), v(0.5), v(0.2), v(-0.1)};
  Vec<T, 4> x{v(0.75), v(-0.25), v(0.15), v(-0.9)};
  const auto mask = srpctl::fw::saturate(x, lo, hi);
  CHECK(mask == 0b1001u);
  CHECK(x[0] == v(0.5));
  CHECK(x[1] == v(-0.25));
  CHECK(x[2] == v(0.15));
  CHECK(x[3] == v(-0.5));
  if constexpr (srpctl::fw::is_ieee_v<T>) {
    Vec<T, 4> n{std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::quiet_NaN(),
                std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()};
    const auto nan_mask = srpctl::fw::saturate(n, lo, hi);
    CHECK(nan_mask == 0b1111u);
    CHECK(n[0] == v(0.0));   // 0 lies inside [lo, hi]
    CHECK(n[2] == v(0.1));   // 0 clamped into [0.1, 0.2]
    CHECK(n[3] == v(-0.1));  // +inf clamped to hi
  }
}

TEMPLATE_TEST_CASE("saturating element-wise sums for Q", "[linalg]", Q<31>, Q<15>) {
  const Vec<TestType, 2> a{TestType::max(), TestType::min()};
  const Vec<TestType, 2> b{TestType::lsb(), TestType::lsb()};
  const auto s = srpctl::test::add(a, b);
  const auto d = srpctl::test::sub(a, b);
  CHECK(s[0] == TestType::max());
  CHECK(s[1] == TestType::from_raw(TestType::min().raw() + 1));
  CHECK(d[0] == TestType::from_raw(TestType::max().raw() - 1));
  CHECK(d[1] == TestType::min());
}

TEST_CASE("float denormals are kept, not flushed", "[linalg]") {
  const float tiny = std::numeric_limits<float>::denorm_min();
  const Vec<float, 3> a{tiny * 1000.0f, -tiny * 3.0f, 1.0e-39f};
  const Vec<float, 3> ones{1.0f, 1.0f, 1.0f};
  const float d = srpctl::test::dot<float>(a, ones);
  CHECK(std::fpclassify(d) == FP_SUBNORMAL);
  CHECK(d == (tiny * 997.0f) + 1.0e-39f);
  Vec<float, 1> x{tiny};
  const auto mask = srpctl::fw::saturate(x, Vec<float, 1>{0.0f}, Vec<float, 1>{1.0f});
  CHECK(mask == 0u);
  CHECK(x[0] == tiny);
  // Products that underflow into the subnormal range round there (gradual underflow), as IEEE says.
  const Mat<float, 1, 2> m{{{1.0e-20f, 1.0e-20f}}};
  const Vec<float, 2> v{1.0e-20f, -0.5e-20f};
  const auto y = srpctl::test::mul<float>(m, v);
  CHECK(std::fpclassify(y[0]) == FP_SUBNORMAL);
  CHECK(y[0] == (1.0e-20f * 1.0e-20f) - (1.0e-20f * 0.5e-20f));
}
