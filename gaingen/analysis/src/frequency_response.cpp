#include "srpctl/analysis/frequency_response.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "complex_solve.hpp"
#include "srpctl/control/errors.hpp"

namespace srpctl::analysis {
namespace {

using Eigen::Index;
using cd = std::complex<double>;
using detail::abs1;
using detail::solve_in_place;

}  // namespace

FrequencyResponse::Factor::Factor(const StateSpace& s)
    : minus_A(-s.A.cast<cd>()),
      B(s.B.cast<cd>()),
      C(s.C),
      D(s.D.cast<cd>()),
      off_diagonal_abs1(Eigen::VectorXd::Zero(s.A.cols())) {
  for (Index c = 0; c < s.A.cols(); ++c)
    for (Index r = 0; r < s.A.rows(); ++r)
      if (r != c) off_diagonal_abs1(c) += std::abs(s.A(r, c));
}

std::optional<Eigen::MatrixXcd> FrequencyResponse::Factor::at(cd point) const {
  const Index n = minus_A.rows();
  if (n == 0) return D;
  // pI - A and the solution in scratch memory reused from point to point: two heap allocations per point
  // cost a quarter of a four-state solve. One buffer per thread, so that the response stays const-safe.
  thread_local std::vector<cd> scratch;
  const auto needed = static_cast<std::size_t>(n * (n + B.cols()));
  if (scratch.size() < needed) scratch.resize(needed);
  Eigen::Map<Eigen::MatrixXcd> M(scratch.data(), n, n);
  Eigen::Map<Eigen::MatrixXcd> X(scratch.data() + n * n, n, B.cols());
  M = minus_A;
  M.diagonal().array() += point;
  // ||pI - A||_1: only the diagonal moves with p.
  double norm1 = 0.0;
  for (Index c = 0; c < n; ++c) norm1 = std::max(norm1, off_diagonal_abs1(c) + abs1(M(c, c)));
  X = B;
  if (!solve_in_place(M, X, 1e-14 * norm1)) return std::nullopt;
  // out = D + C X (real C: two real products per term), summed in index order.
  Eigen::MatrixXcd out = D;
  for (Index j = 0; j < out.cols(); ++j)
    for (Index k = 0; k < n; ++k) {
      const cd x = X(k, j);
      for (Index i = 0; i < out.rows(); ++i) {
        const double c = C(i, k);
        out(i, j) += cd(c * x.real(), c * x.imag());
      }
    }
  if (!out.allFinite()) return std::nullopt;
  return out;
}

FrequencyResponse::FrequencyResponse(const StateSpace& system) : system_(system) {
  validate(system_);
  factors_.emplace_back(system_);
}

FrequencyResponse FrequencyResponse::of_series(const StateSpace& first, const StateSpace& second, bool negate) {
  validate(first);
  validate(second);
  const StateSpace joined = series(first, second);
  FrequencyResponse r(negate ? negated(joined) : joined);
  r.factors_.clear();
  r.factors_.emplace_back(first);
  r.factors_.emplace_back(second);
  r.negated_ = negate;
  return r;
}

std::optional<Eigen::MatrixXcd> FrequencyResponse::try_at(double w_rad_s) const {
  if (!(std::isfinite(w_rad_s) && w_rad_s >= 0.0))
    throw control::InvalidInputError("analysis: the frequency must be finite and >= 0");
  const cd point = system_.discrete() ? std::polar(1.0, w_rad_s * system_.sample_time_s) : cd(0.0, w_rad_s);
  std::optional<Eigen::MatrixXcd> h = factors_.front().at(point);
  for (std::size_t i = 1; h && i < factors_.size(); ++i) {
    const std::optional<Eigen::MatrixXcd> next = factors_[i].at(point);
    if (!next) return std::nullopt;
    h = Eigen::MatrixXcd(*next * *h);
  }
  if (h && negated_) *h = -*h;
  return h;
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
