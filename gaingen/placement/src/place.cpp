// Pole placement front end: input checks, controllability staircase, the robust assignment on the
// controllable part, and the independent verification of the spectrum of A − BK.
#include "srpctl/placement/place.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "eigenstructure.hpp"

namespace srpctl::placement {
namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using cd = std::complex<double>;

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::string number(double x) {
  std::array<char, 32> buffer{};
  const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), x);
  return error == std::errc() ? std::string(buffer.data(), end) : std::string("?");
}

std::string pole_text(cd p) {
  if (p.imag() == 0.0) return number(p.real());
  return number(p.real()) + (std::signbit(p.imag()) ? "-" : "+") + number(std::abs(p.imag())) + "i";
}

std::string size_text(const MatrixXd& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

void require_finite(const MatrixXd& M, const char* name) {
  for (Eigen::Index j = 0; j < M.cols(); ++j) {
    for (Eigen::Index i = 0; i < M.rows(); ++i) {
      if (!std::isfinite(M(i, j))) {
        throw PlacementError(std::string("place: ") + name + "(" + std::to_string(i) + "," + std::to_string(j) +
                             ") = " + number(M(i, j)) + " is not finite");
      }
    }
  }
}

void check_inputs(const MatrixXd& A, const MatrixXd& B, const std::vector<cd>& poles, const PlaceOptions& options) {
  if (A.rows() == 0 || A.rows() != A.cols()) {
    throw PlacementError("place: A must be square and non-empty (got " + size_text(A) + ")");
  }
  if (B.rows() != A.rows() || B.cols() == 0) {
    throw PlacementError("place: B must have n = " + std::to_string(A.rows()) + " rows and at least one column (got " +
                         size_text(B) + ")");
  }
  require_finite(A, "A");
  require_finite(B, "B");
  if (static_cast<Eigen::Index>(poles.size()) != A.rows()) {
    throw PlacementError("place: " + std::to_string(poles.size()) + " poles requested for a state of dimension n = " +
                         std::to_string(A.rows()) + ": exactly n poles are needed");
  }
  for (std::size_t k = 0; k < poles.size(); ++k) {
    if (!std::isfinite(poles[k].real()) || !std::isfinite(poles[k].imag())) {
      throw PlacementError("place: pole " + std::to_string(k) + " (" + pole_text(poles[k]) + ") is not finite");
    }
  }
  if (options.max_sweeps < 1) throw PlacementError("place: options.max_sweeps must be at least 1");
  if (!(options.relative_tolerance <= 1.0)) throw PlacementError("place: options.relative_tolerance must be <= 1");
  if (!(options.max_relative_pole_error > 0.0)) {
    throw PlacementError("place: options.max_relative_pole_error must be positive");
  }
}

std::size_t count_equal(const std::vector<cd>& poles, cd p) {
  return static_cast<std::size_t>(std::count(poles.begin(), poles.end(), p));
}

// Real poles ascending, then each conjugate pair as (λ, λ̄) with Im λ > 0, pairs by ascending real part
// (YT §6.2 needs the pairs adjacent). Conjugates must match exactly, with equal multiplicity.
struct OrderedPoles {
  std::vector<cd> poles;
  int n_real = 0;
};

OrderedPoles order_poles(const std::vector<cd>& poles) {
  OrderedPoles ordered;
  std::vector<cd> upper;
  for (const cd& p : poles) {
    if (p.imag() == 0.0) {
      ordered.poles.push_back(p);
    } else if (p.imag() > 0.0) {
      upper.push_back(p);
    }
    if (p.imag() != 0.0 && count_equal(poles, p) != count_equal(poles, std::conj(p))) {
      throw PlacementError("place: the complex pole " + pole_text(p) + " is requested " +
                           std::to_string(count_equal(poles, p)) + " time(s) but its conjugate " +
                           pole_text(std::conj(p)) + " " + std::to_string(count_equal(poles, std::conj(p))) +
                           " time(s): complex poles of a real A − BK come in conjugate pairs");
    }
  }
  std::sort(ordered.poles.begin(), ordered.poles.end(), [](cd a, cd b) { return a.real() < b.real(); });
  ordered.n_real = static_cast<int>(ordered.poles.size());
  std::sort(upper.begin(), upper.end(),
            [](cd a, cd b) { return std::make_tuple(a.real(), a.imag()) < std::make_tuple(b.real(), b.imag()); });
  for (const cd& p : upper) {
    ordered.poles.push_back(p);
    ordered.poles.push_back(std::conj(p));
  }
  return ordered;
}

void check_multiplicity(const std::vector<cd>& poles, int rank_B) {
  for (const cd& p : poles) {
    const std::size_t count = count_equal(poles, p);
    if (count > static_cast<std::size_t>(rank_B)) {
      throw PlacementError("place: the pole " + pole_text(p) + " is requested " + std::to_string(count) +
                           " times but rank(B) = " + std::to_string(rank_B) +
                           ": a diagonalizable A - BK has at most rank(B) independent eigenvectors per eigenvalue");
    }
  }
}

// One-to-one matching of `computed` to `reference`, closest pairs first; match[i] indexes computed.
std::vector<std::size_t> match_poles(const std::vector<cd>& reference, const std::vector<cd>& computed) {
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < reference.size(); ++i) {
    for (std::size_t j = 0; j < computed.size(); ++j) pairs.emplace_back(std::abs(reference[i] - computed[j]), i, j);
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<std::size_t> match(reference.size(), computed.size());
  std::vector<bool> used(computed.size(), false);
  for (const auto& [distance, i, j] : pairs) {
    if (match[i] == computed.size() && !used[j]) {
      match[i] = j;
      used[j] = true;
    }
  }
  return match;
}

double condition_number(const MatrixXcd& X) {
  const Eigen::JacobiSVD<MatrixXcd> svd(X);
  const Eigen::VectorXd& s = svd.singularValues();
  const double smallest = s(s.size() - 1);
  return smallest > 0.0 ? s(0) / smallest : std::numeric_limits<double>::infinity();
}

}  // namespace

ControllabilityStaircase controllability_staircase(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  MatrixXd AB(A.rows(), A.cols() + B.cols());
  AB << A, B;
  return control::controllability_staircase(A, B, static_cast<double>(A.rows()) * kEps * AB.norm());
}

PlaceResult place(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const std::vector<std::complex<double>>& poles,
                  const PlaceOptions& options) {
  check_inputs(A, B, poles, options);
  const Eigen::Index n = A.rows();
  const OrderedPoles ordered = order_poles(poles);
  if (options.method == Method::kautsky_nichols_van_dooren_0 && ordered.n_real < n) {
    throw PlacementError("place: KNV method 0 handles real poles only, and " +
                         pole_text(ordered.poles[static_cast<std::size_t>(ordered.n_real)]) +
                         " is complex; use Method::tits_yang");
  }
  const int rank_B = detail::numerical_rank(B);

  // Uncontrollable modes stay where they are: each must be requested (matched within the accuracy an
  // eigenvalue of A can be computed to); the other poles go to the controllable part.
  const ControllabilityStaircase staircase = controllability_staircase(A, B);
  std::vector<cd> controllable_poles = poles;
  const double match_tol = std::sqrt(kEps);
  for (const cd& mode : staircase.uncontrollable_modes) {
    const double tol = match_tol * std::max(std::abs(mode), A.norm());
    auto nearest = std::min_element(controllable_poles.begin(), controllable_poles.end(),
                                    [mode](cd a, cd b) { return std::abs(a - mode) < std::abs(b - mode); });
    if (nearest == controllable_poles.end() || std::abs(*nearest - mode) > tol) {
      throw PlacementError("place: (A, B) has the uncontrollable mode " + pole_text(mode) +
                           ", which no feedback can move, and no requested pole is within " + number(tol) +
                           " of it; request it among the poles or make it controllable (controllable dimension " +
                           std::to_string(staircase.controllable_dimension) + " of " + std::to_string(n) + ")");
    }
    controllable_poles.erase(nearest);
  }
  const OrderedPoles ordered_controllable = order_poles(controllable_poles);
  check_multiplicity(ordered_controllable.poles, rank_B);

  PlaceResult result;
  result.controllable_dimension = staircase.controllable_dimension;
  result.requested_poles = ordered.poles;
  const bool controllable = staircase.controllable_dimension == n;
  if (controllable) {
    detail::Assignment assignment =
        detail::assign_eigenstructure(A, B, ordered_controllable.poles, ordered_controllable.n_real, options);
    result.K = std::move(assignment.K);
    result.X = std::move(assignment.X);
    result.iterations = assignment.iterations;
    result.converged = assignment.converged;
  } else if (staircase.controllable_dimension == 0) {
    result.K = MatrixXd::Zero(B.cols(), n);
  } else {
    // Tᵀ(A − BK)T = [A_c − B_c K_c, A₁₂; 0, A_u] with K = [K_c 0] Tᵀ.
    const Eigen::Index nc = staircase.controllable_dimension;
    const MatrixXd& T = staircase.T;
    const MatrixXd At = T.transpose() * A * T;
    const MatrixXd Bt = T.transpose() * B;
    detail::Assignment assignment = detail::assign_eigenstructure(
        At.topLeftCorner(nc, nc), Bt.topRows(nc), ordered_controllable.poles, ordered_controllable.n_real, options);
    MatrixXd K_t = MatrixXd::Zero(B.cols(), n);
    K_t.leftCols(nc) = assignment.K;
    result.K = K_t * T.transpose();
    result.iterations = assignment.iterations;
    result.converged = assignment.converged;
  }
  if (!result.K.allFinite()) throw PlacementError("place: the computed gain is not finite");

  // Independent check of the spectrum of A − BK.
  const MatrixXd closed_loop = A - B * result.K;
  const Eigen::EigenSolver<MatrixXd> eig(closed_loop, !controllable);
  if (eig.info() != Eigen::Success) throw PlacementError("place: the eigenvalues of A - BK did not converge");
  const std::vector<cd> computed(eig.eigenvalues().data(), eig.eigenvalues().data() + n);
  const std::vector<std::size_t> match = match_poles(result.requested_poles, computed);
  double scale = 0.0;
  for (const cd& p : result.requested_poles) scale = std::max(scale, std::abs(p));
  if (scale == 0.0) scale = 1.0;
  if (!controllable) result.X.resize(n, n);
  for (std::size_t j = 0; j < result.requested_poles.size(); ++j) {
    const cd requested = result.requested_poles[j];
    result.computed_poles.push_back(computed[match[j]]);
    const double denominator = requested == cd(0.0, 0.0) ? scale : std::abs(requested);
    result.max_relative_pole_error =
        std::max(result.max_relative_pole_error, std::abs(computed[match[j]] - requested) / denominator);
    // The uncontrollable case was not optimized as a whole: take the eigenvectors of A − BK.
    if (!controllable)
      result.X.col(static_cast<Eigen::Index>(j)) =
          eig.eigenvectors().col(static_cast<Eigen::Index>(match[j])).normalized();
  }
  result.condition_number = condition_number(result.X);
  if (!(result.max_relative_pole_error <= options.max_relative_pole_error)) {
    throw PlacementError("place: the eigenvalues of A - BK miss the requested poles by " +
                         number(result.max_relative_pole_error) + " (relative), more than the " +
                         number(options.max_relative_pole_error) + " allowed; eigenvector condition number " +
                         number(result.condition_number));
  }
  return result;
}

}  // namespace srpctl::placement
