// Robust eigenstructure assignment: Kautsky, Nichols & Van Dooren, Int. J. Control 41(5):1129–1155, 1985
// (KNV), and Tits & Yang, IEEE TAC 41(10):1432–1452, 1996 (YT). The structure (initial vectors, update
// order, stopping rule) follows scipy.signal.place_poles so that the results are comparable.
#include "eigenstructure.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace srpctl::placement::detail {
namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;
using cd = std::complex<double>;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// A unit-scale vector or form below this carries no direction: keep the current column.
const double kNegligible = std::sqrt(kEps);
// Relative gap under which the top two singular values / eigenvalues count as tied (the maximizer is then
// a whole circle of vectors, of which the one nearest the current column is taken).
constexpr double kTie = 1e-8;

// B = U₀ Z, Z = Σᵣ Vᵣᵀ of full row rank r; Z⁺ = Vᵣ Σᵣ⁻¹ (KNV; an SVD rather than their QR, so that a
// rank-deficient B is safe).
struct InputBasis {
  MatrixXd U0;     // n×r
  MatrixXd U1;     // n×(n−r)
  MatrixXd Zpinv;  // m×r
  int rank = 0;
};

InputBasis input_basis(const MatrixXd& B) {
  const Eigen::JacobiSVD<MatrixXd> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const int r = numerical_rank(B);
  const Eigen::Index n = B.rows();
  InputBasis basis;
  basis.rank = r;
  basis.U0 = svd.matrixU().leftCols(r);
  basis.U1 = svd.matrixU().rightCols(n - r);
  basis.Zpinv = svd.matrixV().leftCols(r) * svd.singularValues().head(r).cwiseInverse().asDiagonal();
  return basis;
}

// Orthonormal basis of S(λ) = ker U₁ᵀ(A − λI), the admissible closed-loop eigenvectors for λ (KNV):
// the trailing r columns of the full QR factor of (U₁ᵀ(A − λI))ᴴ.
template <typename Matrix>
Matrix admissible_space(const Matrix& A_minus_lambda, const MatrixXd& U1, int r) {
  const Matrix P = A_minus_lambda.adjoint() * U1;
  const Eigen::HouseholderQR<Matrix> qr(P);
  const Matrix Q = qr.householderQ();
  return Q.rightCols(r);
}

// The admissible space of one column of X; a conjugate pair occupies two adjacent columns (Re x, Im x)
// that share the basis of S(λ), λ the pole with Im λ > 0.
struct PoleSpace {
  bool is_complex = false;
  MatrixXd real_basis;      // n×r, real pole
  MatrixXcd complex_basis;  // n×r, complex pair (basis of S(λ), Im λ > 0)
};

// Orthonormal basis of the orthogonal complement of the columns of X other than `skip`: the trailing
// columns of the full Q of those columns. With it |det X| = |det R| · |det([complement]ᵀ [skipped columns])|
// (KNV, YT), so the skipped columns can be optimized alone.
MatrixXd complement(const MatrixXd& X, std::initializer_list<Eigen::Index> skip) {
  const auto skipped = static_cast<Eigen::Index>(skip.size());
  MatrixXd others(X.rows(), X.cols() - skipped);
  Eigen::Index c = 0;
  for (Eigen::Index k = 0; k < X.cols(); ++k) {
    if (std::find(skip.begin(), skip.end(), k) == skip.end()) others.col(c++) = X.col(k);
  }
  const Eigen::HouseholderQR<MatrixXd> qr(others);
  const MatrixXd Q = qr.householderQ();
  return Q.rightCols(skipped);
}

void align_sign(VectorXd& x, const VectorXd& reference) {
  if (x.dot(reference) < 0.0) x = -x;
}

// KNV "method 0": xⱼ ← the normalized projection onto Sⱼ of the unit normal q to the
// other columns, which maximizes |qᵀxⱼ| and hence |det X| with the other columns fixed.
void knv0_update(MatrixXd& X, const PoleSpace& space, int j) {
  const VectorXd q = complement(X, {j}).col(0);
  const MatrixXd& S = space.real_basis;
  VectorXd y = S * (S.transpose() * q);
  const double norm = y.norm();
  if (norm <= kNegligible) return;
  y /= norm;
  align_sign(y, X.col(j));
  X.col(j) = y;
}

// YT, two real poles: with u, v spanning the complement of the other columns, det([u v]ᵀ[xᵢ xⱼ]) = aᵀ M b for
// xᵢ = Sᵢa, xⱼ = Sⱼb, M = Sᵢᵀ(u vᵀ − v uᵀ)Sⱼ; the maximum over unit a, b is the top singular pair of M.
void yt_real_update(MatrixXd& X, const PoleSpace& space_i, const PoleSpace& space_j, int i, int j) {
  const MatrixXd UV = complement(X, {i, j});
  const VectorXd u = UV.col(0);
  const VectorXd v = UV.col(1);
  const MatrixXd& Si = space_i.real_basis;
  const MatrixXd& Sj = space_j.real_basis;
  const MatrixXd M = (Si.transpose() * u) * (v.transpose() * Sj) - (Si.transpose() * v) * (u.transpose() * Sj);
  const Eigen::JacobiSVD<MatrixXd> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const VectorXd& sigma = svd.singularValues();
  if (sigma(0) <= kNegligible) return;
  VectorXd mu = svd.matrixU().col(0);
  VectorXd nu = svd.matrixV().col(0);
  const VectorXd xi_old = X.col(i);
  const VectorXd xj_old = X.col(j);
  if (sigma.size() > 1 && sigma(0) - sigma(1) <= kTie * sigma(0)) {
    // Every (cos θ·(μ₁, ν₁) + sin θ·(μ₂, ν₂)) attains the maximum: take the one nearest the current pair.
    const VectorXd mu2 = svd.matrixU().col(1);
    const VectorXd nu2 = svd.matrixV().col(1);
    const double alpha = (Si * mu).dot(xi_old) + (Sj * nu).dot(xj_old);
    const double beta = (Si * mu2).dot(xi_old) + (Sj * nu2).dot(xj_old);
    const double radius = std::hypot(alpha, beta);
    if (radius > kNegligible) {
      mu = (alpha * mu + beta * mu2) / radius;
      nu = (alpha * nu + beta * nu2) / radius;
    }
  }
  VectorXd xi = Si * mu;
  VectorXd xj = Sj * nu;
  align_sign(xi, xi_old);
  align_sign(xj, xj_old);
  X.col(i) = xi;
  X.col(j) = xj;
}

// YT, a complex pair: for the pair in columns (j, j+1) = (Re x, Im x), x = S a, det([u v]ᵀ[Re x Im x]) = Im(x̄ᵀ u vᵀ x)
// = aᴴ H a with the Hermitian H = (N − Nᴴ)/(2i), N = Sᴴ u vᵀ S; the maximum of |aᴴHa| over unit a is the
// eigenvector of the eigenvalue of largest modulus. The phase of x does not change |det X| or κ₂(X); it
// is aligned with the current x.
void yt_complex_update(MatrixXd& X, const PoleSpace& space, int j) {
  const MatrixXd UV = complement(X, {j, j + 1});
  const MatrixXcd& S = space.complex_basis;
  const VectorXcd a = S.adjoint() * UV.col(0).cast<cd>();
  const VectorXcd b = S.adjoint() * UV.col(1).cast<cd>();
  const MatrixXcd W = a * b.adjoint() - b * a.adjoint();  // N − Nᴴ, skew-Hermitian
  const MatrixXcd H = cd(0.0, -0.5) * W;
  const Eigen::SelfAdjointEigenSolver<MatrixXcd> eig(H);
  const VectorXd& lambda = eig.eigenvalues();  // ascending
  const Eigen::Index r = lambda.size();
  const bool top_is_last = std::abs(lambda(r - 1)) >= std::abs(lambda(0));
  const Eigen::Index top = top_is_last ? r - 1 : 0;
  if (std::abs(lambda(top)) <= kNegligible) return;
  const VectorXcd x_old = X.col(j).cast<cd>() + cd(0.0, 1.0) * X.col(j + 1).cast<cd>();
  VectorXcd coefficients = eig.eigenvectors().col(top);
  if (r > 1) {
    const Eigen::Index next = top_is_last ? r - 2 : 1;
    if (std::abs(lambda(top) - lambda(next)) <= kTie * std::abs(lambda(top))) {
      // A tied eigenvalue of the same sign: the whole unit sphere of their span attains the maximum.
      const VectorXcd e1 = eig.eigenvectors().col(top);
      const VectorXcd e2 = eig.eigenvectors().col(next);
      const cd alpha = (S * e1).dot(x_old);  // (S e₁)ᴴ x_old
      const cd beta = (S * e2).dot(x_old);
      const double radius = std::sqrt(std::norm(alpha) + std::norm(beta));
      if (radius > kNegligible) coefficients = (alpha * e1 + beta * e2) / radius;
    }
  }
  VectorXcd x = S * coefficients;
  const cd overlap = x.dot(x_old);  // xᴴ x_old
  if (std::abs(overlap) > kNegligible) x *= overlap / std::abs(overlap);
  X.col(j) = x.real();
  X.col(j + 1) = x.imag();
}

double abs_det(const MatrixXd& X) { return std::abs(Eigen::PartialPivLU<MatrixXd>(X).determinant()); }

// Real block-diagonal Λᵣ with A_cl Xᵣ = Xᵣ Λᵣ: λ on the diagonal for a real pole, [[a, b], [−b, a]] for the
// pair λ = a + ib carried as (Re x, Im x).
MatrixXd real_pole_matrix(const std::vector<cd>& poles, int n_real) {
  const auto n = static_cast<Eigen::Index>(poles.size());
  MatrixXd Lambda = MatrixXd::Zero(n, n);
  for (Eigen::Index j = 0; j < n_real; ++j) Lambda(j, j) = poles[static_cast<std::size_t>(j)].real();
  for (Eigen::Index j = n_real; j + 1 < n; j += 2) {
    const cd p = poles[static_cast<std::size_t>(j)];
    Lambda(j, j) = p.real();
    Lambda(j + 1, j + 1) = p.real();
    Lambda(j, j + 1) = p.imag();
    Lambda(j + 1, j) = -p.imag();
  }
  return Lambda;
}

}  // namespace

int numerical_rank(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return 0;
  const Eigen::JacobiSVD<MatrixXd> svd(M);
  const VectorXd& s = svd.singularValues();
  const double tol = static_cast<double>(std::max(M.rows(), M.cols())) * kEps * s(0);
  int rank = 0;
  for (Eigen::Index k = 0; k < s.size(); ++k) {
    if (s(k) > tol) ++rank;
  }
  return rank;
}

std::vector<std::pair<int, int>> tits_yang_update_order(int n_real, int n) {
  // Built 1-based as in the paper, stored 0-based.
  std::vector<std::pair<int, int>> order;
  const auto add = [&order](int i, int j) { order.emplace_back(i - 1, j - 1); };
  const auto add_complex_pairs = [&] {
    for (int c = n_real + 1; c + 1 <= n; c += 2) add(c, c + 1);
  };
  const int half = n_real / 2;
  const int odd = n_real % 2;
  // A single real pole has no real partner: KNV0 on it (as scipy does).
  const auto add_lone_real = [&] {
    if (half == 0 && n_real == 1) add(1, 1);
  };
  if (n_real > 0) add(n_real, 1);                              // the largest real index with the smallest
  for (int p = 1; p < half + odd; ++p) add(2 * p, 2 * p + 1);  // 1.a
  add_complex_pairs();                                         // 1.b
  for (int p = 1; p <= half; ++p) add(2 * p - 1, 2 * p);       // 1.c
  add_lone_real();                                             // 1.d
  add_complex_pairs();
  for (int j = 2; j < half + odd; ++j) {  // 2.a
    for (int i = 1; i <= half; ++i) add(i, i + j);
  }
  add_lone_real();  // 2.b
  add_complex_pairs();
  for (int j = 2; j < half + odd; ++j) {  // 2.c
    for (int i = half + 1; i <= n_real; ++i) add(i, i + j > n_real ? i + j - n_real : i + j);
  }
  add_lone_real();  // 2.d
  add_complex_pairs();
  for (int i = 1; i <= half; ++i) add(i, i + half);  // 3.a
  add_lone_real();                                   // 3.b
  add_complex_pairs();
  return order;
}

Assignment assign_eigenstructure(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                 const std::vector<std::complex<double>>& poles, int n_real,
                                 const PlaceOptions& options) {
  const Eigen::Index n = A.rows();
  const InputBasis basis = input_basis(B);
  const int r = basis.rank;
  const MatrixXd Lambda = real_pole_matrix(poles, n_real);
  Assignment result;

  MatrixXd X = MatrixXd::Identity(n, n);
  if (r < n) {
    // KNV step A and the start of step F: the spaces Sⱼ and an initial X. The initial column is the sum
    // of the basis vectors of Sⱼ: any single QR basis vector may share zero rows with those of other
    // poles, which stalls the sweeps (the observation recorded in scipy's implementation).
    std::vector<PoleSpace> spaces(static_cast<std::size_t>(n));
    for (Eigen::Index j = 0; j < n; ++j) {
      const cd p = poles[static_cast<std::size_t>(j)];
      PoleSpace& space = spaces[static_cast<std::size_t>(j)];
      if (j < n_real) {
        space.real_basis = admissible_space<MatrixXd>(A - p.real() * MatrixXd::Identity(n, n), basis.U1, r);
        const VectorXd x = space.real_basis.rowwise().sum();
        X.col(j) = x / x.norm();
      } else {
        space.is_complex = true;
        space.complex_basis = admissible_space<MatrixXcd>(A.cast<cd>() - p * MatrixXcd::Identity(n, n), basis.U1, r);
        const VectorXcd x = space.complex_basis.rowwise().sum();
        const VectorXcd unit = x / x.norm();
        X.col(j) = unit.real();
        X.col(j + 1) = unit.imag();
        spaces[static_cast<std::size_t>(j + 1)] = space;
        ++j;
      }
    }
    // With r = 1 every Sⱼ is a line: X is already the unique eigenvector matrix.
    if (r > 1) {
      std::vector<std::pair<int, int>> order;
      if (options.method == Method::tits_yang) {
        order = tits_yang_update_order(n_real, static_cast<int>(n));
      } else {
        for (int j = 0; j < static_cast<int>(n); ++j) order.emplace_back(j, j);
      }
      result.converged = false;
      for (int sweep = 0; sweep < options.max_sweeps && !result.converged; ++sweep) {
        const double det_before = abs_det(X);
        for (const auto& [i, j] : order) {
          const PoleSpace& space = spaces[static_cast<std::size_t>(i)];
          if (i == j) {
            knv0_update(X, space, i);
          } else if (space.is_complex) {
            yt_complex_update(X, space, i);
          } else {
            yt_real_update(X, space, spaces[static_cast<std::size_t>(j)], i, j);
          }
        }
        // Stopping rule of YT (as in scipy): relative change of |det X| with a floor of √ε.
        const double det_after = std::max(kNegligible, abs_det(X));
        const double change = std::abs(det_after - det_before) / det_after;
        result.iterations = sweep + 1;
        result.converged = change < options.relative_tolerance && det_after > kNegligible;
      }
    }
  }

  // K = Z⁺ U₀ᵀ (A − Xᵣ Λᵣ Xᵣ⁻¹) (KNV step F), as Z⁺ U₀ᵀ (A Xᵣ − Xᵣ Λᵣ) Xᵣ⁻¹ without forming Xᵣ⁻¹.
  const Eigen::PartialPivLU<MatrixXd> lu_transposed(X.transpose());
  const double rcond = lu_transposed.rcond();
  if (!(rcond > 16.0 * kEps)) {
    throw PlacementError("place: the eigenvector matrix found is numerically singular (reciprocal condition " +
                         std::to_string(rcond) + "); these poles cannot be placed robustly on this (A, B)");
  }
  const MatrixXd G = basis.U0.transpose() * (A * X - X * Lambda);  // r×n
  const MatrixXd G_times_X_inverse = lu_transposed.solve(G.transpose()).transpose();
  result.K = basis.Zpinv * G_times_X_inverse;

  result.X.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    if (j < n_real) {
      result.X.col(j) = X.col(j).cast<cd>();
    } else {
      const VectorXcd x = X.col(j).cast<cd>() + cd(0.0, 1.0) * X.col(j + 1).cast<cd>();
      const double norm = x.norm();
      result.X.col(j) = x / norm;
      result.X.col(j + 1) = x.conjugate() / norm;
      ++j;
    }
  }
  return result;
}

}  // namespace srpctl::placement::detail
