// Universal-variable Kepler propagation against the orbital-elements solution of
// tests/reference/astro/make_reference.py, Vallado's Example 2-4, and identities.
#include "srpctl/astro/kepler.hpp"

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "astro_reference.inc"
#include "test_util.hpp"

namespace {

using srpctl::astro::AstroError;
using srpctl::astro::CartesianState;
using srpctl::astro::propagate_kepler;
using srpctl::astro::stumpff_c2;
using srpctl::astro::stumpff_c3;

using srpctl::astro::test::vec;

using srpctl::astro::test::rel;

// Closed forms in long double (about 3 more digits than double) away from ψ = 0.
long double c2_ref(long double psi) {
  if (psi > 0) return (1.0L - std::cos(std::sqrt(psi))) / psi;
  return (std::cosh(std::sqrt(-psi)) - 1.0L) / (-psi);
}
long double c3_ref(long double psi) {
  if (psi > 0) {
    const long double q = std::sqrt(psi);
    return (q - std::sin(q)) / (psi * q);
  }
  const long double q = std::sqrt(-psi);
  return (std::sinh(q) - q) / (-psi * q);
}

}  // namespace

TEST_CASE("Stumpff functions match their closed forms within 1e-14 relative", "[kepler]") {
  // Includes both sides of the series/closed-form switch at |psi| = 4.
  for (double psi :
       {-600.0, -50.0, -4.000001, -3.999999, -1.0, -0.3, 0.3, 1.0, 3.999999, 4.000001, 20.0, 39.0, 250.0}) {
    INFO("psi = " << psi);
    CHECK(std::abs(stumpff_c2(psi) - static_cast<double>(c2_ref(psi))) <= 1e-14 * std::abs(stumpff_c2(psi)));
    CHECK(std::abs(stumpff_c3(psi) - static_cast<double>(c3_ref(psi))) <= 1e-14 * std::abs(stumpff_c3(psi)));
  }
  CHECK(stumpff_c2(0.0) == 0.5);
  CHECK(stumpff_c3(0.0) == Approx(1.0 / 6.0).epsilon(1e-16));
  // Series accuracy near 0, where the closed forms cancel: c2 ≈ 1/2 − ψ/24 + ψ²/720.
  CHECK(stumpff_c2(1e-6) == Approx(0.5 - 1e-6 / 24.0 + 1e-12 / 720.0).epsilon(1e-16));
  CHECK(stumpff_c3(-1e-6) == Approx(1.0 / 6.0 + 1e-6 / 120.0 + 1e-12 / 5040.0).epsilon(1e-16));
}

TEST_CASE("Kepler propagation matches the orbital-elements reference for every conic within 1e-12", "[kepler]") {
  for (const auto& c : astro_ref::kKeplerCases) {
    INFO(c.name);
    const CartesianState x = propagate_kepler(c.mu, {vec(c.r0), vec(c.v0)}, c.dt);
    CHECK(rel(x.r_N, vec(c.r)) <= 1e-12);
    CHECK(rel(x.v_N, vec(c.v)) <= 1e-12);
  }
}

TEST_CASE("Kepler propagation reproduces Vallado Example 2-4 to its published digits", "[kepler]") {
  // Vallado, Fundamentals of Astrodynamics and Applications, 4th ed., Example 2-4 (km, s): 40 min.
  const double mu = 398600.4418;
  const CartesianState x0{{1131.340, -2282.343, 6672.423}, {-5.64305, 4.30333, 2.42879}};
  const CartesianState x = propagate_kepler(mu, x0, 40.0 * 60.0);
  const Eigen::Vector3d r_pub(-4219.7527, 4363.0292, -3958.7666);
  const Eigen::Vector3d v_pub(3.689866, -1.916735, -6.112511);
  // Published to 0.1 m and 1 mm/s; the inputs themselves carry 7 significant digits.
  CHECK((x.r_N - r_pub).cwiseAbs().maxCoeff() <= 1e-4);
  CHECK((x.v_N - v_pub).cwiseAbs().maxCoeff() <= 1e-6);
}

TEST_CASE("Kepler propagation of a circular orbit is a rotation at the mean motion", "[kepler]") {
  const double mu = 1.0;
  const CartesianState x0{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}};
  for (double t : {0.1, 1.0, M_PI, 5.0, 2.0 * M_PI, 4.0 * M_PI, 2.0 * M_PI * 7.25, -3.0, -2.0 * M_PI}) {
    const CartesianState x = propagate_kepler(mu, x0, t);
    CHECK((x.r_N - Eigen::Vector3d(std::cos(t), std::sin(t), 0.0)).norm() <= 1e-14 * std::max(1.0, std::abs(t)));
    CHECK((x.v_N - Eigen::Vector3d(-std::sin(t), std::cos(t), 0.0)).norm() <= 1e-14 * std::max(1.0, std::abs(t)));
  }
}

TEST_CASE("Kepler propagation conserves energy and angular momentum and is reversible", "[kepler]") {
  for (const auto& c : astro_ref::kKeplerCases) {
    INFO(c.name);
    const CartesianState x0{vec(c.r0), vec(c.v0)};
    const CartesianState x = propagate_kepler(c.mu, x0, c.dt);
    const double e0 = srpctl::astro::specific_energy(c.mu, x0);
    const double scale = 0.5 * x0.v_N.squaredNorm() + c.mu / x0.r_N.norm();  // |kinetic| + |potential|
    CHECK(std::abs(srpctl::astro::specific_energy(c.mu, x) - e0) <= 1e-13 * scale);
    const Eigen::Vector3d h0 = srpctl::astro::specific_angular_momentum(x0);
    CHECK((srpctl::astro::specific_angular_momentum(x) - h0).norm() <= 1e-12 * h0.norm());
    // Going back, the far state's rounding (ε|r|, absolute) returns roughly unamplified in absolute terms:
    // relative to |r0| it grows by |r|/|r0| (1000 for the long hyperbola).
    const double growth = std::max(1.0, x.r_N.norm() / x0.r_N.norm());
    const CartesianState back = propagate_kepler(c.mu, x, -c.dt);
    CHECK(rel(back.r_N, x0.r_N) <= 1e-12 * growth);
    CHECK(rel(back.v_N, x0.v_N) <= 1e-12 * growth);
  }
}

TEST_CASE("Kepler propagation rejects invalid input with a reason", "[kepler]") {
  const CartesianState ok{{7e6, 0, 0}, {0, 7.5e3, 0}};
  CHECK_THROWS_AS(propagate_kepler(0.0, ok, 10.0), AstroError);
  CHECK_THROWS_AS(propagate_kepler(-1.0, ok, 10.0), AstroError);
  CHECK_THROWS_AS(propagate_kepler(3.986e14, CartesianState{{0, 0, 0}, {1, 0, 0}}, 10.0), AstroError);
  CHECK_THROWS_AS(propagate_kepler(3.986e14, CartesianState{{NAN, 0, 0}, {1, 0, 0}}, 10.0), AstroError);
  CHECK_THROWS_AS(propagate_kepler(3.986e14, ok, INFINITY), AstroError);
  CHECK_THROWS_WITH(propagate_kepler(3.986e14, CartesianState{{0, 0, 0}, {1, 0, 0}}, 10.0), Catch::Contains("|r0|"));
  // dt = 0 is the identity.
  const CartesianState same = propagate_kepler(3.986e14, ok, 0.0);
  CHECK(same.r_N == ok.r_N);
  CHECK(same.v_N == ok.v_N);
}
