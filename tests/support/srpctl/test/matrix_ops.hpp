// Matrix-vector kernels for the tests: y = M x, y0 +- M x, dot, element-wise sums, each output element
// one Accumulator (scalar.hpp): products summed in index order, rounded once into the output type. The
// error bounds are those of scalar.hpp per element, with n the number of products (plus one for an
// initial value).
//
// They are test code, not firmware: the step writes its own sums (controller.hpp), so these would be
// certified by the arithmetic digest without ever flying. The digest uses them to drive the accumulators
// the step's IEEE sums share (Accumulation) over many shapes and magnitudes; the loop digest uses them
// for its double-precision plant.
#pragma once

#include <cstddef>

#include "srpctl/firmware/linalg.hpp"
#include "srpctl/firmware/scalar.hpp"

namespace srpctl::test {

using fw::Accumulator;
using fw::Mat;
using fw::Vec;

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

}  // namespace srpctl::test
