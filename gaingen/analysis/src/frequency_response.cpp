#include "srpctl/analysis/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "srpctl/control/errors.hpp"

namespace srpctl::analysis {
namespace {

using Eigen::Index;
using cd = std::complex<double>;

// |re| + |im|: as cheap as a comparison needs, within a factor sqrt(2) of |z| (LAPACK's cabs1).
double abs1(cd z) { return std::abs(z.real()) + std::abs(z.imag()); }

// 1 / z by Smith's algorithm: no overflow for any finite nonzero z, and no call to the C runtime's
// general complex division (which also handles infinities, at several times the cost).
cd reciprocal(cd z) {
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
bool solve_in_place(Eigen::MatrixXcd& M, Eigen::MatrixXcd& X, double tiny) {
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

}  // namespace

FrequencyResponse::FrequencyResponse(const StateSpace& system)
    : system_(system), A_(-system.A.cast<cd>()), B_(system.B.cast<cd>()), C_(system.C), D_(system.D.cast<cd>()) {
  validate(system_);
}

std::optional<Eigen::MatrixXcd> FrequencyResponse::try_at(double w_rad_s) const {
  if (!(std::isfinite(w_rad_s) && w_rad_s >= 0.0))
    throw control::InvalidInputError("analysis: the frequency must be finite and >= 0");
  const Index n = A_.rows();
  if (n == 0) return D_;
  const cd point = system_.discrete() ? std::polar(1.0, w_rad_s * system_.sample_time_s) : cd(0.0, w_rad_s);
  Eigen::MatrixXcd M = A_;
  M.diagonal().array() += point;
  double norm1 = 0.0;
  for (Index c = 0; c < n; ++c) {
    double column = 0.0;
    for (Index r = 0; r < n; ++r) column += abs1(M(r, c));
    norm1 = std::max(norm1, column);
  }
  Eigen::MatrixXcd X = B_;
  if (!solve_in_place(M, X, 1e-14 * norm1)) return std::nullopt;
  // out = D + C X (real C: two real products per term), summed in index order.
  Eigen::MatrixXcd out = D_;
  for (Index j = 0; j < out.cols(); ++j)
    for (Index k = 0; k < n; ++k) {
      const cd x = X(k, j);
      for (Index i = 0; i < out.rows(); ++i) {
        const double c = C_(i, k);
        out(i, j) += cd(c * x.real(), c * x.imag());
      }
    }
  if (!out.allFinite()) return std::nullopt;
  return out;
}

Eigen::MatrixXcd FrequencyResponse::at(double w_rad_s) const {
  std::optional<Eigen::MatrixXcd> h = try_at(w_rad_s);
  if (!h) {
    char w[32];
    std::snprintf(w, sizeof w, "%.6g", w_rad_s);
    throw control::InvalidInputError(std::string("analysis: the frequency ") + w + " rad/s is a pole of the system");
  }
  return *std::move(h);
}

Eigen::MatrixXcd frequency_response(const StateSpace& system, double w_rad_s) {
  return FrequencyResponse(system).at(w_rad_s);
}

}  // namespace srpctl::analysis
