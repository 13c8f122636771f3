// Controllability/observability staircase on systems with known (hidden) uncontrollable modes.
#include "srpctl/control/structure.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <string>

#include "srpctl/control/errors.hpp"
#include "test_util.hpp"

using Eigen::MatrixXd;
using namespace srpctl::control;

namespace {

// An orthogonal matrix (QR of a fixed dense matrix) to hide the modal structure.
MatrixXd rotation(Eigen::Index n) {
  MatrixXd M(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      M(i, j) = std::sin(1.0 + 3.0 * static_cast<double>(i) + 7.0 * static_cast<double>(j));
  return Eigen::HouseholderQR<MatrixXd>(M).householderQ();
}

bool contains(const std::vector<std::complex<double>>& v, std::complex<double> z, double tol) {
  return std::any_of(v.begin(), v.end(), [&](auto w) { return std::abs(w - z) <= tol; });
}

// A = V diag(0.3, -1, 2, -4) V^T with B exciting only the modes -1 and 2 (and the mode -4 not at all
// through B but via the coupling in the third column of the upper triangle).
struct HiddenModes {
  MatrixXd A, B;
};

HiddenModes hidden_modes() {
  // Block triangular in modal coordinates: [[A_c, *], [0, A_u]], A_c = [[-1, 1], [0, 2]], A_u = diag(0.3, -4).
  MatrixXd T = MatrixXd::Zero(4, 4);
  T << -1, 1, 0.5, 2, 0, 2, -1, 0.7, 0, 0, 0.3, 0, 0, 0, 0, -4;
  MatrixXd Bm = MatrixXd::Zero(4, 1);
  Bm << 0.2, 1.0, 0.0, 0.0;
  const MatrixXd V = rotation(4);
  return {V * T * V.transpose(), V * Bm};
}

}  // namespace

TEST_CASE("controllability finds the rank and the uncontrollable modes of a hidden block-triangular system",
          "[structure]") {
  const auto sys = hidden_modes();
  const auto c = controllability(sys.A, sys.B);
  CHECK(c.states == 4);
  CHECK(c.rank == 2);
  REQUIRE(c.deficient_modes.size() == 2);
  CHECK(contains(c.deficient_modes, 0.3, 1e-12));
  CHECK(contains(c.deficient_modes, -4.0, 1e-12));
  CHECK_FALSE(c.full_rank());
}

TEST_CASE("stabilizability depends on the time domain of the uncontrollable modes", "[structure]") {
  const auto sys = hidden_modes();
  // Mode 0.3: unstable in continuous time, stable in discrete time; -4 the other way round.
  const auto bad_c = unstable_deficient_modes(controllability(sys.A, sys.B), TimeDomain::continuous);
  REQUIRE(bad_c.size() == 1);
  CHECK(std::abs(bad_c[0] - 0.3) <= 1e-12);
  const auto bad_d = unstable_deficient_modes(controllability(sys.A, sys.B), TimeDomain::discrete);
  REQUIRE(bad_d.size() == 1);
  CHECK(std::abs(bad_d[0] + 4.0) <= 1e-12);
  CHECK_FALSE(is_stabilizable(sys.A, sys.B, TimeDomain::continuous));
  CHECK_FALSE(is_stabilizable(sys.A, sys.B, TimeDomain::discrete));
  try {
    require_stabilizable(sys.A, sys.B, TimeDomain::continuous);
    FAIL("expected InfeasibleError");
  } catch (const InfeasibleError& e) {
    const std::string what = e.what();
    CHECK(what.find("(A,B) not stabilizable") != std::string::npos);
    CHECK(what.find("0.3") != std::string::npos);
    CHECK(what.find("uncontrollable") != std::string::npos);
  }
}

TEST_CASE("observability is controllability of the dual and names the unobservable modes", "[structure]") {
  const auto sys = hidden_modes();
  const MatrixXd A = sys.A.transpose();
  const MatrixXd C = sys.B.transpose();
  const auto o = observability(A, C);
  CHECK(o.rank == 2);
  CHECK(contains(o.deficient_modes, 0.3, 1e-12));
  CHECK(contains(o.deficient_modes, -4.0, 1e-12));
  CHECK_FALSE(is_detectable(A, C, TimeDomain::continuous));
  // Measuring everything makes it observable.
  CHECK(observability(A, MatrixXd::Identity(4, 4)).full_rank());
  CHECK(is_detectable(A, MatrixXd::Identity(4, 4), TimeDomain::discrete));
}

TEST_CASE("controllability handles repeated eigenvalues where a per-eigenvalue test is fragile", "[structure]") {
  // A = I_3 and one input: only one direction is reachable; the mode 1 is uncontrollable twice.
  const MatrixXd A = MatrixXd::Identity(3, 3);
  const MatrixXd B = (MatrixXd(3, 1) << 1.0, 2.0, -1.0).finished();
  const auto c = controllability(A, B);
  CHECK(c.rank == 1);
  REQUIRE(c.deficient_modes.size() == 2);
  CHECK(std::abs(c.deficient_modes[0] - 1.0) <= 1e-14);
  CHECK(std::abs(c.deficient_modes[1] - 1.0) <= 1e-14);
  // A Jordan block with input at its end is controllable although the eigenvalue is defective.
  MatrixXd J = MatrixXd::Identity(3, 3);
  J(0, 1) = J(1, 2) = 1.0;
  CHECK(controllability(J, (MatrixXd(3, 1) << 0, 0, 1).finished()).full_rank());
  CHECK(controllability(J, (MatrixXd(3, 1) << 1, 0, 0).finished()).rank == 1);
}

TEST_CASE("the paper and gravity-gradient models are controllable by two accelerations and observable from position",
          "[structure]") {
  const double w2 = test::paper_w2_1_s2();
  MatrixXd A = MatrixXd::Zero(4, 4);
  A.topRightCorner(2, 2).setIdentity();
  A.bottomLeftCorner(2, 2) = w2 * MatrixXd::Identity(2, 2);
  MatrixXd B = MatrixXd::Zero(4, 2);
  B.bottomRows(2).setIdentity();
  MatrixXd C = MatrixXd::Zero(2, 4);
  C.leftCols(2).setIdentity();
  CHECK(controllability(A, B).full_rank());
  CHECK(observability(A, C).full_rank());
  // Velocity-only measurement of the paper model: position is unobservable up to the saddle modes
  // +-w, which are observable through the velocity; still full rank since w^2 != 0.
  MatrixXd Cv = MatrixXd::Zero(2, 4);
  Cv.rightCols(2).setIdentity();
  CHECK(observability(A, Cv).full_rank());
  // Only along-track thrust on the decoupled paper model leaves the radial axis (modes +-w) uncontrollable.
  const auto c = controllability(A, B.rightCols(1));
  CHECK(c.rank == 2);
  REQUIRE(c.deficient_modes.size() == 2);
  CHECK(std::abs(c.deficient_modes[0] - std::sqrt(w2)) <= 1e-6 * std::sqrt(w2));
  CHECK(std::abs(c.deficient_modes[1] + std::sqrt(w2)) <= 1e-6 * std::sqrt(w2));
}

TEST_CASE("the rank tolerance is relative to the scale of (A, B)", "[structure]") {
  // A weakly coupled mode: coupling 1e-13 relative to the data is below the default tolerance 1e-10,
  // 1e-6 is above it; scaling the whole problem by 1e8 or 1e-8 changes nothing.
  for (double scale : {1.0, 1e8, 1e-8}) {
    for (double eps : {1e-13, 1e-6}) {
      // u drives x1; x1 drives x2 through the coupling eps.
      const MatrixXd A = scale * (MatrixXd(2, 2) << -1, 0, eps, 0.5).finished();
      const MatrixXd B = scale * (MatrixXd(2, 1) << 1, 0).finished();
      const auto c = controllability(A, B);
      CHECK(c.rank == (eps > 1e-10 ? 2 : 1));
    }
  }
}

TEST_CASE("controllability rejects mismatched shapes", "[structure]") {
  CHECK_THROWS_AS(controllability(MatrixXd::Zero(3, 3), MatrixXd::Zero(2, 1)), InvalidInputError);
  CHECK_THROWS_AS(observability(MatrixXd::Zero(3, 3), MatrixXd::Zero(1, 2)), InvalidInputError);
}
