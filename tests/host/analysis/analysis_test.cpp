// Loop analysis against closed forms (margins of textbook loops, disk margins of an integrator), against
// identities (series = product of responses, the observer loop = its transfer-function formula, the
// separation principle, final value = DC gain, disturbance states cancel a matched constant disturbance)
// and against Kalman's inequality for continuous LQR (the 6 dB / 60 deg guarantee).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "srpctl/analysis/frequency_response.hpp"
#include "srpctl/analysis/margins.hpp"
#include "srpctl/analysis/modes.hpp"
#include "srpctl/analysis/state_space.hpp"
#include "srpctl/control/discretize.hpp"
#include "srpctl/control/errors.hpp"
#include "srpctl/control/riccati.hpp"
#include "test_util.hpp"

namespace {

using Eigen::MatrixXcd;
using Eigen::MatrixXd;
using srpctl::analysis::StateSpace;
using cd = std::complex<double>;
namespace an = srpctl::analysis;

// The paper's plant (docs/design.md 6.1-6.3): x = [x, y, vx, vy], two inputs, position measured.
struct PaperPlant {
  MatrixXd A = MatrixXd::Zero(4, 4), B = MatrixXd::Zero(4, 2), C = MatrixXd::Zero(2, 4);
  PaperPlant() {
    const double w2 = srpctl::control::test::paper_w2_1_s2();
    A(0, 2) = A(1, 3) = 1.0;
    A(2, 0) = A(3, 1) = w2;
    B(2, 0) = B(3, 1) = 1.0;
    C(0, 0) = C(1, 1) = 1.0;
  }
};

// 4 / (s + 1)^3: three first-order lags in a chain.
StateSpace cubic_lag() {
  MatrixXd A(3, 3);
  A << -1, 0, 0, 1, -1, 0, 0, 1, -1;
  MatrixXd B(3, 1), C(1, 3);
  B << 1, 0, 0;
  C << 0, 0, 4;
  return {A, B, C, MatrixXd::Zero(1, 1), 0.0};
}

// Largest distance from each eigenvalue of `a` to the nearest of `b` (same count).
double eigenvalue_set_distance(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  REQUIRE(a.size() == b.size());
  double worst = 0.0;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    double best = 1e300;
    for (Eigen::Index j = 0; j < b.size(); ++j) best = std::min(best, std::abs(a(i) - b(j)));
    worst = std::max(worst, best);
  }
  return worst;
}

MatrixXd closed_loop_A(const StateSpace& loop) {
  const Eigen::Index m = loop.inputs();
  return loop.A - loop.B * (MatrixXd::Identity(m, m) + loop.D).partialPivLu().solve(loop.C);
}

}  // namespace

TEST_CASE("frequency response of a first-order lag, continuous and discrete, matches 1/(s+1) and 1/(z-a)",
          "[analysis]") {
  const StateSpace lag{MatrixXd::Constant(1, 1, -1.0), MatrixXd::Ones(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1),
                       0.0};
  CHECK(std::abs(an::frequency_response(lag, 1.0)(0, 0) - cd(0.5, -0.5)) < 1e-15);
  const double T = 0.1, a = 0.9, w = 2.0;
  const StateSpace dlag{MatrixXd::Constant(1, 1, a), MatrixXd::Ones(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1),
                        T};
  CHECK(std::abs(an::frequency_response(dlag, w)(0, 0) - 1.0 / (std::polar(1.0, w * T) - a)) < 1e-15);
}

TEST_CASE("a series connection responds as the product of its parts", "[analysis]") {
  const PaperPlant p;
  const MatrixXd K = srpctl::control::lqr(p.A, p.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2)).K;
  const StateSpace plant{p.A, p.B, p.C, MatrixXd::Zero(2, 2), 0.0};
  const StateSpace ctrl{p.A - p.B * K, MatrixXd::Identity(4, 2), K, MatrixXd::Constant(2, 2, 0.3), 0.0};
  const StateSpace both = an::series(plant, ctrl);
  for (double w : {1e-4, 0.1, 1.0, 10.0}) {
    const MatrixXcd product = an::frequency_response(ctrl, w) * an::frequency_response(plant, w);
    CHECK((an::frequency_response(both, w) - product).norm() <= 1e-12 * product.norm());
  }
}

TEST_CASE("a series loop evaluated by parts equals the joined system's response, poles included", "[analysis]") {
  // -(ctrl after plant), as the observer loops are built: of_series multiplies the parts' responses.
  const PaperPlant p;
  const MatrixXd K = srpctl::control::lqr(p.A, p.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2)).K;
  const StateSpace plant{p.A, p.B, p.C, MatrixXd::Zero(2, 2), 0.0};
  const StateSpace ctrl{p.A - p.B * K, MatrixXd::Identity(4, 2), K, MatrixXd::Constant(2, 2, 0.3), 0.0};
  const an::FrequencyResponse parts = an::FrequencyResponse::of_series(plant, ctrl, true);
  const an::FrequencyResponse joined(an::negated(an::series(plant, ctrl)));
  CHECK(parts.system().A == joined.system().A);
  CHECK(parts.system().C == joined.system().C);
  for (double w : {1e-4, 0.1, 1.0, 10.0}) {
    const MatrixXcd expected = *joined.try_at(w);
    CHECK((*parts.try_at(w) - expected).norm() <= 1e-12 * expected.norm());
  }
  // A pole of either part is a pole of the product: the integrator 1/s in front of a lag, at w = 0.
  const StateSpace integrator{MatrixXd::Zero(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1),
                              0.0};
  const StateSpace lag{MatrixXd::Constant(1, 1, -1.0), MatrixXd::Ones(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1),
                       0.0};
  CHECK_FALSE(an::FrequencyResponse::of_series(integrator, lag, false).try_at(0.0).has_value());
  CHECK_FALSE(an::FrequencyResponse::of_series(lag, integrator, false).try_at(0.0).has_value());
  CHECK(std::abs((*an::FrequencyResponse::of_series(integrator, lag, false).try_at(2.0))(0, 0) -
                 1.0 / (cd(0.0, 2.0) * cd(1.0, 2.0))) < 1e-15);
}

TEST_CASE("the observer loops equal their transfer-function formulas, continuous and current form", "[analysis]") {
  const PaperPlant p;
  const MatrixXd K = srpctl::control::lqr(p.A, p.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2)).K;
  // Any observer gain: the identity holds for every L.
  MatrixXd Lo(4, 2);
  Lo << 4.1, 0.2, -0.3, 4.5, 4.0, 0.1, 0.2, 5.0;
  const StateSpace loop = an::observer_feedback_loop(p.A, p.B, p.C, K, Lo);
  const double T = 0.1;
  const auto d = srpctl::control::c2d_zoh(p.A, p.B, T);
  const MatrixXd Kd = srpctl::control::dlqr(d.A, d.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2)).K;
  MatrixXd Ld(4, 2);
  Ld << 0.3, 0.01, -0.02, 0.35, 0.4, 0.0, 0.01, 0.45;
  const StateSpace dloop = an::current_observer_feedback_loop(d.A, d.B, p.C, d.A, d.B, p.C, Ld, Kd, T);
  const MatrixXd F = (MatrixXd::Identity(4, 4) - Ld * p.C) * (d.A - d.B * Kd);
  for (double w : {1e-3, 0.05, 0.7, 3.0, 30.0}) {
    const cd s(0.0, w), z = std::polar(1.0, w * T);
    const MatrixXcd I = MatrixXcd::Identity(4, 4);
    const MatrixXcd Ac = (p.A - p.B * K - Lo * p.C).cast<cd>();
    const MatrixXcd expected = K.cast<cd>() * (s * I - Ac).inverse() * (Lo * p.C).cast<cd>() *
                               (s * I - p.A.cast<cd>()).inverse() * p.B.cast<cd>();
    CHECK((an::frequency_response(loop, w) - expected).norm() <= 1e-10 * expected.norm());
    const MatrixXcd dexpected = z * Kd.cast<cd>() * (z * I - F.cast<cd>()).inverse() * (Ld * p.C).cast<cd>() *
                                (z * I - d.A.cast<cd>()).inverse() * d.B.cast<cd>();
    CHECK((an::frequency_response(dloop, w) - dexpected).norm() <= 1e-10 * dexpected.norm());
  }
}

TEST_CASE("closing the observer loops gives the controller's and the observer's eigenvalues (separation)",
          "[analysis]") {
  const PaperPlant p;
  const MatrixXd K = srpctl::control::lqr(p.A, p.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2)).K;
  MatrixXd Lo(4, 2);
  Lo << 4.1, 0.2, -0.3, 4.5, 4.0, 0.1, 0.2, 5.0;
  Eigen::VectorXcd expected(8);
  expected << (p.A - p.B * K).eigenvalues(), (p.A - Lo * p.C).eigenvalues();
  CHECK(eigenvalue_set_distance(closed_loop_A(an::observer_feedback_loop(p.A, p.B, p.C, K, Lo)).eigenvalues(),
                                expected) < 1e-9);

  const double T = 0.1;
  const auto d = srpctl::control::c2d_zoh(p.A, p.B, T);
  const MatrixXd Kd = srpctl::control::dlqr(d.A, d.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2)).K;
  MatrixXd Ld(4, 2);
  Ld << 0.3, 0.01, -0.02, 0.35, 0.4, 0.0, 0.01, 0.45;
  Eigen::VectorXcd dexpected(8);
  dexpected << (d.A - d.B * Kd).eigenvalues(), ((MatrixXd::Identity(4, 4) - Ld * p.C) * d.A).eigenvalues();
  const StateSpace dloop = an::current_observer_feedback_loop(d.A, d.B, p.C, d.A, d.B, p.C, Ld, Kd, T);
  CHECK(eigenvalue_set_distance(closed_loop_A(dloop).eigenvalues(), dexpected) < 1e-9);
}

TEST_CASE("margins of 4/(s+1)^3: gain margin 2 at sqrt(3) rad/s, phase margin in closed form", "[analysis]") {
  const StateSpace loop = an::state_feedback_loop(cubic_lag().A, cubic_lag().B, cubic_lag().C);
  const auto m = an::channel_margins(loop, an::default_grid(loop));
  REQUIRE(m.size() == 1);
  REQUIRE(m[0].gain_margin_upper);
  CHECK(*m[0].gain_margin_upper == Approx(2.0).epsilon(1e-10));
  CHECK(*m[0].phase_crossover_rad_s == Approx(std::sqrt(3.0)).epsilon(1e-10));
  CHECK_FALSE(m[0].gain_margin_lower);
  // |L| = 1 at (1 + w^2)^(3/2) = 4; PM = 180 - 3 atan(w).
  const double wc = std::sqrt(std::pow(4.0, 2.0 / 3.0) - 1.0);
  REQUIRE(m[0].phase_margin_deg);
  CHECK(*m[0].gain_crossover_rad_s == Approx(wc).epsilon(1e-10));
  CHECK(*m[0].phase_margin_deg == Approx(180.0 - 3.0 * std::atan(wc) * 180.0 / M_PI).epsilon(1e-9));
}

TEST_CASE("margins of 2/(s(s+1)): infinite gain margin, phase margin 90 deg - atan(w_c)", "[analysis]") {
  MatrixXd A(2, 2), B(2, 1), C(1, 2);
  A << 0, 1, 0, -1;
  B << 0, 1;
  C << 2, 0;
  const StateSpace loop = an::state_feedback_loop(A, B, C);
  const auto m = an::channel_margins(loop, an::default_grid(loop));
  CHECK_FALSE(m[0].gain_margin_upper);
  const double wc = std::sqrt((std::sqrt(17.0) - 1.0) / 2.0);
  REQUIRE(m[0].phase_margin_deg);
  CHECK(*m[0].phase_margin_deg == Approx(90.0 - std::atan(wc) * 180.0 / M_PI).epsilon(1e-9));
}

TEST_CASE("disk margins of the integrator loop k/s: balanced alpha 2 (90 deg), return difference alpha 1 (60 deg)",
          "[analysis]") {
  const StateSpace loop{MatrixXd::Zero(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Constant(1, 1, 3.0), MatrixXd::Zero(1, 1),
                        0.0};
  const an::FrequencyGrid grid{1e-3, 1e6, 100};
  // S - T = (s - k)/(s + k) is all-pass: |S - 1/2| = 1/2 at every frequency.
  const an::DiskMargin balanced = an::disk_margin(loop, 0.0, grid);
  CHECK(balanced.alpha == Approx(2.0).epsilon(1e-12));
  CHECK(balanced.gain_upper > 1e9);  // alpha = 2 up to rounding: (2 + a)/(2 - a) -> inf
  CHECK(balanced.gain_lower == Approx(0.0).margin(1e-12));
  CHECK(balanced.phase_deg == Approx(90.0).epsilon(1e-9));
  // |S| = w / sqrt(w^2 + k^2) -> 1 as w -> inf: on this grid within 1e-11.
  const an::DiskMargin rd = an::disk_margin(loop, 1.0, grid);
  CHECK(rd.alpha == Approx(1.0).epsilon(1e-10));
  CHECK(rd.gain_lower == Approx(0.5).epsilon(1e-10));
  CHECK(rd.phase_deg == Approx(60.0).epsilon(1e-6));
}

TEST_CASE("disk_from_alpha gives the published gain and phase intervals", "[analysis]") {
  // Seiler, Packard & Gahinet 2020: alpha = 0.75, sigma = 0 -> gains [0.4545, 2.2], phase 41.1 deg.
  const an::DiskMargin d = an::disk_from_alpha(0.75, 0.0);
  CHECK(d.gain_lower == Approx(1.25 / 2.75).epsilon(1e-14));
  CHECK(d.gain_upper == Approx(2.75 / 1.25).epsilon(1e-14));
  CHECK(d.phase_deg == Approx(2.0 * std::atan(0.375) * 180.0 / M_PI).epsilon(1e-12));
}

TEST_CASE("continuous LQR keeps Kalman's inequality: at least -6 dB, +inf and 60 deg in every channel at once",
          "[analysis]") {
  const PaperPlant p;
  const MatrixXd K = srpctl::control::lqr(p.A, p.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2)).K;
  const StateSpace loop = an::state_feedback_loop(p.A, p.B, K);
  const an::FrequencyGrid grid = an::default_grid(loop);
  for (double w : grid.points()) {
    const MatrixXcd rd = MatrixXcd::Identity(2, 2) + an::frequency_response(loop, w);
    REQUIRE(Eigen::JacobiSVD<MatrixXcd>(rd).singularValues()(1) >= 1.0 - 1e-12);
  }
  const an::DiskMargin d = an::disk_margin(loop, 1.0, grid);
  CHECK(d.alpha >= 1.0 - 1e-12);
  CHECK(d.gain_lower <= 0.5 + 1e-12);
  CHECK(d.phase_deg >= 60.0 - 1e-9);
  for (const auto& m : an::channel_margins(loop, grid)) {
    REQUIRE(m.phase_margin_deg);
    CHECK(std::abs(*m.phase_margin_deg) >= 60.0 - 1e-9);
    CHECK_FALSE(m.gain_margin_upper);  // no crossing of the negative real axis inside the unit circle
    if (m.gain_margin_lower) CHECK(*m.gain_margin_lower <= 0.5 + 1e-12);
  }
}

TEST_CASE("sensitivity and complementary sensitivity of LQR: S + T = I bounds, sigma(S) at most 1", "[analysis]") {
  const PaperPlant p;
  const MatrixXd K = srpctl::control::lqr(p.A, p.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2)).K;
  const StateSpace loop = an::state_feedback_loop(p.A, p.B, K);
  const auto sv = an::sensitivity_singular_values(loop, {1e-3, 1e2, 20});
  REQUIRE(sv.w_rad_s.size() == sv.sensitivity.size());
  for (std::size_t k = 0; k < sv.w_rad_s.size(); ++k) {
    // S + T = I: each is within 1 of the other; LQR's return difference keeps sigma(S) <= 1.
    CHECK(sv.sensitivity[k](0) >= sv.sensitivity[k](1));
    CHECK(sv.complementary_sensitivity[k](0) <= 1.0 + sv.sensitivity[k](0) + 1e-12);
    CHECK(sv.sensitivity[k](0) <= 1.0 + sv.complementary_sensitivity[k](0) + 1e-12);
    CHECK(sv.sensitivity[k](1) >= 1.0 - sv.complementary_sensitivity[k](0) - 1e-12);
    CHECK(sv.sensitivity[k](0) <= 1.0 + 1e-12);
  }
}

TEST_CASE("a disturbance step settles at the DC gain, and disturbance states cancel a matched one", "[analysis]") {
  const PaperPlant p;
  const double T = 0.1;
  const auto d = srpctl::control::c2d_zoh(p.A, p.B, p.B, T);
  const MatrixXd Kd = srpctl::control::dlqr(d.A, d.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2)).K;
  // Full-state feedback: the controller has no state, u = -K x with y = x.
  const StateSpace plant_x{d.A, d.B, MatrixXd::Identity(4, 4), MatrixXd::Zero(4, 2), T};
  const StateSpace sf{MatrixXd::Zero(0, 0), MatrixXd::Zero(0, 4), MatrixXd::Zero(2, 0), -Kd, T};
  const StateSpace cl = an::disturbance_closed_loop(plant_x, d.G, sf);
  const auto step = an::step_response(cl, 4000);
  const MatrixXd dc = an::dc_gain(cl);
  CHECK((step.back() - dc).norm() <= 1e-9 * dc.norm());
  CHECK(dc.norm() > 0.1);  // state feedback alone leaves an offset

  // With disturbance states and K_dist = I (G = B): the offset is gone.
  MatrixXd Phi = MatrixXd::Identity(6, 6), Gamma = MatrixXd::Zero(6, 2), Cz = MatrixXd::Zero(2, 6);
  Phi.topLeftCorner(4, 4) = d.A;
  Phi.topRightCorner(4, 2) = d.G;
  Gamma.topRows(4) = d.B;
  Cz.leftCols(4) = p.C;
  // A stabilizing current-form gain from the dual DARE: (I - L Cz) Phi = Phi - L (Cz Phi).
  const MatrixXd Lt =
      srpctl::control::dlqr(Phi.transpose(), (Cz * Phi).transpose(), MatrixXd::Identity(6, 6), MatrixXd::Identity(2, 2))
          .K;
  MatrixXd Kaug(2, 6);
  Kaug << Kd, MatrixXd::Identity(2, 2);
  const StateSpace plant_y{d.A, d.B, p.C, MatrixXd::Zero(2, 2), T};
  const StateSpace ctrl = an::current_observer_controller(Phi, Gamma, Cz, Lt.transpose(), Kaug, T);
  const StateSpace dob = an::disturbance_closed_loop(plant_y, d.G, ctrl);
  CHECK(an::dc_gain(dob).norm() < 1e-9);
  const auto dob_step = an::step_response(dob, 4000);
  CHECK(dob_step.back().norm() < 1e-8);
}

TEST_CASE("modes: damping and natural frequency, the discrete map, the origin and deadbeat conventions", "[analysis]") {
  const auto c = an::continuous_modes({cd(-3.0, 4.0), cd(0.0, 0.0)});
  CHECK(c[0].natural_frequency_rad_s == Approx(5.0).epsilon(1e-15));
  CHECK(c[0].damping == Approx(0.6).epsilon(1e-15));
  CHECK(c[0].time_constant_s == Approx(1.0 / 3.0).epsilon(1e-15));
  CHECK(c[1].damping == -1.0);
  const double T = 0.1;
  const auto d = an::discrete_modes({std::exp(cd(-3.0, 4.0) * T), cd(0.0, 0.0)}, T);
  CHECK(std::abs(d[0].s - cd(-3.0, 4.0)) < 1e-13);
  CHECK(d[1].deadbeat);
  CHECK(an::decay_time_s({cd(0.5, 0.0), cd(0.0, 0.25)}, T, 100.0) ==
        Approx(T * std::log(100.0) / std::log(2.0)).epsilon(1e-14));
}

TEST_CASE("bad requests are refused: a frequency on a pole", "[analysis][errors]") {
  const StateSpace integrator{MatrixXd::Zero(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Zero(1, 1),
                              0.0};
  CHECK_THROWS_AS(an::frequency_response(integrator, 0.0), srpctl::control::InvalidInputError);
  CHECK_THROWS_AS(an::dc_gain(integrator), srpctl::control::InvalidInputError);
}

TEST_CASE("bad requests are refused: non-conforming systems, mixed time bases, a continuous step",
          "[analysis][errors]") {
  const StateSpace bad{MatrixXd::Zero(2, 2), MatrixXd::Ones(3, 1), MatrixXd::Ones(1, 2), MatrixXd::Zero(1, 1), 0.0};
  CHECK_THROWS_AS(an::validate(bad), srpctl::control::InvalidInputError);
  const StateSpace a{MatrixXd::Zero(1, 1), MatrixXd::Ones(1, 1), MatrixXd::Ones(2, 1), MatrixXd::Zero(2, 1), 0.0};
  CHECK_THROWS_AS(an::series(a, a), srpctl::control::InvalidInputError);
  StateSpace discrete = a;
  discrete.sample_time_s = 0.1;
  discrete.B = MatrixXd::Ones(1, 2);
  CHECK_THROWS_AS(an::series(a, discrete), srpctl::control::InvalidInputError);   // different sample times
  CHECK_THROWS_AS(an::step_response(a, 10), srpctl::control::InvalidInputError);  // continuous
}

TEST_CASE("bad requests are refused: an empty grid, an unstable decay", "[analysis][errors]") {
  CHECK_THROWS_AS((an::FrequencyGrid{1.0, 1.0, 100}.points()), srpctl::control::InvalidInputError);
  CHECK_THROWS_AS(an::decay_time_s({cd(1.0, 0.0)}, 0.1, 100.0), srpctl::control::InvalidInputError);
}

TEST_CASE("grid points on an undamped open-loop mode are stepped over", "[analysis][errors]") {
  // An oscillator at 1 rad/s with rate feedback; the grid starts exactly on its pole.
  MatrixXd A(2, 2), B(2, 1), K(1, 2);
  A << 0, 1, -1, 0;
  B << 0, 1;
  K << 0, 1;
  const StateSpace loop = an::state_feedback_loop(A, B, K);
  const an::FrequencyGrid grid{1.0, 100.0, 50};
  CHECK_THROWS_AS(an::frequency_response(loop, 1.0), srpctl::control::InvalidInputError);
  const auto sv = an::sensitivity_singular_values(loop, grid);
  CHECK(sv.w_rad_s.size() + 1 == grid.points().size());
  // L = s/(s^2 + 1): |L| = 1 at w^2 - w - 1 = 0, the golden ratio, where arg L = 0: PM = 180 deg.
  const auto m = an::channel_margins(loop, grid);
  REQUIRE(m[0].gain_crossover_rad_s);
  CHECK(*m[0].gain_crossover_rad_s == Approx((1.0 + std::sqrt(5.0)) / 2.0).epsilon(1e-10));
}

TEST_CASE("a loop sampled once on a grid gives the point-wise responses, and skips only the pole", "[analysis]") {
  // The oscillator of the test above (poles +-j), its grid through the pole: every sample is the response
  // frequency_response gives at that point, bit for bit, and only w = 1 rad/s is missing.
  MatrixXd A(2, 2), B(2, 1), K(1, 2);
  A << 0, 1, -1, 0;
  B << 0, 1;
  K << 0.5, 1;
  const an::FrequencyResponse response(an::state_feedback_loop(A, B, K));
  const an::FrequencyGrid grid{0.1, 10.0, 50};
  const an::LoopSamples samples = an::sample(response, grid);
  REQUIRE(samples.w_rad_s.size() + 1 == grid.points().size());
  CHECK(std::find(samples.w_rad_s.begin(), samples.w_rad_s.end(), 1.0) == samples.w_rad_s.end());
  CHECK_FALSE(response.try_at(1.0).has_value());
  for (std::size_t k = 0; k < samples.w_rad_s.size(); ++k) {
    const double w = samples.w_rad_s[k];
    CHECK(samples.L[k] == an::frequency_response(response.system(), w));
    // L(jw) = K (jwI - A)^-1 B = (0.5 + jw) / (1 - w^2) for this loop.
    CHECK(std::abs(samples.L[k](0, 0) - cd(0.5, w) / (1.0 - w * w)) <= 1e-14 * std::abs(samples.L[k](0, 0)));
  }
}

TEST_CASE("an unstable closed loop has no disk margin", "[analysis][errors]") {
  // L = -2/(s+1): u_in = u_out closes to s + 1 - 2 = s - 1, unstable.
  const StateSpace loop{MatrixXd::Constant(1, 1, -1.0), MatrixXd::Ones(1, 1), MatrixXd::Constant(1, 1, -2.0),
                        MatrixXd::Zero(1, 1), 0.0};
  CHECK_FALSE(an::closed_loop_stable(loop));
  CHECK(an::disk_margin(loop, 0.0, an::default_grid(loop)).alpha == 0.0);
}
