// Fixed-size vectors and matrices of the control step, generic over the scalar (float, double, Q<F>; see
// scalar.hpp), and the command saturation. No heap, no exceptions, no virtual calls; every size is a
// template parameter, so a dimension mismatch is a compile error.
//
// Matrices are row-major aggregates (std::array of rows), so a generated constexpr table is one of them.
// The step's matrix-vector sums are written in controller.hpp, each one HeadroomAccumulation over its own
// products (scalar.hpp); only what the step itself calls lives here.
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
