// H-infinity state feedback (control/hinf.hpp) against Octave's care/dare (SLICOT SB02OD) with an
// independent bisection (tests/reference/control/hinf_reference.m), against closed forms of gamma_min,
// the defining identities of the solution at gamma, and one test per failure mode.
#include "srpctl/control/hinf.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "srpctl/control/errors.hpp"
#include "test_util.hpp"

using Eigen::MatrixXd;
using namespace srpctl::control;
using test::from_rows;
using test::rel_diff;

namespace {

struct HinfReference {
  const char* name;
  bool discrete;
  int n, m, q;
  double gamma_min, gamma;  // Octave's bisection (relative 1e-10) and 1.1 times it
  std::vector<double> A, B, G, Q, R, X, K;
};

const std::vector<HinfReference> kHinfReferences = {
#include "hinf_reference.inc"
};

// gamma_min: ours is bisected to 1e-6 (HinfOptions), Octave's to 1e-10; both return the feasible end.
// Measured: at most 6.6e-7 relative apart (paper, leo-cubesat; the others below 6e-7).
constexpr double kGammaTol = 2e-6;
// X and K at the same gamma (1.1 gamma_min) against SLICOT, normwise relative. Measured (host Release):
// between 1e-14 and 1e-12 for the discrete games and the oscillator, below 1e-14 elsewhere; tested with a
// factor 10 of margin for the other presets.
constexpr double kSolutionTol = 1e-11;
// Relative residual, computed here from the equation (riccati.hpp's normalization). Measured: <= 1e-16.
constexpr double kHinfResidualTol = 1e-14;

struct HinfProblem {
  MatrixXd A, B, G, Q, R, X, K;
};

HinfProblem load(const HinfReference& r) {
  return {from_rows(r.A, r.n, r.n), from_rows(r.B, r.n, r.m), from_rows(r.G, r.n, r.q), from_rows(r.Q, r.n, r.n),
          from_rows(r.R, r.m, r.m), from_rows(r.X, r.n, r.n), from_rows(r.K, r.m, r.n)};
}

const HinfReference& reference(const std::string& name) {
  const auto it = std::find_if(kHinfReferences.begin(), kHinfReferences.end(),
                               [&](const HinfReference& r) { return r.name == name; });
  REQUIRE(it != kHinfReferences.end());
  return *it;
}

GammaSearch gamma_min(const HinfReference& r, const HinfProblem& p) {
  return r.discrete ? hinf_gamma_min_discrete(p.A, p.B, p.G, p.Q, p.R)
                    : hinf_gamma_min_continuous(p.A, p.B, p.G, p.Q, p.R);
}

HinfSolution solve(const HinfReference& r, const HinfProblem& p, double gamma) {
  return r.discrete ? hinf_dare(p.A, p.B, p.G, p.Q, p.R, gamma) : hinf_care(p.A, p.B, p.G, p.Q, p.R, gamma);
}

bool feasible(const HinfReference& r, const HinfProblem& p, double gamma) {
  return r.discrete ? hinf_dare_feasible(p.A, p.B, p.G, p.Q, p.R, gamma)
                    : hinf_care_feasible(p.A, p.B, p.G, p.Q, p.R, gamma);
}

// The game Riccati residual, relative, written out from the equations of hinf.hpp.
double game_residual(const HinfReference& r, const HinfProblem& p, double gamma, const MatrixXd& X) {
  if (!r.discrete) {
    const MatrixXd M = p.B * p.R.inverse() * p.B.transpose() - p.G * p.G.transpose() / (gamma * gamma);
    const MatrixXd AtX = p.A.transpose() * X;
    const MatrixXd res = AtX + AtX.transpose() - X * M * X + p.Q;
    return res.norm() / (p.Q.norm() + 2.0 * AtX.norm() + (X * M * X).norm());
  }
  MatrixXd Bt(r.n, r.m + r.q);
  Bt << p.B, p.G;
  MatrixXd Rt = MatrixXd::Zero(r.m + r.q, r.m + r.q);
  Rt.topLeftCorner(r.m, r.m) = p.R;
  Rt.bottomRightCorner(r.q, r.q) = -gamma * gamma * MatrixXd::Identity(r.q, r.q);
  const MatrixXd N = Bt.transpose() * X * p.A;
  const MatrixXd quad = N.transpose() * (Rt + Bt.transpose() * X * Bt).fullPivLu().solve(N);
  const MatrixXd AtXA = p.A.transpose() * X * p.A;
  return (AtXA - X - quad + p.Q).norm() / (p.Q.norm() + X.norm() + AtXA.norm() + quad.norm());
}

// Closed form for x' = a x + b u + g w, z = [sqrt(q) x; sqrt(r) u]: the Hamiltonian's eigenvalues are
// +-sqrt(a^2 + (b^2/r - g^2/gamma^2) q); for a < 0 the boundary is where they meet at 0, X > 0 on the
// feasible side; for a >= 0 the stabilizing X changes sign where b^2/r = g^2/gamma^2. Hence
// gamma_min = |g| / sqrt(b^2/r + min(a, 0)^2 / q).
double scalar_gamma_min(double a, double b, double g, double q, double r) {
  const double s = std::min(a, 0.0);
  return std::abs(g) / std::sqrt(b * b / r + s * s / q);
}

}  // namespace

TEST_CASE("H-infinity gamma_min agrees with an independent Octave SLICOT bisection", "[hinf]") {
  for (const HinfReference& r : kHinfReferences) {
    INFO(r.name);
    const HinfProblem p = load(r);
    const GammaSearch g = gamma_min(r, p);
    CHECK(std::abs(g.gamma_min - r.gamma_min) <= kGammaTol * r.gamma_min);
    CHECK(g.gamma_min / g.gamma_infeasible <= 1.0 + 1e-6);
    CHECK(g.bisection_steps > 0);
  }
}

TEST_CASE("H-infinity X and K at gamma agree with Octave care and dare", "[hinf]") {
  for (const HinfReference& r : kHinfReferences) {
    INFO(r.name);
    const HinfProblem p = load(r);
    const HinfSolution s = solve(r, p, r.gamma);
    CHECK(rel_diff(s.X, p.X) <= kSolutionTol);
    CHECK(rel_diff(s.K, p.K) <= kSolutionTol);
  }
}

TEST_CASE("H-infinity solution at gamma has a small residual, is symmetric, PSD and stabilizing", "[hinf]") {
  for (const HinfReference& r : kHinfReferences) {
    INFO(r.name);
    const HinfProblem p = load(r);
    const HinfSolution s = solve(r, p, r.gamma);
    CHECK(game_residual(r, p, r.gamma, s.X) <= kHinfResidualTol);
    CHECK(s.relative_residual <= kHinfResidualTol);
    CHECK((s.X - s.X.transpose()).norm() == 0.0);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> es(s.X, Eigen::EigenvaluesOnly);
    CHECK(es.eigenvalues().minCoeff() >= -1e-12 * es.eigenvalues().cwiseAbs().maxCoeff());
    // The flown loop (w = 0), recomputed here.
    const Eigen::VectorXcd eig = (p.A - p.B * s.K).eigenvalues();
    for (Eigen::Index i = 0; i < eig.size(); ++i) {
      if (r.discrete) {
        CHECK(std::abs(eig(i)) < 1.0);
      } else {
        CHECK(eig(i).real() < 0.0);
      }
    }
    if (r.discrete) {
      const MatrixXd W = r.gamma * r.gamma * MatrixXd::Identity(r.q, r.q) - p.G.transpose() * s.X * p.G;
      CHECK(W.llt().info() == Eigen::Success);
      CHECK(s.worst_case_margin > 0.0);
    } else {
      CHECK(rel_diff(s.K, p.R.inverse() * p.B.transpose() * s.X) <= 1e-14);
    }
  }
}

TEST_CASE("H-infinity is infeasible just below Octave's gamma_min and feasible just above", "[hinf]") {
  for (const HinfReference& r : kHinfReferences) {
    INFO(r.name);
    const HinfProblem p = load(r);
    CHECK_FALSE(feasible(r, p, r.gamma_min * (1.0 - 1e-5)));
    CHECK(feasible(r, p, r.gamma_min * (1.0 + 1e-5)));
  }
}

TEST_CASE("H-infinity gamma_min of scalar plants equals the closed form", "[hinf]") {
  struct Scalar {
    double a, b, g, q, r;
  };
  for (const Scalar& s : {Scalar{-1, 1, 1, 1, 1}, Scalar{-2, 1, 3, 4, 0.25}, Scalar{0.5, 2, 1, 1, 1},
                          Scalar{-0.1, 3, 0.2, 10, 2}, Scalar{0.0, 1, 1, 1, 4}}) {
    INFO("a = " << s.a << " b = " << s.b << " g = " << s.g << " q = " << s.q << " r = " << s.r);
    const MatrixXd one = MatrixXd::Identity(1, 1);
    const GammaSearch g = hinf_gamma_min_continuous(s.a * one, s.b * one, s.g * one, s.q * one, s.r * one);
    const double exact = scalar_gamma_min(s.a, s.b, s.g, s.q, s.r);
    CHECK(g.gamma_min >= exact * (1.0 - 1e-12));
    CHECK(g.gamma_min <= exact * (1.0 + kGammaTol));
  }
}

TEST_CASE("H-infinity gamma_min is sqrt(r) for a matched disturbance on the paper and leo-cubesat plants", "[hinf]") {
  // G = B, R = r I, A not Hurwitz: M = (1/r - 1/gamma^2) B B^T is LQR for gamma > sqrt(r); at an
  // unstable (or imaginary-axis) pole of A the complementary sensitivity of any stabilizing K has an
  // eigenvalue 1, so ||R^1/2 K (sI - A + B K)^-1 B||_inf >= sqrt(r): gamma_min = sqrt(r) exactly.
  for (const char* name : {"paper", "leo-cubesat"}) {
    INFO(name);
    const HinfReference& r = reference(name);
    const HinfProblem p = load(r);
    const double exact = std::sqrt(p.R(0, 0));
    const GammaSearch g = hinf_gamma_min_continuous(p.A, p.B, p.G, p.Q, p.R);
    CHECK(g.gamma_min >= exact);
    CHECK(g.gamma_min <= exact * (1.0 + kGammaTol));
  }
}

TEST_CASE("H-infinity discrete gamma_min is above the continuous one on the paper plant", "[hinf]") {
  // The discrete game on the sampled plant cannot do better than the continuous bound of the previous
  // test (the same interpolation argument at exp(p T)); Octave finds 1.0404 at T = 0.1 s.
  const HinfReference& r = reference("paper discrete");
  const HinfProblem p = load(r);
  CHECK(hinf_gamma_min_discrete(p.A, p.B, p.G, p.Q, p.R).gamma_min > 1.0);
}

TEST_CASE("solve_dare_general equals dare when R is positive definite", "[hinf]") {
  const HinfReference& r = reference("paper discrete");
  const HinfProblem p = load(r);
  const RiccatiSolution general = solve_dare_general(p.A, p.B, p.Q, p.R);
  const RiccatiSolution lqr = dare(p.A, p.B, p.Q, p.R);
  CHECK(rel_diff(general.X, lqr.X) <= 1e-12);
  CHECK(rel_diff(general.K, lqr.K) <= 1e-12);
}

TEST_CASE("H-infinity below gamma_min is rejected with the reason", "[hinf]") {
  const HinfReference& r = reference("oscillator unmatched");
  const HinfProblem p = load(r);
  std::string why;
  CHECK_FALSE(hinf_care_feasible(p.A, p.B, p.G, p.Q, p.R, 0.9 * r.gamma_min, {}, &why));
  CHECK_THAT(why, Catch::Contains("gamma = "));
  CHECK_THROWS_AS(hinf_care(p.A, p.B, p.G, p.Q, p.R, 0.9 * r.gamma_min), InfeasibleError);
}

TEST_CASE("H-infinity discrete below gamma_min is rejected with the reason", "[hinf]") {
  const HinfReference& r = reference("oscillator unmatched discrete");
  const HinfProblem p = load(r);
  CHECK_THROWS_AS(hinf_dare(p.A, p.B, p.G, p.Q, p.R, 0.9 * r.gamma_min), InfeasibleError);
}

TEST_CASE("H-infinity on an unstabilizable plant attains no gamma", "[hinf]") {
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  CHECK_THROWS_WITH(hinf_gamma_min_continuous(A, B, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1)),
                    Catch::Contains("stabiliz"));
  CHECK_THROWS_AS(hinf_gamma_min_discrete(A, B, B, MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1)),
                  InfeasibleError);
}

TEST_CASE("H-infinity with an imaginary-axis mode unobservable through Q attains no gamma", "[hinf]") {
  // An undamped oscillator with Q = 0: the Hamiltonian keeps eigenvalues +-i for every gamma, LQR included.
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, -1, 0;
  B << 0, 1;
  CHECK_THROWS_WITH(hinf_gamma_min_continuous(A, B, B, MatrixXd::Zero(2, 2), MatrixXd::Identity(1, 1)),
                    Catch::Contains("no gamma is attainable"));
}

TEST_CASE("H-infinity gamma_min indistinguishable from zero is reported", "[hinf]") {
  // A stable plant and Q = 0: u = 0 gives z = 0, every gamma > 0 is feasible.
  const MatrixXd one = MatrixXd::Identity(1, 1);
  CHECK_THROWS_WITH(hinf_gamma_min_continuous(-one, one, one, 0.0 * one, one),
                    Catch::Contains("indistinguishable from 0"));
}

TEST_CASE("H-infinity with G = 0 is invalid input", "[hinf]") {
  const MatrixXd one = MatrixXd::Identity(1, 1);
  CHECK_THROWS_AS(hinf_gamma_min_continuous(-one, one, 0.0 * one, one, one), InvalidInputError);
}

TEST_CASE("H-infinity with R not positive definite is invalid input", "[hinf]") {
  const MatrixXd one = MatrixXd::Identity(1, 1);
  CHECK_THROWS_AS(hinf_care(-one, one, one, one, -one, 2.0), InvalidInputError);
}

TEST_CASE("H-infinity with mismatched dimensions is invalid input", "[hinf]") {
  CHECK_THROWS_AS(hinf_care(-MatrixXd::Identity(2, 2), MatrixXd::Ones(3, 1), MatrixXd::Ones(2, 1),
                            MatrixXd::Identity(2, 2), MatrixXd::Identity(1, 1), 2.0),
                  InvalidInputError);
}

TEST_CASE("H-infinity with a non-positive or NaN gamma is invalid input", "[hinf]") {
  const MatrixXd one = MatrixXd::Identity(1, 1);
  CHECK_THROWS_AS(hinf_care(-one, one, one, one, one, 0.0), InvalidInputError);
  CHECK_THROWS_AS(hinf_dare(0.5 * one, one, one, one, one, std::nan("")), InvalidInputError);
}

TEST_CASE("solve_dare_general with a singular R is invalid input", "[hinf]") {
  const MatrixXd one = MatrixXd::Identity(1, 1);
  MatrixXd B(1, 2);
  B << 1, 1;
  CHECK_THROWS_AS(solve_dare_general(0.5 * one, B, one, MatrixXd::Zero(2, 2)), InvalidInputError);
}

TEST_CASE("solve_dare_general on an unstabilizable pair fails loudly", "[hinf]") {
  // x+ = 2 x, B = 0 (to working precision): no stabilizing solution exists for any weight.
  const MatrixXd one = MatrixXd::Identity(1, 1);
  CHECK_THROWS_AS(solve_dare_general(2.0 * one, 1e-300 * one, one, one), InfeasibleError);
}
