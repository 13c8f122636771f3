// One interface to the three arithmetics of the control step: float, double and Q<F>.
//
// Generic step code never writes a*b+c itself; it asks an Accumulator for the sum of products and for
// its single rounding into the result type. That keeps the rounding of every target identical:
//   float / double  the sum is formed left to right, each product and each sum rounded (IEEE, nearest
//                   even); the build uses -ffp-contract=off so no target fuses a*b+c into an FMA.
//                   Error bound (Higham, Accuracy and Stability, eq. 3.5):
//                   |fl(sum a_i b_i) - sum a_i b_i| <= gamma_n * sum |a_i b_i|, gamma_n = n u / (1 - n u).
//   Q<F>            the sum is exact (fixed_point.hpp) and rounded once: 0.5 LSB of the result, saturating.
#pragma once

#include <cstdint>
#include <limits>
#include <type_traits>

#include "srpctl/firmware/fixed_point.hpp"

namespace srpctl::fw {

template <typename T>
inline constexpr bool is_ieee_v = std::is_same_v<T, float> || std::is_same_v<T, double>;

template <typename T>
inline constexpr bool is_scalar_v = is_ieee_v<T> || is_q_v<T>;

/// Sum of products a_i * b_i delivered as Out.
///   IEEE: A, B and Out are the same type.
///   Q:    A = Q<FA>, B = Q<FB>, Out = Q<FOut> with FOut <= FA + FB.
template <typename Out, typename A, typename B, typename Enable = void>
class Accumulator;

template <typename T>
class Accumulator<T, T, T, std::enable_if_t<is_ieee_v<T>>> {
 public:
  constexpr void mac(T a, T b) {
    const T p = a * b;
    sum_ = sum_ + p;
  }
  constexpr void msc(T a, T b) {
    const T p = a * b;
    sum_ = sum_ - p;
  }
  constexpr void add(T v) { sum_ = sum_ + v; }
  constexpr T result() const { return sum_; }

 private:
  T sum_ = T{0};
};

template <int FOut, int FA, int FB>
class Accumulator<Q<FOut>, Q<FA>, Q<FB>, void> {
 public:
  constexpr void mac(Q<FA> a, Q<FB> b) { acc_.mac(a, b); }
  constexpr void msc(Q<FA> a, Q<FB> b) { acc_.msc(a, b); }
  template <int FV>
  constexpr void add(Q<FV> v) { acc_.add(v); }
  constexpr Q<FOut> result() const { return acc_.template result<Q<FOut>>(); }

 private:
  QAccumulator<FA, FB> acc_{};
};

/// a * b as Out (one rounding).
template <typename Out, typename A, typename B>
constexpr Out multiply(A a, B b) {
  Accumulator<Out, A, B> acc;
  acc.mac(a, b);
  return acc.result();
}

/// The scalar as a double: exact for every type here.
template <typename T>
constexpr double to_double(T v) {
  if constexpr (is_q_v<T>) {
    return v.to_double();
  } else {
    static_assert(is_ieee_v<T>, "to_double: not a firmware scalar");
    return static_cast<double>(v);
  }
}

/// A double as T: IEEE rounding to nearest even for float (exact for double); for Q, fixed_point.hpp's
/// round-half-away, saturating, NaN to zero.
template <typename T>
constexpr T from_double(double v) {
  if constexpr (is_q_v<T>) {
    return T::from_double(v);
  } else {
    static_assert(is_ieee_v<T>, "from_double: not a firmware scalar");
    return static_cast<T>(v);
  }
}

/// True for NaN (never for Q, which has none).
template <typename T>
constexpr bool is_nan(T v) {
  if constexpr (is_q_v<T>) {
    (void)v;
    return false;
  } else {
    return v != v;
  }
}

/// The largest finite value of T.
template <typename T>
constexpr T highest() {
  if constexpr (is_q_v<T>) {
    return T::max();
  } else {
    return std::numeric_limits<T>::max();
  }
}

}  // namespace srpctl::fw
