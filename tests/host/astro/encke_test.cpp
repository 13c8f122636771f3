// Encke integration: resolution of a millimetre-level SRP deviation against the scipy linearized
// reference (tests/reference/astro/make_reference.py), per-sample chaining, and 10 unperturbed orbits
// against Kepler with energy and angular momentum conservation.
#include "srpctl/astro/encke.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "astro_reference.inc"
#include "srpctl/astro/kepler.hpp"
#include "srpctl/astro/srp.hpp"
#include "test_util.hpp"

namespace {

using namespace srpctl::astro;
using srpctl::astro::test::kMu;

using srpctl::astro::test::vec;

// Circular orbit of the reference script (radius and phase of the paper's MECO point).
CartesianState circular_meco() {
  const double r = astro_ref::kEnckeRadius_m;
  const double phi = astro_ref::kEnckePhase_rad;
  const double v = std::sqrt(kMu / r);
  return {{r * std::cos(phi), r * std::sin(phi), 0.0}, {-v * std::sin(phi), v * std::cos(phi), 0.0}};
}

}  // namespace

TEST_CASE("Encke f(q) is 1 - (1+q)^-1.5 without cancellation", "[encke]") {
  for (double q : {-0.5, -0.1, 0.3, 2.0}) CHECK(encke_f(q) == Approx(1.0 - std::pow(1.0 + q, -1.5)).epsilon(1e-14));
  // Small q: f ≈ (3/2) q − (15/8) q² + (35/16) q³, where the direct form has lost most digits.
  for (double q : {1e-12, -3e-9, 1e-6})
    CHECK(encke_f(q) == Approx(1.5 * q - 15.0 / 8.0 * q * q + 35.0 / 16.0 * q * q * q).epsilon(1e-15));
  CHECK(encke_f(0.0) == 0.0);
  CHECK_THROWS_AS(encke_f(-1.0), AstroError);
}

TEST_CASE("Encke resolves a 1e-6 m/s² push over 200 s to a nanometre (2 cm deviation)", "[encke]") {
  const Eigen::Vector3d a = paper_constant_srp(1e-6, 0.043);
  const PerturbingAcceleration push = [&](double, const CartesianState&) { return a; };
  const EnckeResult res = integrate_encke(kMu, circular_meco(), 0.0, CartesianState{}, 0.0, astro_ref::kEnckeArc_s,
                                          push, encke_options(1e-12, 1e-12, 1e-15));
  const Eigen::Vector3d dr = res.deviation_N.r_N;
  const Eigen::Vector3d half_at2 = 0.5 * a * astro_ref::kEnckeArc_s * astro_ref::kEnckeArc_s;
  // Against the scipy linearized solution; nonlinearity is O(|δ|/r) ≈ 2e-9 of the 33 µm gravity-gradient
  // part, i.e. < 1e-13 m.
  CHECK((dr - vec(astro_ref::kEnckeDeltaR_m)).norm() <= 1e-9);
  CHECK((res.deviation_N.v_N - vec(astro_ref::kEnckeDeltaV_m_s)).norm() <= 1e-12);
  // ½at² = w cosθ0 t²/2 = 0.019982 m; the gravity-gradient correction is 3.33e-5 m (0.17 %), resolved to 1e-9 m.
  CHECK(half_at2.norm() == Approx(0.0199815).epsilon(1e-5));
  CHECK(dr.norm() == Approx(0.0199676).epsilon(1e-5));
  CHECK((dr - half_at2).norm() == Approx(astro_ref::kEnckeGravityGradient_m).epsilon(1e-4));
  WARN("encke 200 s: |dr| = " << dr.norm() << " m, |dr - at^2/2| = " << (dr - half_at2).norm() << " m, vs scipy "
                              << (dr - vec(astro_ref::kEnckeDeltaR_m)).norm() << " m, " << res.stats.accepted
                              << " steps");
}

TEST_CASE("Encke over 2000 samples of 0.1 s: fixed reference to 1e-12 m, rectified to 1e-6 m", "[encke]") {
  // The firmware loop: 2000 samples of 0.1 s, the control held constant over each sample.
  const Eigen::Vector3d a = paper_constant_srp(1e-6, 0.043);
  const PerturbingAcceleration push = [&](double, const CartesianState&) { return a; };
  const CartesianState x0 = circular_meco();
  const Dopri5Options opt = encke_options(1e-12, 1e-12, 1e-15);
  // (1) One reference arc for the whole run, δ carried from sample to sample.
  CartesianState dev{};
  int steps = 0;
  for (int k = 0; k < 2000; ++k) {
    const EnckeResult r = integrate_encke(kMu, x0, 0.0, dev, 0.1 * k, 0.1 * (k + 1), push, opt);
    dev = r.deviation_N;
    steps += r.stats.accepted + r.stats.rejected;
  }
  const double err_fixed = (dev.r_N - vec(astro_ref::kEnckeDeltaR_m)).norm();
  CHECK(err_fixed <= 1e-12);
  CHECK(steps == 2000);  // one Dormand–Prince step per sample, none rejected
  // (2) Rectified every sample (absolute state re-rounded each time): ~1e-9 m per sample, random walk.
  CartesianState x = x0;
  for (int k = 0; k < 2000; ++k) x = propagate_perturbed(kMu, x, 0.1 * k, 0.1 * (k + 1), push, encke_options());
  const Eigen::Vector3d dr = x.r_N - propagate_kepler(kMu, x0, 200.0).r_N;
  const double err_rect = (dr - vec(astro_ref::kEnckeDeltaR_m)).norm();
  CHECK(err_rect <= 1e-6);
  WARN("encke 2000 x 0.1 s: fixed reference error " << err_fixed << " m, rectified error " << err_rect << " m");
}

TEST_CASE("Encke over 10 unperturbed orbits matches Kepler and conserves energy and momentum to 1e-10", "[encke]") {
  // A 1 km / 1 m/s offset reference makes the integrator carry a large, growing, nonlinear deviation.
  const double rp = 7.0e6;
  const double e = 0.05;
  const double a = rp / (1.0 - e);
  const double vp = std::sqrt(kMu * (1.0 + e) / rp);
  const CartesianState x0{{rp, 0.0, 0.0}, {0.0, vp * std::cos(0.9), vp * std::sin(0.9)}};
  const CartesianState reference{x0.r_N - Eigen::Vector3d(1000.0, -500.0, 300.0),
                                 x0.v_N - Eigen::Vector3d(0.5, 1.0, -0.3)};
  const CartesianState deviation{x0.r_N - reference.r_N, x0.v_N - reference.v_N};
  const double t1 = 10.0 * 2.0 * M_PI * std::sqrt(a * a * a / kMu);
  const PerturbingAcceleration none = [](double, const CartesianState&) { return Eigen::Vector3d::Zero().eval(); };
  const EnckeResult res =
      integrate_encke(kMu, reference, 0.0, deviation, 0.0, t1, none, encke_options(1e-11, 1e-6, 1e-9));
  const CartesianState exact = propagate_kepler(kMu, x0, t1);
  const double e0 = specific_energy(kMu, x0);
  const Eigen::Vector3d h0 = specific_angular_momentum(x0);
  CHECK(std::abs((specific_energy(kMu, res.state_N) - e0) / e0) <= 1e-10);
  CHECK((specific_angular_momentum(res.state_N) - h0).norm() / h0.norm() <= 1e-10);
  const double pos_err = (res.state_N.r_N - exact.r_N).norm();
  CHECK(pos_err <= 1e-3);  // 1 mm after 10 orbits (~16 h) with a deviation grown to ~100 km
  CHECK(res.deviation_N.r_N.norm() > 1e4);
  WARN("encke 10 orbits: |r - r_kepler| = " << pos_err << " m, |delta| = " << res.deviation_N.r_N.norm() << " m, "
                                            << res.stats.accepted << " steps");
}

TEST_CASE("Encke with SRP in and out of the cylindrical shadow", "[encke]") {
  // Sun along +x: a circular orbit crosses the shadow; SRP (cannonball, Cr 1.3, A/m 0.04) switches off there.
  const Eigen::Vector3d s(1.0, 0.0, 0.0);
  const CannonballSrp body{1.3, 20.0, 500.0};
  const PerturbingAcceleration srp = [&](double, const CartesianState& x) {
    return Eigen::Vector3d(cylindrical_illumination(x.r_N, s) * cannonball_acceleration(body, s));
  };
  const double r = 7.0e6;
  const double v = std::sqrt(kMu / r);
  // Start on the anti-Sun side, deep in shadow: 200 s later still dark, so the deviation stays zero.
  const CartesianState dark{{-r, 0.0, 0.0}, {0.0, -v, 0.0}};
  const CartesianState x_dark = propagate_perturbed(kMu, dark, 0.0, 200.0, srp, encke_options());
  CHECK((x_dark.r_N - propagate_kepler(kMu, dark, 200.0).r_N).norm() <= 1e-8);
  // Start on the sunlit side: the deviation is ≈ ½ a t² with |a| = 2.36e-7 m/s² (4.7 mm in 200 s).
  const CartesianState lit{{0.0, r, 0.0}, {-v, 0.0, 0.0}};
  const CartesianState x_lit = propagate_perturbed(kMu, lit, 0.0, 200.0, srp, encke_options());
  const double d = (x_lit.r_N - propagate_kepler(kMu, lit, 200.0).r_N).norm();
  CHECK(d == Approx(0.5 * 2.3606998145363618e-07 * 200.0 * 200.0).epsilon(5e-3));
}
