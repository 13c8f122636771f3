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

// acc - a b, written out: the same bits as std::complex's product when nothing is infinite or NaN (GCC
// forms ac - bd and ad + bc, then checks for NaN to call __muldc3); without that check in the inner loops.
inline cd minus_product(cd acc, cd a, cd b) {
  return {acc.real() - (a.real() * b.real() - a.imag() * b.imag()),
          acc.imag() - (a.real() * b.imag() + a.imag() * b.real())};
}

// Solves M X = X in place by Gaussian elimination with partial pivoting (the largest |re| + |im| in the
// column leads, as LAPACK's zgetf2 picks it), M overwritten. False when a pivot is at most `tiny`: M is
// singular to working precision. Eigen's PartialPivLU does the same arithmetic, but for these sizes
// (n <= 12) its blocking, heap temporaries and |z| by hypot cost more than the elimination itself.
template <typename MatrixM, typename MatrixX>
bool solve_in_place(MatrixM& M, MatrixX& X, double tiny) {
  const Index n = M.rows(), m = X.cols();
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
    for (Index j = k + 1; j < n; ++j) {
      const cd u = M(k, j);
      for (Index i = k + 1; i < n; ++i) M(i, j) = minus_product(M(i, j), M(i, k), u);
    }
    for (Index j = 0; j < m; ++j) {
      const cd x = X(k, j);
      for (Index i = k + 1; i < n; ++i) X(i, j) = minus_product(X(i, j), M(i, k), x);
    }
    M(k, k) = inverse;  // the back substitution multiplies by it
  }
  for (Index j = 0; j < m; ++j) {
    for (Index k = n - 1; k >= 0; --k) {
      const cd x = X(k, j) * M(k, k);
      X(k, j) = x;
      for (Index i = 0; i < k; ++i) X(i, j) = minus_product(X(i, j), M(i, k), x);
    }
  }
  return true;
}

}  // namespace srpctl::analysis::detail
