// Zero-order hold against Octave's c2d(..., 'zoh') (tests/reference/control/c2d_reference.m).
#include "srpctl/control/discretize.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "srpctl/control/errors.hpp"
#include "test_util.hpp"

using Eigen::MatrixXd;
using srpctl::control::c2d_zoh;
using srpctl::control::test::from_rows;
using srpctl::control::test::rel_diff;

namespace {

struct C2dReference {
  const char* name;
  int n, m;
  double T;
  std::vector<double> A, B, Ad, Bd;
};

const std::vector<C2dReference> kC2dReferences = {
#include "c2d_reference.inc"
};

// Octave's expm (Padé 8 with balancing) and ours agree to this normwise relative accuracy.
constexpr double kTol = 1e-12;

}  // namespace

TEST_CASE("c2d_zoh matches Octave c2d on the paper, gravity-gradient, stiff and large-norm models", "[c2d]") {
  REQUIRE(kC2dReferences.size() == 8);
  for (const auto& r : kC2dReferences) {
    INFO(r.name);
    const MatrixXd A = from_rows(r.A, r.n, r.n);
    const MatrixXd B = from_rows(r.B, r.n, r.m);
    const auto d = c2d_zoh(A, B, r.T);
    CHECK(rel_diff(d.A, from_rows(r.Ad, r.n, r.n)) <= kTol);
    CHECK(rel_diff(d.B, from_rows(r.Bd, r.n, r.m)) <= kTol);
    CHECK(d.G.cols() == 0);
    CHECK(d.sample_time_s == r.T);
  }
}

TEST_CASE("c2d_zoh of the paper model matches its closed form", "[c2d]") {
  // A = [[0, I], [w^2 I, 0]]: per axis A_d = [[cosh wT, sinh(wT)/w], [w sinh wT, cosh wT]],
  // B_d = [(cosh wT - 1)/w^2; sinh(wT)/w].
  const double w2 = srpctl::control::test::paper_w2_1_s2();
  const double w = std::sqrt(w2), T = 0.1;
  MatrixXd A = MatrixXd::Zero(4, 4);
  A.topRightCorner(2, 2).setIdentity();
  A.bottomLeftCorner(2, 2) = w2 * MatrixXd::Identity(2, 2);
  MatrixXd B = MatrixXd::Zero(4, 2);
  B.bottomRows(2).setIdentity();
  const auto d = c2d_zoh(A, B, T);
  const double c = std::cosh(w * T), s = std::sinh(w * T);
  for (int axis = 0; axis < 2; ++axis) {
    CHECK(std::abs(d.A(axis, axis) - c) <= 1e-15);
    CHECK(std::abs(d.A(axis, axis + 2) - s / w) <= 1e-15 * T);
    CHECK(std::abs(d.A(axis + 2, axis) - w * s) <= 1e-15 * w2 * T);
    // (cosh wT - 1)/w^2 = T^2/2 (1 + (wT)^2/12 + ...): evaluate the series, cancellation-free.
    const double x = w2 * T * T;
    CHECK(std::abs(d.B(axis, axis) - T * T / 2.0 * (1.0 + x / 12.0 + x * x / 360.0)) <= 1e-15 * T * T);
    CHECK(std::abs(d.B(axis + 2, axis) - s / w) <= 1e-15 * T);
  }
}

TEST_CASE("c2d_zoh of the gravity-gradient model matches its closed form for short and long samples", "[c2d]") {
  // In the radial/along-track frame P = [r_hat, t_hat] the position block mu/r^3 (3 r_hat r_hat^T - I)
  // is diag(2 w^2, -w^2): a saddle (cosh/sinh) and an oscillator (cos/sin) per axis, with
  // A_d = [[C, S], [k S, C]], B_d = [(C - 1)/k; S], (C - 1)/k = 2 sinh^2(lT/2)/l^2 resp. 2 sin^2(wT/2)/w^2.
  const double w2 = srpctl::control::test::paper_w2_1_s2();
  const Eigen::Vector2d r_hat = Eigen::Vector2d(4292.8714e3, 8924.1676e3).normalized();
  Eigen::Matrix2d P;
  P << r_hat(0), -r_hat(1), r_hat(1), r_hat(0);
  MatrixXd A = MatrixXd::Zero(4, 4);
  A.topRightCorner(2, 2).setIdentity();
  A.bottomLeftCorner(2, 2) = w2 * (3.0 * r_hat * r_hat.transpose() - Eigen::Matrix2d::Identity());
  MatrixXd B = MatrixXd::Zero(4, 2);
  B.bottomRows(2).setIdentity();
  for (double T : {0.1, 60.0, 600.0, 6000.0}) {
    INFO("T = " << T << " s");
    MatrixXd Ad_modal = MatrixXd::Zero(4, 4), Bd_modal = MatrixXd::Zero(4, 2);
    for (int axis = 0; axis < 2; ++axis) {
      const double k = axis == 0 ? 2.0 * w2 : -w2;
      const double l = std::sqrt(std::abs(k));
      const double C = axis == 0 ? std::cosh(l * T) : std::cos(l * T);
      const double S = (axis == 0 ? std::sinh(l * T) : std::sin(l * T)) / l;
      const double half = axis == 0 ? std::sinh(l * T / 2.0) : std::sin(l * T / 2.0);
      Ad_modal(axis, axis) = C;
      Ad_modal(axis, axis + 2) = S;
      Ad_modal(axis + 2, axis) = k * S;
      Ad_modal(axis + 2, axis + 2) = C;
      Bd_modal(axis, axis) = 2.0 * half * half / (l * l);
      Bd_modal(axis + 2, axis) = S;
    }
    MatrixXd PP = MatrixXd::Zero(4, 4);
    PP.topLeftCorner(2, 2) = P;
    PP.bottomRightCorner(2, 2) = P;
    const auto d = c2d_zoh(A, B, T);
    CHECK(rel_diff(d.A, PP * Ad_modal * PP.transpose()) <= 1e-14);
    CHECK(rel_diff(d.B, PP * Bd_modal * P.transpose()) <= 1e-14);
  }
}

TEST_CASE("c2d_zoh with a disturbance input equals the discretization of [B G]", "[c2d]") {
  const auto& r = kC2dReferences.at(1);  // gravity-gradient 2D
  const MatrixXd A = from_rows(r.A, r.n, r.n);
  const MatrixXd B = from_rows(r.B, r.n, r.m);
  const MatrixXd G = (MatrixXd(4, 1) << 0.0, 0.0, 0.6, 0.8).finished();
  MatrixXd BG(4, 3);
  BG << B, G;
  const auto d = c2d_zoh(A, B, G, r.T);
  const auto e = c2d_zoh(A, BG, r.T);
  CHECK(d.A == e.A);
  CHECK(rel_diff(d.B, e.B.leftCols(2)) <= 1e-15);
  CHECK(rel_diff(d.G, e.B.rightCols(1)) <= 1e-15);
}

TEST_CASE("c2d_zoh rejects bad shapes and sample times", "[c2d]") {
  const MatrixXd A = MatrixXd::Zero(2, 2), B = MatrixXd::Ones(2, 1);
  using srpctl::control::InvalidInputError;
  CHECK_THROWS_AS(c2d_zoh(A, B, 0.0), InvalidInputError);
  CHECK_THROWS_AS(c2d_zoh(A, B, -1.0), InvalidInputError);
  CHECK_THROWS_AS(c2d_zoh(A, B, NAN), InvalidInputError);
  CHECK_THROWS_AS(c2d_zoh(A, MatrixXd::Ones(3, 1), 0.1), InvalidInputError);
  CHECK_THROWS_AS(c2d_zoh(MatrixXd::Zero(2, 3), B, 0.1), InvalidInputError);
}

// Not run by default: prints the distance from Octave per model (for the report).
TEST_CASE("c2d accuracy report", "[.report]") {
  for (const auto& r : kC2dReferences) {
    const auto d = c2d_zoh(from_rows(r.A, r.n, r.n), from_rows(r.B, r.n, r.m), r.T);
    std::printf("%-32s dAd %.2e  dBd %.2e\n", r.name, rel_diff(d.A, from_rows(r.Ad, r.n, r.n)),
                rel_diff(d.B, from_rows(r.Bd, r.n, r.m)));
  }
}
