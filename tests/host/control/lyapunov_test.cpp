// Lyapunov and Stein equations: residuals, symmetry, and closed-form cases.
#include "srpctl/control/lyapunov.hpp"

#include <catch2/catch.hpp>
#include <random>

#include "srpctl/control/errors.hpp"

using Eigen::MatrixXd;
using namespace srpctl::control;

namespace {

MatrixXd random_matrix(Eigen::Index n, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixXd M(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) M(i, j) = u(gen);
  return M;
}

}  // namespace

TEST_CASE("continuous Lyapunov solution has a small residual and is symmetric", "[lyapunov]") {
  for (Eigen::Index n : {1, 4, 20}) {
    const MatrixXd A = random_matrix(n, 3) - 2.0 * static_cast<double>(n) * MatrixXd::Identity(n, n) / 3.0;
    const MatrixXd W = random_matrix(n, 5);
    const MatrixXd C = W * W.transpose();
    const MatrixXd X = solve_continuous_lyapunov(A, C);
    const MatrixXd res = A.transpose() * X + X * A + C;
    CHECK(res.norm() <= 1e-13 * (C.norm() + 2.0 * (A.transpose() * X).norm()));
    CHECK(X == X.transpose());
    // Stable A and C >= 0 give X >= 0 (X is the observability Gramian).
    CHECK(Eigen::SelfAdjointEigenSolver<MatrixXd>(X).eigenvalues().minCoeff() >= -1e-12 * X.norm());
  }
}

TEST_CASE("discrete Lyapunov solution has a small residual and matches the series", "[lyapunov]") {
  const Eigen::Index n = 6;
  const MatrixXd A = 0.3 * random_matrix(n, 9);
  const MatrixXd W = random_matrix(n, 10);
  const MatrixXd C = W * W.transpose();
  const MatrixXd X = solve_discrete_lyapunov(A, C);
  CHECK((A.transpose() * X * A - X + C).norm() <= 1e-13 * (C.norm() + X.norm()));
  // X = sum_k (A^T)^k C A^k, converging geometrically for rho(A) < 1.
  MatrixXd S = MatrixXd::Zero(n, n), P = MatrixXd::Identity(n, n);
  for (int k = 0; k < 200; ++k) {
    S += P.transpose() * C * P;
    P = P * A;
  }
  CHECK((X - S).norm() <= 1e-13 * S.norm());
}

TEST_CASE("scalar Lyapunov and Stein equations match their closed forms", "[lyapunov]") {
  const MatrixXd a = MatrixXd::Constant(1, 1, -0.7);
  const MatrixXd c = MatrixXd::Constant(1, 1, 2.0);
  CHECK(std::abs(solve_continuous_lyapunov(a, c)(0, 0) - 2.0 / 1.4) <= 1e-15);
  CHECK(std::abs(solve_discrete_lyapunov(a, c)(0, 0) - 2.0 / (1.0 - 0.49)) <= 1e-15);
}

TEST_CASE("singular Lyapunov equations are reported", "[lyapunov]") {
  // Eigenvalues +-i: lambda_i + lambda_j = 0. Rotation: lambda_i lambda_j = 1.
  const MatrixXd osc = (MatrixXd(2, 2) << 0, 1, -1, 0).finished();
  CHECK_THROWS_AS(solve_continuous_lyapunov(osc, MatrixXd::Identity(2, 2)), InfeasibleError);
  CHECK_THROWS_AS(solve_discrete_lyapunov(osc, MatrixXd::Identity(2, 2)), InfeasibleError);
  CHECK_THROWS_AS(solve_continuous_lyapunov(MatrixXd::Zero(2, 3), MatrixXd::Zero(2, 3)), InvalidInputError);
}
