#include "srpctl/control/lyapunov.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <limits>

#include "srpctl/control/errors.hpp"
#include "srpctl/control/format.hpp"

namespace srpctl::control {
namespace {

using Eigen::Index;
using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using cd = std::complex<double>;

constexpr double kSingularFactor = 1e3;

struct SchurData {
  MatrixXcd U, T, F;  // A = U T U^*, F = -U^* C U
};

SchurData prepare(const MatrixXd& A, const MatrixXd& C, const char* what) {
  if (A.rows() != A.cols()) throw InvalidInputError(std::string(what) + ": A is not square");
  if (C.rows() != A.rows() || C.cols() != A.cols())
    throw InvalidInputError(std::string(what) + ": C does not match the size of A");
  if (!A.allFinite() || !C.allFinite()) throw InvalidInputError(std::string(what) + ": non-finite entries");
  const Eigen::ComplexSchur<MatrixXcd> schur(A.cast<cd>());
  if (schur.info() != Eigen::Success) throw InfeasibleError(std::string(what) + ": Schur form did not converge");
  SchurData d{schur.matrixU(), schur.matrixT(), MatrixXcd()};
  d.T.triangularView<Eigen::StrictlyLower>().setZero();
  d.F = -(d.U.adjoint() * C.cast<cd>() * d.U);
  return d;
}

MatrixXd finish(const SchurData& d, const MatrixXcd& Y) {
  const MatrixXd X = (d.U * Y * d.U.adjoint()).real();
  return 0.5 * (X + X.transpose());
}

}  // namespace

MatrixXd solve_continuous_lyapunov(const MatrixXd& A, const MatrixXd& C) {
  const SchurData d = prepare(A, C, "continuous Lyapunov equation");
  const Index n = A.rows();
  const double tiny =
      kSingularFactor * std::numeric_limits<double>::epsilon() * std::max(A.norm(), std::numeric_limits<double>::min());
  // T^* Y + Y T = F, column j: (T^* + t_jj I) y_j = f_j - sum_{k<j} t_kj y_k  (lower triangular).
  MatrixXcd Y = MatrixXcd::Zero(n, n);
  const MatrixXcd Tadj = d.T.adjoint();
  for (Index j = 0; j < n; ++j) {
    Eigen::VectorXcd rhs = d.F.col(j);
    if (j > 0) rhs.noalias() -= Y.leftCols(j) * d.T.col(j).head(j);
    MatrixXcd L = Tadj;
    L.diagonal().array() += d.T(j, j);
    const double pivot = L.diagonal().cwiseAbs().minCoeff();
    if (pivot <= tiny)
      throw InfeasibleError("continuous Lyapunov equation is singular: A has eigenvalues lambda_i + lambda_j = " +
                            format_sci(pivot) + " ~ 0");
    Y.col(j) = L.triangularView<Eigen::Lower>().solve(rhs);
  }
  return finish(d, Y);
}

MatrixXd solve_discrete_lyapunov(const MatrixXd& A, const MatrixXd& C) {
  const SchurData d = prepare(A, C, "discrete Lyapunov equation");
  const Index n = A.rows();
  const double scale = std::max(1.0, A.norm() * A.norm());
  const double tiny = kSingularFactor * std::numeric_limits<double>::epsilon() * scale;
  // T^* Y T - Y = F, column j: (t_jj T^* - I) y_j = f_j - T^* sum_{k<j} y_k t_kj.
  MatrixXcd Y = MatrixXcd::Zero(n, n);
  const MatrixXcd Tadj = d.T.adjoint();
  for (Index j = 0; j < n; ++j) {
    Eigen::VectorXcd rhs = d.F.col(j);
    if (j > 0) rhs.noalias() -= Tadj * (Y.leftCols(j) * d.T.col(j).head(j));
    MatrixXcd L = d.T(j, j) * Tadj;
    L.diagonal().array() -= 1.0;
    const double pivot = L.diagonal().cwiseAbs().minCoeff();
    if (pivot <= tiny)
      throw InfeasibleError("discrete Lyapunov equation is singular: A has eigenvalues lambda_i lambda_j = 1 (margin " +
                            format_sci(pivot) + ")");
    Y.col(j) = L.triangularView<Eigen::Lower>().solve(rhs);
  }
  return finish(d, Y);
}

}  // namespace srpctl::control
