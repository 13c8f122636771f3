// Matrix exponential against closed forms and identities (the Octave comparison is in discretize_test).
#include "srpctl/control/expm.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "srpctl/control/errors.hpp"
#include "test_util.hpp"

using Eigen::MatrixXd;
using srpctl::control::expm;
using srpctl::control::test::rel_diff;

namespace {

constexpr double kU = 0x1p-53;  // unit roundoff

MatrixXd random_matrix(Eigen::Index n, double scale, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixXd M(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) M(i, j) = scale * u(gen);
  return M;
}

}  // namespace

TEST_CASE("expm of the zero matrix is the identity", "[expm]") {
  for (Eigen::Index n : {1, 3, 7}) {
    CHECK(expm(MatrixXd::Zero(n, n)) == MatrixXd::Identity(n, n));
    CHECK(expm(random_matrix(n, 3.0, 11) * 0.0) == MatrixXd::Identity(n, n));
  }
}

TEST_CASE("expm of a diagonal matrix is the exponential of its entries", "[expm]") {
  const Eigen::VectorXd d = (Eigen::VectorXd(5) << -30.0, -1.0, 1e-9, 0.5, 12.0).finished();
  const MatrixXd E = expm(d.asDiagonal().toDenseMatrix());
  for (Eigen::Index i = 0; i < 5; ++i) {
    INFO("d = " << d(i) << ", relative error " << std::abs(E(i, i) - std::exp(d(i))) / std::exp(d(i)));
    // Normwise backward stability (||dA|| ~ u ||A||) allows a relative error ~ u ||A|| in e^{d_i}.
    CHECK(std::abs(E(i, i) - std::exp(d(i))) <= 20.0 * kU * 30.0 * std::exp(d(i)));
  }
  CHECK((E - MatrixXd(E.diagonal().asDiagonal())).norm() == 0.0);
}

TEST_CASE("expm matches the closed form of the Moler-Van Loan example", "[expm]") {
  // A = [[-49, 24], [-64, 31]] = V diag(-1, -17) V^-1, V = [[1, 3], [2, 4]].
  const MatrixXd A = (MatrixXd(2, 2) << -49, 24, -64, 31).finished();
  const MatrixXd V = (MatrixXd(2, 2) << 1, 3, 2, 4).finished();
  const MatrixXd D = (MatrixXd(2, 2) << std::exp(-1.0), 0, 0, std::exp(-17.0)).finished();
  const MatrixXd exact = V * D * V.inverse();
  // The exponential is ill conditioned here (kappa_exp ~ 1e2 ||A||): measured 2.1e-14.
  INFO("relative error " << rel_diff(expm(A), exact));
  CHECK(rel_diff(expm(A), exact) <= 1e-13);
}

TEST_CASE("expm does not overscale a highly non-normal matrix", "[expm]") {
  // A = [[1, b], [0, -1]]: e^A = [[e, b sinh(1)], [0, 1/e]]. Scaling by ||A|| ~ b would square
  // ~log2(b) times and lose the small diagonal entry; Al-Mohy & Higham (2009) section 1 example.
  for (double b : {1e4, 1e8, 1e12}) {
    const MatrixXd A = (MatrixXd(2, 2) << 1, b, 0, -1).finished();
    const MatrixXd E = expm(A);
    CHECK(std::abs(E(0, 0) - std::exp(1.0)) <= 1e-14 * std::exp(1.0));
    CHECK(std::abs(E(1, 1) - std::exp(-1.0)) <= 1e-14 * std::exp(-1.0));
    CHECK(std::abs(E(0, 1) - b * std::sinh(1.0)) <= 1e-14 * b * std::sinh(1.0));
    CHECK(E(1, 0) == 0.0);
  }
}

TEST_CASE("expm of a rotation generator is the rotation", "[expm]") {
  for (double theta : {1e-6, 0.3, 2.0, 40.0}) {
    const MatrixXd A = (MatrixXd(2, 2) << 0, -theta, theta, 0).finished();
    const MatrixXd R =
        (MatrixXd(2, 2) << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta)).finished();
    CHECK(rel_diff(expm(A), R) <= 1e-14 * std::max(1.0, theta));
  }
}

TEST_CASE("expm satisfies e^{A(s+t)} = e^{As} e^{At}", "[expm]") {
  // Commuting arguments; every Padé degree (small to large norms) is exercised.
  for (double scale : {1e-3, 0.05, 0.3, 1.0, 4.0}) {
    const MatrixXd A = random_matrix(6, scale, 7);
    const double s = 0.37, t = 1.21;
    const MatrixXd lhs = expm(A * (s + t));
    const MatrixXd rhs = expm(A * s) * expm(A * t);
    CHECK(rel_diff(lhs, rhs) <= 1e-13);
    // e^{-A} e^{A} = I
    CHECK((expm(-A) * expm(A) - MatrixXd::Identity(6, 6)).norm() <= 1e-13 * std::exp(2.0 * A.norm()));
  }
}

TEST_CASE("expm of a matrix whose powers overflow scales safely", "[expm]") {
  // ||A|| = 1e80: A^4 overflows double, so the degree and scaling fall back to ||A||_1.
  const MatrixXd A = -1e80 * MatrixXd::Identity(3, 3) + 1e79 * MatrixXd::Ones(3, 3);
  const MatrixXd E = expm(A);
  CHECK(E.allFinite());
  CHECK(E.cwiseAbs().maxCoeff() == 0.0);  // e^{-7e79}: underflows to exactly zero
  // A genuinely overflowing exponential is an error, not an inf.
  CHECK_THROWS_AS(expm(MatrixXd::Constant(1, 1, 800.0)), srpctl::control::InvalidInputError);
}

TEST_CASE("expm rejects non-square and non-finite input", "[expm]") {
  CHECK_THROWS_AS(expm(MatrixXd::Zero(2, 3)), srpctl::control::InvalidInputError);
  MatrixXd A = MatrixXd::Zero(2, 2);
  A(0, 1) = NAN;
  CHECK_THROWS_AS(expm(A), srpctl::control::InvalidInputError);
}
