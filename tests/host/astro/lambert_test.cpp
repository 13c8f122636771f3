// Lambert (Izzo 2015) against the published vectors of docs/design.md 4, the scipy-refined values of
// tests/reference/astro/make_reference.py, 10,000 random problems whose every solution is propagated
// by Kepler onto r2, branch structure, and the error cases.
#include "srpctl/astro/lambert.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "astro_reference.inc"
#include "srpctl/astro/kepler.hpp"
#include "test_util.hpp"

namespace {

using srpctl::astro::LambertBranch;
using srpctl::astro::LambertError;
using srpctl::astro::LambertSolution;
using srpctl::astro::solve_lambert;

constexpr double kMuKm = 398600.4418;

using srpctl::astro::test::vec;

using srpctl::astro::test::rel;

// Portable uniform in [0, 1): mt19937_64's sequence is fixed by the standard, the distributions are not.
class Uniform {
 public:
  explicit Uniform(std::uint64_t seed) : gen_(seed) {}
  double operator()() { return static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  double operator()(double lo, double hi) { return lo + (hi - lo) * (*this)(); }

 private:
  std::mt19937_64 gen_;
};

Eigen::Vector3d random_direction(Uniform& u, bool planar) {
  if (planar) {
    const double a = u(0.0, 2.0 * M_PI);
    return {std::cos(a), std::sin(a), 0.0};
  }
  const double z = u(-1.0, 1.0);
  const double a = u(0.0, 2.0 * M_PI);
  const double s = std::sqrt(1.0 - z * z);
  return {s * std::cos(a), s * std::sin(a), z};
}

}  // namespace

TEST_CASE("Lambert reproduces Vallado Example 7-5", "[lambert]") {
  const auto& ref = astro_ref::kLambertRefined[0];
  const auto sols = solve_lambert(kMuKm, vec(ref.r1), vec(ref.r2), ref.tof);
  REQUIRE(sols.size() == 1);
  CHECK(sols[0].revs == 0);
  CHECK(sols[0].branch == LambertBranch::none);
  // Published with 10 significant digits (docs/design.md 4): 1e-9 relative is their precision.
  CHECK(rel(sols[0].v1, {2.058913354, 2.915964352, 0}) <= 1e-9);
  CHECK(rel(sols[0].v2, {-3.451564845, 0.910314248, 0}) <= 1e-9);
  // Shooting-refined values (scipy, miss ~1e-11 km): agreement to 1e-12.
  CHECK(rel(sols[0].v1, vec(ref.v1)) <= 1e-12);
  CHECK(rel(sols[0].v2, vec(ref.v2)) <= 1e-12);
}

TEST_CASE("Lambert reproduces Curtis Example 5.2 (3D)", "[lambert]") {
  const auto& ref = astro_ref::kLambertRefined[1];
  const auto sols = solve_lambert(kMuKm, vec(ref.r1), vec(ref.r2), ref.tof);
  REQUIRE(sols.size() == 1);
  CHECK(rel(sols[0].v1, {-5.992495020, 1.925366714, 3.245638050}) <= 1e-9);
  CHECK(rel(sols[0].v2, {-3.312458503, -4.196619008, -0.385289060}) <= 1e-9);
  CHECK(rel(sols[0].v1, vec(ref.v1)) <= 1e-12);
  CHECK(rel(sols[0].v2, vec(ref.v2)) <= 1e-12);
}

TEST_CASE("Lambert solves the retrograde quarter orbit of the unit circle", "[lambert]") {
  // mu = 1, 270° clockwise along the unit circle: v1 = (0, -1, 0), v2 = (1, 0, 0) exactly.
  const auto sols = solve_lambert(1.0, {1, 0, 0}, {0, 1, 0}, 1.5 * M_PI, 0, true);
  REQUIRE(sols.size() == 1);
  CHECK((sols[0].v1 - Eigen::Vector3d(0, -1, 0)).norm() <= 1e-13);
  CHECK((sols[0].v2 - Eigen::Vector3d(1, 0, 0)).norm() <= 1e-13);
  // The prograde quarter (90° counter-clockwise, tof = π/2) is the same circle the other way.
  const auto pro = solve_lambert(1.0, {1, 0, 0}, {0, 1, 0}, 0.5 * M_PI);
  CHECK((pro[0].v1 - Eigen::Vector3d(0, 1, 0)).norm() <= 1e-13);
  CHECK((pro[0].v2 - Eigen::Vector3d(-1, 0, 0)).norm() <= 1e-13);
}

TEST_CASE("Lambert orientation: prograde has h along +z, retrograde along -z, also the long way", "[lambert]") {
  // r2 at 225° from r1: the prograde (counter-clockwise) arc is the long way round.
  const Eigen::Vector3d r1(7000.0, 0.0, 0.0);
  const Eigen::Vector3d r2(-6000.0, -6000.0, 0.0);
  for (bool retro : {false, true}) {
    const auto sols = solve_lambert(kMuKm, r1, r2, 5000.0, 0, retro);
    const double hz = r1.cross(sols[0].v1).z();
    CHECK((retro ? hz < 0.0 : hz > 0.0));
    const auto arrival = srpctl::astro::propagate_kepler(kMuKm, {r1, sols[0].v1}, 5000.0);
    CHECK(rel(arrival.r_N, r2) <= 1e-12);
  }
}

TEST_CASE("Lambert multi-revolution: both branches around the minimum-time solution", "[lambert]") {
  const Eigen::Vector3d r1(7000.0, 0.0, 0.0);
  const Eigen::Vector3d r2(0.0, 8000.0, 1000.0);
  const double tof = 3.0 * 2.0 * M_PI * std::sqrt(7500.0 * 7500.0 * 7500.0 / kMuKm);
  const int nmax = srpctl::astro::lambert_max_revolutions(kMuKm, r1, r2, tof);
  REQUIRE(nmax >= 2);
  const auto sols = solve_lambert(kMuKm, r1, r2, tof, nmax);
  REQUIRE(sols.size() == static_cast<std::size_t>(2 * nmax + 1));
  for (int n = 1; n <= nmax; ++n) {
    const LambertSolution& low = sols[static_cast<std::size_t>(2 * n - 1)];
    const LambertSolution& high = sols[static_cast<std::size_t>(2 * n)];
    CHECK(low.revs == n);
    CHECK(high.revs == n);
    CHECK(low.branch == LambertBranch::low);
    CHECK(high.branch == LambertBranch::high);
    CHECK(low.x < high.x);               // left / right of x_min
    CHECK(rel(low.v1, high.v1) > 1e-3);  // two distinct arcs
    for (const auto* s : {&low, &high}) {
      const auto arrival = srpctl::astro::propagate_kepler(kMuKm, {r1, s->v1}, tof);
      CHECK(rel(arrival.r_N, r2) <= 1e-11);
      CHECK(rel(arrival.v_N, s->v2) <= 1e-10);
    }
  }
  CHECK(std::string(srpctl::astro::to_string(LambertBranch::low)) == "low");
  CHECK(std::string(srpctl::astro::to_string(LambertBranch::high)) == "high");
  CHECK(std::string(srpctl::astro::to_string(LambertBranch::none)) == "none");
}

// A conic that passes within 0.1 % of |r| of the point mass (a near-collision swing-by, e.g. 600 m from
// the centre at 40x circular speed: the map v1 → r(tof)
// then has a condition number above ~1e4, and Kepler's f·r1 + g·v1 cancels by as much) is checked to 1e-7;
// every other solution to 1e-9. Both kinds are counted.
TEST_CASE("Lambert: 10,000 random problems land on r2 within 1e-9 relative", "[lambert]") {
  Uniform u(20260613);
  int problems = 0;
  int multi_problems = 0;
  int solutions = 0;
  double worst_r = 0.0;
  double worst_v = 0.0;
  int worst_iterations = 0;
  int near_collision = 0;
  double worst_near_collision = 0.0;
  for (int i = 0; i < 10000; ++i) {
    // Units cycle through km (Earth), SI (Earth) and canonical mu = 1.
    const int units = i % 3;
    const double mu = units == 0 ? kMuKm : (units == 1 ? 3.986004418e14 : 1.0);
    const double length = units == 0 ? 7000.0 : (units == 1 ? 7.0e6 : 1.0);
    const bool planar = i % 4 == 0;
    const Eigen::Vector3d r1 = length * u(0.5, 3.0) * random_direction(u, planar);
    Eigen::Vector3d r2 = length * u(0.5, 3.0) * random_direction(u, planar);
    // Keep 1e-3 rad away from the degenerate 0° and 180° geometries (tested separately below).
    const double sin_angle = r1.normalized().cross(r2.normalized()).norm();
    if (sin_angle < 1e-3) r2 = length * 2.0 * r1.normalized().cross(Eigen::Vector3d(0.3, -0.5, 0.8)).normalized();
    if (planar) r2.z() = 0.0;
    const double t_circ = 2.0 * M_PI * std::sqrt(std::pow(r1.norm(), 3) / mu);
    const double tof = t_circ * std::exp(u(std::log(0.02), std::log(6.0)));
    const bool retro = u() < 0.5;
    const int nmax = std::min(3, srpctl::astro::lambert_max_revolutions(mu, r1, r2, tof, retro));
    const auto sols = solve_lambert(mu, r1, r2, tof, nmax, retro);
    REQUIRE(sols.size() == static_cast<std::size_t>(2 * nmax + 1));
    ++problems;
    if (nmax > 0) ++multi_problems;
    for (const auto& s : sols) {
      const auto arrival = srpctl::astro::propagate_kepler(mu, {r1, s.v1}, tof);
      const double er = rel(arrival.r_N, r2);
      const double ev = rel(arrival.v_N, s.v2);
      const double h = r1.cross(s.v1).norm();
      const double alpha = 2.0 / r1.norm() - s.v1.squaredNorm() / mu;
      const double p = h * h / mu;
      const double periapsis = p / (1.0 + std::sqrt(std::max(0.0, 1.0 - p * alpha)));
      const bool ill_conditioned = periapsis < 1e-3 * std::min(r1.norm(), r2.norm());
      if (ill_conditioned) {
        ++near_collision;
        worst_near_collision = std::max(worst_near_collision, er);
        if (!(er <= 1e-7)) FAIL("problem " << i << " (near-collision arc): miss " << er);
        continue;
      }
      worst_r = std::max(worst_r, er);
      worst_v = std::max(worst_v, ev);
      worst_iterations = std::max(worst_iterations, s.iterations);
      if (!(er <= 1e-9)) {
        FAIL("problem " << i << " revs " << s.revs << " branch " << srpctl::astro::to_string(s.branch) << ": miss "
                        << er);
      }
      const double hz = r1.cross(s.v1).z();
      if (std::abs(r1.normalized().cross(r2.normalized()).z()) > 1e-6 && (retro ? hz > 0.0 : hz < 0.0))
        FAIL("problem " << i << ": angular momentum has the wrong sense");
      ++solutions;
    }
  }
  INFO("worst position miss " << worst_r << ", worst arrival velocity " << worst_v << ", max iterations "
                              << worst_iterations);
  CHECK(problems == 10000);
  CHECK(multi_problems > 2500);
  CHECK(near_collision < solutions / 50);  // measured: 320 of 22236
  CHECK(worst_r <= 1e-9);
  CHECK(worst_v <= 1e-8);
  WARN("astro.lambert random: " << solutions << " solutions, " << multi_problems << " multi-revolution problems, "
                                << near_collision << " near-collision arcs (worst miss " << worst_near_collision
                                << "); worst |r(tof) - r2|/|r2| = " << worst_r << ", worst |v(tof) - v2|/|v2| = "
                                << worst_v << ", max iterations " << worst_iterations);
}

TEST_CASE("Lambert rejects a non-positive time of flight", "[lambert][errors]") {
  CHECK_THROWS_AS(solve_lambert(kMuKm, {7000, 0, 0}, {0, 7000, 0}, 0.0), LambertError);
  CHECK_THROWS_WITH(solve_lambert(kMuKm, {7000, 0, 0}, {0, 7000, 0}, -5.0), Catch::Contains("time of flight"));
}

TEST_CASE("Lambert rejects zero radius and non-finite input", "[lambert][errors]") {
  CHECK_THROWS_WITH(solve_lambert(kMuKm, {0, 0, 0}, {0, 7000, 0}, 100.0), Catch::Contains("|r1| and |r2|"));
  CHECK_THROWS_AS(solve_lambert(kMuKm, {7000, 0, 0}, {0, 0, 0}, 100.0), LambertError);
  CHECK_THROWS_WITH(solve_lambert(kMuKm, {NAN, 0, 0}, {0, 7000, 0}, 100.0), Catch::Contains("finite"));
  CHECK_THROWS_AS(solve_lambert(kMuKm, {7000, 0, 0}, {0, 7000, 0}, INFINITY), LambertError);
  CHECK_THROWS_AS(solve_lambert(0.0, {7000, 0, 0}, {0, 7000, 0}, 100.0), LambertError);
  CHECK_THROWS_AS(solve_lambert(kMuKm, {7000, 0, 0}, {0, 7000, 0}, 100.0, -1), LambertError);
}

TEST_CASE("Lambert rejects 0 and 180 degree transfers within the stated angle", "[lambert][errors]") {
  const double eps = srpctl::astro::kLambertMinPlaneAngle;
  CHECK_THROWS_WITH(solve_lambert(kMuKm, {7000, 0, 0}, {9000, 0, 0}, 3000.0), Catch::Contains("0 degrees"));
  CHECK_THROWS_WITH(solve_lambert(kMuKm, {7000, 0, 0}, {-9000, 0, 0}, 3000.0), Catch::Contains("180 degrees"));
  const double inside = 0.5 * eps;
  CHECK_THROWS_AS(solve_lambert(kMuKm, {7000, 0, 0}, {-9000 * std::cos(inside), 9000 * std::sin(inside), 0}, 3000.0),
                  LambertError);
  CHECK_THROWS_AS(solve_lambert(kMuKm, {7000, 0, 0}, {9000 * std::cos(inside), 0, 9000 * std::sin(inside)}, 3000.0),
                  LambertError);
  // Just outside the tolerance the problem is solved and the arc lands on r2.
  const double outside = 2.0 * eps;
  const Eigen::Vector3d r2(-9000 * std::cos(outside), 9000 * std::sin(outside), 0);
  const auto sols = solve_lambert(kMuKm, {7000, 0, 0}, r2, 3000.0);
  const auto arrival = srpctl::astro::propagate_kepler(kMuKm, {{7000, 0, 0}, sols[0].v1}, 3000.0);
  CHECK(rel(arrival.r_N, r2) <= 1e-9);
}

TEST_CASE("Lambert rejects an infeasible revolution count and names the feasible one", "[lambert][errors]") {
  const Eigen::Vector3d r1(7000.0, 0.0, 0.0);
  const Eigen::Vector3d r2(0.0, 7000.0, 0.0);
  const double period = 2.0 * M_PI * std::sqrt(7000.0 * 7000.0 * 7000.0 / kMuKm);
  // 1.5 periods: one revolution is feasible, two are not (and 1.1 periods is below T_min(1)).
  REQUIRE(srpctl::astro::lambert_max_revolutions(kMuKm, r1, r2, 1.5 * period) == 1);
  CHECK(srpctl::astro::lambert_max_revolutions(kMuKm, r1, r2, 1.1 * period) == 0);
  CHECK_NOTHROW(solve_lambert(kMuKm, r1, r2, 1.5 * period, 1));
  CHECK_THROWS_WITH(solve_lambert(kMuKm, r1, r2, 1.5 * period, 2), Catch::Contains("at most 1 revolution"));
  // Half a period: not even one revolution.
  CHECK_THROWS_WITH(solve_lambert(kMuKm, r1, r2, 0.5 * period, 1), Catch::Contains("no 1-revolution solution"));
}

TEST_CASE("Lambert near the minimum time: both branches still land on r2 and stay on their side", "[lambert]") {
  // The tof where one revolution becomes feasible, bracketed by bisection on lambert_max_revolutions
  // to 1e-13 relative; just above it the two branches nearly merge (dT/dx → 0).
  const Eigen::Vector3d r1(7000.0, 0.0, 0.0);
  const Eigen::Vector3d r2(-3000.0, 6000.0, 2000.0);
  for (int n = 1; n <= 3; ++n) {
    double lo = 0.5 * n * 2.0 * M_PI * std::sqrt(7000.0 * 7000.0 * 7000.0 / kMuKm);
    double hi = 4.0 * lo;
    REQUIRE(srpctl::astro::lambert_max_revolutions(kMuKm, r1, r2, lo) < n);
    REQUIRE(srpctl::astro::lambert_max_revolutions(kMuKm, r1, r2, hi) >= n);
    while (hi - lo > 1e-13 * hi) {
      const double mid = 0.5 * (lo + hi);
      (srpctl::astro::lambert_max_revolutions(kMuKm, r1, r2, mid) >= n ? hi : lo) = mid;
    }
    CHECK_THROWS_AS(solve_lambert(kMuKm, r1, r2, lo, n), LambertError);
    for (double factor : {1.0, 1.0 + 1e-9, 1.0 + 1e-6, 1.0 + 1e-3}) {
      INFO("N = " << n << ", tof = T_min·" << factor);
      const double tof = hi * factor;
      const auto sols = solve_lambert(kMuKm, r1, r2, tof, n);
      const LambertSolution& low = sols[static_cast<std::size_t>(2 * n - 1)];
      const LambertSolution& high = sols[static_cast<std::size_t>(2 * n)];
      CHECK(low.x <= high.x);
      for (const auto* s : {&low, &high}) {
        const auto arrival = srpctl::astro::propagate_kepler(kMuKm, {r1, s->v1}, tof);
        CHECK(rel(arrival.r_N, r2) <= 1e-9);
      }
    }
  }
}

TEST_CASE("Lambert with many revolutions (N = 50) converges on both branches", "[lambert]") {
  const Eigen::Vector3d r1(7000.0, 0.0, 0.0);
  const Eigen::Vector3d r2(0.0, 7200.0, -500.0);
  const double tof = 60.0 * 2.0 * M_PI * std::sqrt(7100.0 * 7100.0 * 7100.0 / kMuKm);
  const int nmax = srpctl::astro::lambert_max_revolutions(kMuKm, r1, r2, tof);
  REQUIRE(nmax >= 50);
  const auto sols = solve_lambert(kMuKm, r1, r2, tof, 50);
  for (const auto& s : sols) {
    INFO("N = " << s.revs << " " << srpctl::astro::to_string(s.branch));
    const auto arrival = srpctl::astro::propagate_kepler(kMuKm, {r1, s.v1}, tof);
    CHECK(rel(arrival.r_N, r2) <= 1e-9);
  }
}
