// Ordered Schur form: a unitary similarity, triangular, with the selected eigenvalues leading.
#include "srpctl/control/schur.hpp"

#include <catch2/catch.hpp>
#include <random>

using Eigen::MatrixXd;
using srpctl::control::ordered_schur;

TEST_CASE("ordered_schur moves the selected eigenvalues first and stays a similarity", "[schur]") {
  std::mt19937_64 gen(42);
  std::normal_distribution<double> g(0.0, 1.0);
  for (Eigen::Index n : {2, 5, 12, 40}) {
    MatrixXd M(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index j = 0; j < n; ++j) M(i, j) = g(gen);
    const auto s = ordered_schur(M, [](std::complex<double> z) { return z.real() < 0.0; });
    const Eigen::Index N = n;
    // Similarity and unitarity to working precision.
    CHECK((s.U * s.T * s.U.adjoint() - M.cast<std::complex<double>>()).norm() <=
          1e-13 * M.norm() * static_cast<double>(N));
    CHECK((s.U.adjoint() * s.U - Eigen::MatrixXcd::Identity(N, N)).norm() <= 1e-13 * static_cast<double>(N));
    CHECK(s.T.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm() == 0.0);
    // Ordering and count against an independent eigenvalue solver.
    const Eigen::VectorXcd ev = Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues();
    const Eigen::Index stable = (ev.real().array() < 0.0).count();
    CHECK(s.selected == stable);
    for (Eigen::Index i = 0; i < N; ++i) CHECK((s.T(i, i).real() < 0.0) == (i < stable));
    // The leading columns span an invariant subspace: M U1 = U1 T11.
    const Eigen::MatrixXcd U1 = s.U.leftCols(stable);
    CHECK((M.cast<std::complex<double>>() * U1 - U1 * s.T.topLeftCorner(stable, stable)).norm() <=
          1e-12 * M.norm() * static_cast<double>(N));
  }
}
