// Fixed-size vector and matrix operations for one control step, generic over the scalar
// (float, double, Q<F>; see scalar.hpp). No heap, no exceptions, no virtual calls; every size is a
// template parameter, so a dimension mismatch is a compile error.
//
// Matrices are row-major aggregates (std::array of rows), so a generated constexpr table is one of them.
// Every output element is one Accumulator: its products are summed in index order and rounded once
// into the output type. Error bounds are those of scalar.hpp per element, with n the number of products
// (plus one for an initial value).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "srpctl/firmware/scalar.hpp"

// Loops over a vector's elements in the control step are unrolled completely before GCC's scalar
// replacement of aggregates (its early cunrolli pass), so that the step's local vectors (state, command)
// live in registers; -O3 unrolls these loops anyway, but only after that pass, and the vectors stay in
// memory. A pragma only: the arithmetic and its order are unchanged.
#define SRPCTL_UNROLL _Pragma("GCC unroll 64")

namespace srpctl::fw {

template <typename T, std::size_t N>
using Vec = std::array<T, N>;

template <typename T, std::size_t R, std::size_t C>
using Mat = std::array<std::array<T, C>, R>;

/// sum_i a_i * b_i.
template <typename Out, typename A, typename B, std::size_t N>
constexpr Out dot(const Vec<A, N>& a, const Vec<B, N>& b) {
  Accumulator<Out, A, B> acc;
  for (std::size_t i = 0; i < N; ++i) acc.mac(a[i], b[i]);
  return acc.result();
}

/// y = M x.
template <typename Out, typename TM, typename TX, std::size_t R, std::size_t C>
constexpr Vec<Out, R> mul(const Mat<TM, R, C>& m, const Vec<TX, C>& x) {
  Vec<Out, R> y{};
  for (std::size_t r = 0; r < R; ++r) {
    Accumulator<Out, TM, TX> acc;
    for (std::size_t c = 0; c < C; ++c) acc.mac(m[r][c], x[c]);
    y[r] = acc.result();
  }
  return y;
}

/// y = y0 + M x, rounded once per element (y0 enters the exact sum for Q).
template <typename Out, typename T0, typename TM, typename TX, std::size_t R, std::size_t C>
constexpr Vec<Out, R> mul_add(const Vec<T0, R>& y0, const Mat<TM, R, C>& m, const Vec<TX, C>& x) {
  Vec<Out, R> y{};
  for (std::size_t r = 0; r < R; ++r) {
    Accumulator<Out, TM, TX> acc;
    acc.add(y0[r]);
    for (std::size_t c = 0; c < C; ++c) acc.mac(m[r][c], x[c]);
    y[r] = acc.result();
  }
  return y;
}

/// y = y0 - M x, rounded once per element.
template <typename Out, typename T0, typename TM, typename TX, std::size_t R, std::size_t C>
constexpr Vec<Out, R> mul_sub(const Vec<T0, R>& y0, const Mat<TM, R, C>& m, const Vec<TX, C>& x) {
  Vec<Out, R> y{};
  for (std::size_t r = 0; r < R; ++r) {
    Accumulator<Out, TM, TX> acc;
    acc.add(y0[r]);
    for (std::size_t c = 0; c < C; ++c) acc.msc(m[r][c], x[c]);
    y[r] = acc.result();
  }
  return y;
}

/// Element-wise a + b and a - b (saturating for Q, IEEE otherwise).
template <typename T, std::size_t N>
constexpr Vec<T, N> add(const Vec<T, N>& a, const Vec<T, N>& b) {
  Vec<T, N> y{};
  for (std::size_t i = 0; i < N; ++i) y[i] = a[i] + b[i];
  return y;
}
template <typename T, std::size_t N>
constexpr Vec<T, N> sub(const Vec<T, N>& a, const Vec<T, N>& b) {
  Vec<T, N> y{};
  for (std::size_t i = 0; i < N; ++i) y[i] = a[i] - b[i];
  return y;
}

/// Bit i set: element i was limited (or was NaN).
using SaturationMask = std::uint32_t;

/// Clamps v[i] into [lo[i], hi[i]] in place (precondition lo[i] <= hi[i]). A NaN element is not a
/// command anyone can fly: it is replaced by 0 clamped into the interval, and reported as limited.
/// Exact: no arithmetic, only selection.
template <typename T, std::size_t N>
[[nodiscard]] constexpr SaturationMask saturate(Vec<T, N>& v, const Vec<T, N>& lo, const Vec<T, N>& hi) {
  static_assert(N <= 32, "saturate: the mask has 32 bits");
  SaturationMask mask = 0;
  SRPCTL_UNROLL for (std::size_t i = 0; i < N; ++i) {
    T x = v[i];
    if (x >= lo[i] && x <= hi[i]) continue;  // the common case; false for NaN
    bool limited = false;
    if (is_nan(x)) {
      x = T{};
      limited = true;
    }
    if (x < lo[i]) {
      x = lo[i];
      limited = true;
    } else if (x > hi[i]) {
      x = hi[i];
      limited = true;
    }
    v[i] = x;
    if (limited) mask |= SaturationMask{1} << i;
  }
  return mask;
}

}  // namespace srpctl::fw
