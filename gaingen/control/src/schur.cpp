#include "srpctl/control/schur.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Jacobi>

#include "srpctl/control/errors.hpp"

namespace srpctl::control {

OrderedSchur ordered_schur(const Eigen::MatrixXd& M, const std::function<bool(std::complex<double>)>& select) {
  if (M.rows() != M.cols()) throw InvalidInputError("ordered_schur: matrix is not square");
  if (!M.allFinite()) throw InvalidInputError("ordered_schur: matrix has non-finite entries");
  const Eigen::Index N = M.rows();
  OrderedSchur out;
  if (N == 0) return out;
  const Eigen::ComplexSchur<Eigen::MatrixXcd> schur(M.cast<std::complex<double>>());
  if (schur.info() != Eigen::Success) throw InfeasibleError("Schur decomposition did not converge");
  out.T = schur.matrixT();
  out.U = schur.matrixU();
  // Strictly lower part is zero by construction; keep it exactly zero through the swaps.
  out.T.triangularView<Eigen::StrictlyLower>().setZero();

  Eigen::Index k = 0;  // next free leading position
  for (Eigen::Index i = 0; i < N; ++i) {
    if (!select(out.T(i, i))) continue;
    // Bubble the selected eigenvalue from i up to k, one adjacent swap at a time.
    for (Eigen::Index j = i; j > k; --j) {
      const Eigen::Index p = j - 1;
      const std::complex<double> t11 = out.T(p, p);
      const std::complex<double> t22 = out.T(j, j);
      // G(:,0) is the unit eigenvector of [[t11, t12], [0, t22]] for t22 (ZTREXC): G^* [t12; t22 - t11] = [r; 0].
      Eigen::JacobiRotation<std::complex<double>> G;
      G.makeGivens(out.T(p, j), t22 - t11);
      out.T.applyOnTheLeft(p, j, G.adjoint());
      out.T.applyOnTheRight(p, j, G);
      out.U.applyOnTheRight(p, j, G);
      out.T(p, p) = t22;
      out.T(j, j) = t11;
      out.T(j, p) = 0.0;
    }
    ++k;
  }
  out.selected = k;
  return out;
}

}  // namespace srpctl::control
