// SRP models and cylindrical shadow against hand-computed values (numbers worked out separately with
// a desk calculator / python from the formulas quoted in srp.hpp) and geometric identities.
#include "srpctl/astro/srp.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "srpctl/astro/state.hpp"

namespace {
using namespace srpctl::astro;
}  // namespace

TEST_CASE("SRP pressure at 1 AU is 1361/c and falls with the inverse square", "[srp]") {
  CHECK(solar_radiation_pressure() == Approx(4.5398073356468496e-06).epsilon(1e-15));
  CHECK(solar_radiation_pressure(2.0 * kAstronomicalUnit) == Approx(4.5398073356468496e-06 / 4.0).epsilon(1e-15));
  CHECK_THROWS_AS(solar_radiation_pressure(0.0), AstroError);
}

TEST_CASE("Cannonball SRP: a = Cr A/m P, away from the Sun", "[srp]") {
  // Cr = 1.3, A = 20 m², m = 500 kg (the paper's satellite): |a| = 1.3 · 0.04 · 4.5398e-6 = 2.3607e-7 m/s².
  const Eigen::Vector3d s = Eigen::Vector3d(1.0, 2.0, -2.0) / 3.0;
  const Eigen::Vector3d a = cannonball_acceleration({1.3, 20.0, 500.0}, s);
  CHECK(a.norm() == Approx(2.3606998145363618e-07).epsilon(1e-14));
  CHECK(a.normalized().dot(-s) == Approx(1.0).epsilon(1e-15));
  CHECK_THROWS_AS(cannonball_acceleration({1.3, 20.0, 0.0}, s), AstroError);
  CHECK_THROWS_AS(cannonball_acceleration({1.3, 20.0, 500.0}, Eigen::Vector3d(1, 1, 0)), AstroError);
}

TEST_CASE("Flat plate SRP components at 30 degrees incidence (Montenbruck & Gill eq. 3.75)", "[srp]") {
  // A/m = 0.04, ε_s = 0.3, ε_d = 0.2 (ε_a = 0.5), θ = 30°:
  //   a_n = −P·0.04·(1.3·0.75 + (2/3)·0.2·0.866025) = −1.98021e-7,  a_t = −P·0.04·0.7·0.866025·0.5 = −5.50422e-8.
  const FlatPlateSrp plate{20.0, 500.0, 0.3, 0.2};
  const PlateComponents c = flat_plate_components(plate, M_PI / 6.0);
  CHECK(c.normal == Approx(-1.9802095798866514e-07).epsilon(1e-14));
  CHECK(c.tangential == Approx(-5.5042238733399673e-08).epsilon(1e-14));
}

TEST_CASE("Flat plate SRP of a black plate is the paper's eqs. 1-4 (cos² and cos·sin)", "[srp]") {
  const FlatPlateSrp black{20.0, 500.0, 0.0, 0.0};
  const PlateComponents c = flat_plate_components(black, M_PI / 6.0);
  // E·A·cos²θ/(m c) and E·A·cosθ·sinθ/(m c) with E = 1361 W/m², A = 20 m², m = 500 kg.
  CHECK(c.normal == Approx(-1.361942200694055e-07).epsilon(1e-14));
  CHECK(c.tangential == Approx(-7.863176961914238e-08).epsilon(1e-14));
  // Purely absorbing: the acceleration is along −ŝ with magnitude P A/m cosθ.
  const Eigen::Vector3d n(1, 0, 0);
  const Eigen::Vector3d s(std::cos(M_PI / 6.0), std::sin(M_PI / 6.0), 0);
  const Eigen::Vector3d a = flat_plate_acceleration(black, n, s);
  CHECK((a + solar_radiation_pressure() * 0.04 * std::cos(M_PI / 6.0) * s).norm() <= 1e-22);
}

TEST_CASE("Flat plate SRP vector form agrees with its components and with a flipped normal", "[srp]") {
  const FlatPlateSrp plate{20.0, 500.0, 0.3, 0.2};
  const double theta = 0.7;
  // ŝ = cosθ n̂ + sinθ t̂ with n̂ and t̂ in a tilted 3D frame.
  const Eigen::Vector3d n = Eigen::Vector3d(1, 2, 2).normalized();
  const Eigen::Vector3d t = n.cross(Eigen::Vector3d(0, 0, 1)).normalized();
  const Eigen::Vector3d s = std::cos(theta) * n + std::sin(theta) * t;
  const Eigen::Vector3d a = flat_plate_acceleration(plate, n, s);
  const PlateComponents c = flat_plate_components(plate, theta);
  CHECK(a.dot(n) == Approx(c.normal).epsilon(1e-13));
  CHECK(a.dot(t) == Approx(c.tangential).epsilon(1e-13));
  CHECK(std::abs(a.dot(n.cross(t))) <= 1e-22);
  CHECK((flat_plate_acceleration(plate, -n, s) - a).norm() <= 1e-22);          // two-sided plate
  CHECK(flat_plate_acceleration(plate, t, Eigen::Vector3d(n)).norm() == 0.0);  // edge-on
  CHECK_THROWS_AS(flat_plate_components({20.0, 500.0, 0.7, 0.4}, 0.1), AstroError);
  CHECK_THROWS_AS(flat_plate_components(plate, 2.0), AstroError);
}

TEST_CASE("Paper constant SRP: w [cos² θ0, sin θ0 cos θ0] with w = 1e-6 m/s², θ0 = 0.043", "[srp]") {
  const Eigen::Vector3d a = paper_constant_srp();
  CHECK(a.x() == Approx(9.9815213931942073e-07).epsilon(1e-15));
  CHECK(a.y() == Approx(4.2947014931007752e-08).epsilon(1e-15));
  CHECK(a.z() == 0.0);
  CHECK(a.norm() == Approx(1e-6 * std::cos(0.043)).epsilon(1e-15));
}

TEST_CASE("Cylindrical shadow: behind the Earth inside R_E is dark, elsewhere lit", "[srp]") {
  const Eigen::Vector3d s(1, 0, 0);
  const double re = kEarthEquatorialRadius;
  CHECK(cylindrical_illumination({-7e6, 0, 0}, s) == 0.0);         // anti-Sun point
  CHECK(cylindrical_illumination({-7e6, re - 1.0, 0}, s) == 0.0);  // just inside the cylinder
  CHECK(cylindrical_illumination({-7e6, 0, -(re - 1.0)}, s) == 0.0);
  CHECK(cylindrical_illumination({-7e6, re + 1.0, 0}, s) == 1.0);           // just outside
  CHECK(cylindrical_illumination({-4e8, 0.72 * re, 0.72 * re}, s) == 1.0);  // off-axis distance 1.018 R_E
  CHECK(cylindrical_illumination({-4e8, 0.70 * re, 0.70 * re}, s) == 0.0);  // 0.990 R_E, far down the cylinder
  CHECK(cylindrical_illumination({7e6, 0, 0}, s) == 1.0);                   // sunward side
  CHECK(cylindrical_illumination({0, 7e6, 0}, s) == 1.0);                   // terminator plane
  CHECK(cylindrical_illumination({-1.0, 0, 0}, s) == 0.0);                  // just behind, on axis
  // Around a circular orbit of radius r the shadow arc is 2·asin(R_E/r) wide, centred on the anti-Sun point.
  const double r = 7e6;
  const double half = std::asin(re / r);
  int dark = 0;
  const int samples = 36000;
  for (int k = 0; k < samples; ++k) {
    const double phi = 2.0 * M_PI * (k + 0.5) / samples;
    dark += cylindrical_illumination({r * std::cos(phi), r * std::sin(phi), 0}, s) == 0.0 ? 1 : 0;
  }
  CHECK(std::abs(dark - 2.0 * half / (2.0 * M_PI) * samples) <= 1.0);
}

TEST_CASE("SrpModel selects each model and applies the shadow to every kind", "[srp]") {
  SrpModel m;
  m.sun_unit_N = Eigen::Vector3d(0, 1, 0);
  const Eigen::Vector3d lit(0, 7e6, 0);
  const Eigen::Vector3d dark(0, -7e6, 0);
  CHECK(srp_acceleration(m, lit).norm() == 0.0);
  m.kind = SrpKind::constant;
  m.constant_N = paper_constant_srp();
  CHECK(srp_acceleration(m, lit) == paper_constant_srp());
  m.kind = SrpKind::cannonball;
  m.cannonball = {1.3, 20.0, 500.0};
  m.sun_distance_m = 1.01 * kAstronomicalUnit;
  CHECK((srp_acceleration(m, lit) - Eigen::Vector3d(0, -2.3606998145363618e-07 / (1.01 * 1.01), 0)).norm() <= 1e-21);
  m.kind = SrpKind::flat_plate;
  m.plate = {20.0, 500.0, 0.3, 0.2};
  m.plate_normal_N = Eigen::Vector3d(0, std::cos(M_PI / 6.0), std::sin(M_PI / 6.0));
  m.sun_distance_m = kAstronomicalUnit;
  const PlateComponents c = flat_plate_components(m.plate, M_PI / 6.0);
  CHECK(srp_acceleration(m, lit).dot(m.plate_normal_N) == Approx(c.normal).epsilon(1e-13));
  for (SrpKind kind : {SrpKind::constant, SrpKind::cannonball, SrpKind::flat_plate}) {
    m.kind = kind;
    m.shadow = false;
    CHECK(srp_acceleration(m, dark).norm() > 0.0);
    m.shadow = true;
    CHECK(srp_acceleration(m, dark).norm() == 0.0);
    CHECK(srp_acceleration(m, lit).norm() > 0.0);
  }
}
