// Small dense complex linear systems, solved in place: the frequency response's (pI - A) X = B and the
// loop analysis's m x m systems at every frequency point (frequency_response.cpp, margins.cpp).
#pragma once

#include <Eigen/Dense>
#include <cmath>
#include <complex>

namespace srpctl::analysis::detail {

using Eigen::Index;
using cd = std::complex<double>;

// |re| + |im|: as cheap as a comparison needs, within a factor sqrt(2) of |z| (LAPACK's cabs1).
inline double abs1(cd z) { return std::abs(z.real()) + std::abs(z.imag()); }

// 1 / z by Smith's algorithm: no overflow for any finite nonzero z, and no call to the C runtime's
// general complex division (which also handles infinities, at several times the cost).
inline cd reciprocal(cd z) {
  const double a = z.real(), b = z.imag();
  if (std::abs(a) >= std::abs(b)) {
    const double r = b / a, d = a + b * r;
    return {1.0 / d, -r / d};
  }
  const double r = a / b, d = a * r + b;
  return {r / d, -1.0 / d};
}

// y <- y - a x over `count` contiguous complex entries, written out in real arithmetic: the same bits as
// std::complex's product when nothing is infinite or NaN (GCC forms ac - bd and ad + bc, then checks for
// NaN to call __muldc3), without that check in the inner loops. Storage is std::complex's (re, im).
inline void subtract_scaled(double* y, const double* x, cd a, Index count) {
  const double ar = a.real(), ai = a.imag();
  for (Index i = 0; i < 2 * count; i += 2) {
    const double xr = x[i], xi = x[i + 1];
    y[i] -= xr * ar - xi * ai;
    y[i + 1] -= xr * ai + xi * ar;
  }
}

// Solves M Y = X in place, X overwritten by Y and M by its factors, by Gaussian elimination with partial
// pivoting (the largest |re| + |im| in the column leads, as LAPACK's zgetf2 picks it). False when a pivot
// is at most `tiny`: M is singular to working precision. Eigen's PartialPivLU is the same elimination,
// but for these sizes (n <= 12) its blocking, heap temporaries and |z| by hypot cost more than the
// elimination itself.
// Column-major storage (Eigen's default): every update runs down a contiguous column.
template <typename MatrixM, typename MatrixX>
bool solve_in_place(MatrixM& M, MatrixX& X, double tiny) {
  static_assert(!MatrixM::IsRowMajor && !MatrixX::IsRowMajor, "solve_in_place: column-major storage");
  const Index n = M.rows(), m = X.cols();
  const auto column = [](auto& A, Index j) { return reinterpret_cast<double*>(A.data() + j * A.outerStride()); };
  for (Index k = 0; k < n; ++k) {
    Index p = k;
    for (Index i = k + 1; i < n; ++i)
      if (abs1(M(i, k)) > abs1(M(p, k))) p = i;
    if (!(abs1(M(p, k)) > tiny)) return false;
    if (p != k) {
      M.row(k).swap(M.row(p));
      X.row(k).swap(X.row(p));
    }
    const cd inverse = reciprocal(M(k, k));
    for (Index i = k + 1; i < n; ++i) M(i, k) *= inverse;
    const double* l = column(M, k) + 2 * (k + 1);  // the multipliers below the pivot
    for (Index j = k + 1; j < n; ++j) subtract_scaled(column(M, j) + 2 * (k + 1), l, M(k, j), n - k - 1);
    for (Index j = 0; j < m; ++j) subtract_scaled(column(X, j) + 2 * (k + 1), l, X(k, j), n - k - 1);
    M(k, k) = inverse;  // the back substitution multiplies by it
  }
  for (Index j = 0; j < m; ++j) {
    for (Index k = n - 1; k >= 0; --k) {
      const cd x = X(k, j) * M(k, k);
      X(k, j) = x;
      subtract_scaled(column(X, j), column(M, k), x, k);
    }
  }
  return true;
}

}  // namespace srpctl::analysis::detail
