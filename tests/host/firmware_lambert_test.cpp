// The firmware's Lambert solver (srpctl/firmware/lambert.hpp, universal variables) against hostsim's
// astro::solve_lambert (Izzo's method, itself tested against published solutions in tests/host/astro), and
// the identity that defines a solution: (r1, v1) flown for tof by the firmware's own Kepler propagation
// (reference_arc.hpp's arc_state) lands on r2. Then its statuses on problems it cannot solve.
#include <Eigen/Dense>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "srpctl/astro/lambert.hpp"
#include "srpctl/firmware/lambert.hpp"
#include "srpctl/mission/mission.hpp"

namespace {

namespace fw = srpctl::fw;
namespace astro = srpctl::astro;

constexpr double kMu = 3.986004418e14;  // m^3/s^2, the shipped missions'

fw::Vec<double, 3> to_fw(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d to_eigen(const fw::Vec<double, 3>& v) { return {v[0], v[1], v[2]}; }

fw::LambertProblem problem(double mu, const Eigen::Vector3d& r1, const Eigen::Vector3d& r2, double tof, int revs,
                           fw::LambertBranch branch, bool retrograde) {
  fw::LambertProblem p{};
  p.mu = mu;
  p.r1_N = to_fw(r1);
  p.r2_N = to_fw(r2);
  p.tof_s = tof;
  p.revs = revs;
  p.branch = branch;
  p.retrograde = retrograde;
  return p;
}

// hostsim's solution of the same revolutions and branch (its list: N = 0, then low, high for N = 1..).
astro::LambertSolution hostsim_solution(const fw::LambertProblem& p) {
  const auto sols = astro::solve_lambert(p.mu, to_eigen(p.r1_N), to_eigen(p.r2_N), p.tof_s, p.revs, p.retrograde);
  const std::size_t n = static_cast<std::size_t>(p.revs);
  const std::size_t index = n == 0 ? 0 : (p.branch == fw::LambertBranch::kLow ? 2 * n - 1 : 2 * n);
  const astro::LambertSolution s = sols.at(index);
  REQUIRE(s.revs == p.revs);
  if (p.revs > 0)
    REQUIRE(s.branch == (p.branch == fw::LambertBranch::kLow ? astro::LambertBranch::low : astro::LambertBranch::high));
  return s;
}

// The largest differences seen: v1 and v2 relative to |v|, the landing miss relative to |r2|.
struct Agreement {
  double v_relative = 0;
  double landing_relative = 0;
  int most_iterations = 0;
  int solved = 0;

  void add(const fw::LambertProblem& p) {
    const fw::LambertSolution fs = fw::solve_lambert(p);
    INFO("revs " << p.revs << " branch " << static_cast<int>(p.branch) << " retrograde " << p.retrograde << " tof "
                 << p.tof_s);
    REQUIRE(fs.status == fw::LambertStatus::kOk);
    const astro::LambertSolution hs = hostsim_solution(p);
    v_relative = std::max(v_relative, (to_eigen(fs.v1_N) - hs.v1).norm() / hs.v1.norm());
    v_relative = std::max(v_relative, (to_eigen(fs.v2_N) - hs.v2).norm() / hs.v2.norm());
    fw::ReferenceArc<double> arc{p.mu, {p.r1_N, fs.v1_N}, p.tof_s};
    const fw::ArcSample<double> end = fw::arc_state(arc, p.tof_s);
    INFO(std::setprecision(17) << "r1 " << to_eigen(p.r1_N).transpose() << " r2 " << to_eigen(p.r2_N).transpose()
                               << " v1 " << to_eigen(fs.v1_N).transpose() << " hostsim " << hs.v1.transpose()
                               << " arc iterations " << end.iterations);
    REQUIRE(end.status == fw::ArcStatus::kOk);
    const Eigen::Vector3d r2 = to_eigen(p.r2_N);
    landing_relative = std::max(landing_relative, (to_eigen(end.x.r_N) - r2).norm() / r2.norm());
    // The arc's velocity at r2 is v2 too.
    v_relative = std::max(v_relative, (to_eigen(end.x.v_N) - to_eigen(fs.v2_N)).norm() / hs.v2.norm());
    most_iterations = std::max(most_iterations, fs.iterations);
    ++solved;
  }
};

std::ostream& operator<<(std::ostream& os, const Agreement& a) {
  return os << a.solved << " solved: v within " << a.v_relative << " relative, landing within " << a.landing_relative
            << " of |r2|, at most " << a.most_iterations << " evaluations";
}

Eigen::Vector3d padded(const Eigen::VectorXd& v) { return {v[0], v[1], v.size() > 2 ? v[2] : 0.0}; }

bool zero_velocities(const fw::LambertSolution& s) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!(s.v1_N[i] == 0.0 && s.v2_N[i] == 0.0)) return false;
  return true;
}

// A geometry for the multi-revolution cases: 7000 km to 9000 km, 100° apart, the plane inclined 0.4 rad.
fw::LambertProblem multi_rev_problem(double tof, int revs, fw::LambertBranch branch, bool retrograde) {
  const Eigen::Vector3d r1(7000e3, 0, 0);
  const double angle = 100.0 * M_PI / 180.0;
  const Eigen::Vector3d r2 =
      9000e3 * Eigen::Vector3d(std::cos(angle), std::sin(angle) * std::cos(0.4), std::sin(angle) * std::sin(0.4));
  return problem(kMu, r1, r2, tof, revs, branch, retrograde);
}

}  // namespace

TEST_CASE("lambert: the shipped missions' arcs agree with hostsim and land on their targets") {
  Agreement a;
  int missions = 0;
  for (const char* name : {"leo-cubesat", "paper", "srp-drift-24h", "leo-orbit-raise"}) {
    const auto m = srpctl::mission::load_mission(std::string(SRPCTL_MISSIONS_DIR) + "/" + name + ".toml");
    REQUIRE(m.guidance.has_value());
    const auto& gd = *m.guidance;
    INFO(name);
    REQUIRE(gd.revolutions == 0);
    a.add(problem(m.mission.mu_m3_s2, padded(m.scenario.meco_position_m), padded(gd.target_position_m),
                  gd.time_of_flight_s, 0, fw::LambertBranch::kNone, gd.retrograde));
    ++missions;
  }
  INFO(a);
  CHECK(missions == 4);
  CHECK(a.v_relative < 5e-14);
  CHECK(a.landing_relative < 5e-14);
  CHECK(a.most_iterations <= 8);
}

TEST_CASE("lambert: leo-cubesat's arc is the v1 the reference-arc digest holds") {
  // missions/leo-cubesat.toml: MECO (6878137, 0, 0) m to (-2813918, 3899126, 4919472) m in 1800 s; v1 as
  // astro::solve_lambert gave it (tests/target/reference_arc_digest.cpp's first arc).
  const auto s = fw::solve_lambert(
      problem(kMu, {6878137.0, 0, 0}, {-2813918.0, 3899126.0, 4919472.0}, 1800.0, 0, fw::LambertBranch::kNone, false));
  REQUIRE(s.status == fw::LambertStatus::kOk);
  const Eigen::Vector3d want(-0x1.c50648739081fp-2, 0x1.278e35021f74ap+12, 0x1.74e5ef1ea046ap+12);
  CHECK((to_eigen(s.v1_N) - want).norm() < 1e-12 * want.norm());
}

TEST_CASE("lambert: multi-revolution N = 1, 2, both branches, prograde and retrograde, as hostsim's branches") {
  Agreement a;
  for (const bool retrograde : {false, true}) {
    for (const double tof : {20000.0, 30000.0, 50000.0}) {
      const auto p0 = multi_rev_problem(tof, 0, fw::LambertBranch::kNone, retrograde);
      const int feasible = astro::lambert_max_revolutions(p0.mu, to_eigen(p0.r1_N), to_eigen(p0.r2_N), tof, retrograde);
      INFO("tof " << tof << " retrograde " << retrograde << " feasible " << feasible);
      CHECK(feasible >= 1);
      a.add(p0);
      for (int n = 1; n <= std::min(feasible, 2); ++n) {
        for (const auto branch : {fw::LambertBranch::kLow, fw::LambertBranch::kHigh})
          a.add(multi_rev_problem(tof, n, branch, retrograde));
      }
    }
  }
  INFO(a);
  CHECK(a.solved == 30);
  CHECK(a.v_relative < 5e-12);
  CHECK(a.landing_relative < 5e-12);
  CHECK(a.most_iterations <= 24);
}

TEST_CASE("lambert: a transfer plane containing the z axis ((r1 x r2).z = 0): the short way is prograde") {
  Agreement a;
  for (const bool retrograde : {false, true})
    a.add(problem(kMu, {7000e3, 0, 0}, {0, 0, 8000e3}, 2000.0, 0, fw::LambertBranch::kNone, retrograde));
  INFO(a);
  CHECK(a.v_relative < 5e-14);
}

TEST_CASE("lambert: random problems agree with hostsim, land on r2, and are feasible where hostsim's are") {
  std::uint64_t state = 0x1a3be27;
  const auto uniform = [&state] {  // in [0, 1)
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  const auto direction = [&uniform] {
    Eigen::Vector3d d;
    do {
      for (int i = 0; i < 3; ++i) d[i] = 2 * uniform() - 1;
    } while (d.norm() < 0.1 || d.norm() > 1.0);
    return d.normalized();
  };
  Agreement a;
  int multi = 0;
  int no_solution = 0;
  int hostsim_refused = 0;
  for (int k = 0; k < 2000; ++k) {
    // One draw a statement: the order of a product's operands or of a call's arguments is unspecified, and
    // the problems must not depend on the compiler.
    const double r1_m = 6.6e6 + 3.56e7 * uniform();
    const Eigen::Vector3d r1 = r1_m * direction();
    const double r2_m = 6.6e6 + 3.56e7 * uniform();
    const Eigen::Vector3d r2 = r2_m * direction();
    if (r1.normalized().cross(r2.normalized()).norm() < 1e-3) continue;
    const double period = 2 * M_PI * std::sqrt(std::pow(r1.norm(), 3) / kMu);
    const double tof = period * (0.05 + 2.95 * uniform());
    const bool retrograde = uniform() < 0.3;
    int feasible = 0;
    try {
      feasible = astro::lambert_max_revolutions(kMu, r1, r2, tof, retrograde);
      (void)astro::solve_lambert(kMu, r1, r2, tof, std::min(feasible, 2), retrograde);
    } catch (const astro::LambertError&) {
      ++hostsim_refused;  // its landing check (ill-conditioned geometry): nothing to compare with
      continue;
    }
    a.add(problem(kMu, r1, r2, tof, 0, fw::LambertBranch::kNone, retrograde));
    for (int n = 1; n <= std::min(feasible, 2); ++n) {
      for (const auto branch : {fw::LambertBranch::kLow, fw::LambertBranch::kHigh}) {
        a.add(problem(kMu, r1, r2, tof, n, branch, retrograde));
        ++multi;
      }
    }
    // One revolution more than hostsim finds feasible: below that count's minimum time.
    if (feasible < fw::kLambertMaxRevolutions) {
      const auto s = fw::solve_lambert(problem(kMu, r1, r2, tof, feasible + 1, fw::LambertBranch::kLow, retrograde));
      INFO("N = " << feasible + 1 << " tof " << tof);
      CHECK(s.status == fw::LambertStatus::kNoSolution);
      CHECK(zero_velocities(s));
      no_solution += s.status == fw::LambertStatus::kNoSolution ? 1 : 0;
    }
  }
  INFO(a << "; " << multi << " multi-revolution; " << no_solution << " kNoSolution; hostsim refused "
         << hostsim_refused);
  CHECK(a.solved >= 5500);
  CHECK(multi >= 3500);
  CHECK(no_solution == 2000);
  CHECK(hostsim_refused == 0);
  CHECK(a.v_relative < 1e-10);
  CHECK(a.landing_relative < 1e-10);
  CHECK(a.most_iterations <= 60);
}

TEST_CASE("lambert: wide random problems give a solution or a status, never a NaN; v as hostsim's where both solve") {
  // |r| 1e3..1e12 m, tof 1e-3..1e9 s, N 0..4: speeds far beyond escape, arcs through the centre, thousands of
  // revolutions' worth of time. Where y cancels (fast hyperbolas) the status is kIllConditioned; where hostsim
  // verifies a solution too, v1 agrees with it (where they differ most, the firmware's lands better).
  std::uint64_t state = 0x5eed2026;
  const auto uniform = [&state] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1p-53;
  };
  int statuses[6] = {0, 0, 0, 0, 0, 0};
  int compared = 0;
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const double m1 = std::pow(10.0, 3.0 + 9.0 * uniform());
    const double m2 = std::pow(10.0, 3.0 + 9.0 * uniform());
    fw::LambertProblem p{};
    p.mu = kMu;
    for (std::size_t i = 0; i < 3; ++i) {
      p.r1_N[i] = m1 * (2 * uniform() - 1);
      p.r2_N[i] = m2 * (2 * uniform() - 1);
    }
    p.tof_s = std::pow(10.0, -3.0 + 12.0 * uniform());
    p.revs = uniform() < 0.5 ? 0 : static_cast<int>(5 * uniform());
    const bool low = uniform() < 0.5;
    p.branch = p.revs == 0 ? fw::LambertBranch::kNone : (low ? fw::LambertBranch::kLow : fw::LambertBranch::kHigh);
    p.retrograde = uniform() < 0.5;
    const fw::LambertSolution s = fw::solve_lambert(p);
    const int status = static_cast<int>(s.status);
    REQUIRE(status >= 0);
    REQUIRE(status <= 5);
    ++statuses[status];
    CHECK(s.iterations <= fw::kLambertMaxIterations);
    for (std::size_t i = 0; i < 3; ++i) {
      REQUIRE(std::isfinite(s.v1_N[i]));
      REQUIRE(std::isfinite(s.v2_N[i]));
    }
    if (s.status != fw::LambertStatus::kOk) {
      CHECK(zero_velocities(s));
      continue;
    }
    astro::LambertSolution hs;
    try {
      hs = hostsim_solution(p);
    } catch (const astro::LambertError&) {
      continue;  // refused, or its landing check failed: nothing to compare with
    }
    ++compared;
    worst = std::max(worst, (to_eigen(s.v1_N) - hs.v1).norm() / hs.v1.norm());
  }
  INFO("kOk " << statuses[0] << ", kDegenerateTransfer " << statuses[2] << ", kNoSolution " << statuses[3]
              << ", kNotConverged " << statuses[4] << ", kIllConditioned " << statuses[5] << "; " << compared
              << " compared with hostsim, v1 within " << worst);
  CHECK(statuses[1] == 0);
  CHECK(statuses[0] >= 7500);
  CHECK(statuses[5] >= 2000);
  CHECK(compared >= 5300);
  CHECK(worst < 1e-6);
}

TEST_CASE("lambert: problems it cannot solve give a status and zero velocities, never a NaN") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const auto good =
      problem(kMu, {6878137.0, 0, 0}, {-2813918.0, 3899126.0, 4919472.0}, 1800.0, 0, fw::LambertBranch::kNone, false);
  const auto expect = [](const fw::LambertProblem& p, fw::LambertStatus status, int max_iterations) {
    const fw::LambertSolution s = fw::solve_lambert(p, max_iterations);
    CHECK(s.status == status);
    CHECK(zero_velocities(s));
    return s;
  };
  const auto expect_invalid = [&expect](const fw::LambertProblem& p) {
    expect(p, fw::LambertStatus::kInvalidProblem, fw::kLambertMaxIterations);
  };
  auto p = good;
  p.r1_N = {0, 0, 0};  // at the centre
  expect_invalid(p);
  p = good;
  p.r2_N = {0, 0, 0};
  expect_invalid(p);
  p = good;
  p.r1_N[1] = nan;
  expect_invalid(p);
  p = good;
  p.r2_N[2] = inf;
  expect_invalid(p);
  p = good;
  p.r1_N = {1e200, 0, 0};  // |r|² overflows
  expect_invalid(p);
  for (const double mu : {0.0, -kMu, nan, inf}) {
    p = good;
    p.mu = mu;
    expect_invalid(p);
  }
  for (const double tof : {0.0, -1.0, nan, inf}) {
    p = good;
    p.tof_s = tof;
    expect_invalid(p);
  }
  p = good;
  p.revs = -1;
  expect_invalid(p);
  p = good;
  p.revs = fw::kLambertMaxRevolutions + 1;
  p.branch = fw::LambertBranch::kLow;
  expect_invalid(p);
  p = good;
  p.branch = fw::LambertBranch::kLow;  // a branch for N = 0
  expect_invalid(p);
  p = good;
  p.revs = 1;  // N = 1 without a branch
  expect_invalid(p);

  // 0° and 180° transfers, and within 1e-7 rad of them: the plane is undefined. 1e-5 rad from 180° is solved.
  const auto degenerate = [&expect](const fw::LambertProblem& q) {
    expect(q, fw::LambertStatus::kDegenerateTransfer, fw::kLambertMaxIterations);
  };
  p = good;
  p.r2_N = {2 * good.r1_N[0], 0, 0};
  degenerate(p);
  p.r2_N = {-8e6, 0, 0};
  degenerate(p);
  p.r2_N = {-8e6, 8e6 * 1e-7, 0};
  degenerate(p);
  p.r2_N = {8e6, 0, -8e6 * 1e-7};
  degenerate(p);
  p.r2_N = {-8e6, 8e6 * 1e-5, 0};
  Agreement near_180;
  near_180.add(p);
  INFO("1e-5 rad from 180 degrees: " << near_180);
  CHECK(near_180.v_relative < 2e-10);
  CHECK(near_180.landing_relative < 2e-10);

  // Below the N-revolution minimum time: leo-cubesat's 1800 s is far less than one revolution (5677 s).
  p = good;
  p.revs = 1;
  p.branch = fw::LambertBranch::kHigh;
  const auto short_n1 = expect(p, fw::LambertStatus::kNoSolution, fw::kLambertMaxIterations);
  CHECK(short_n1.iterations > 0);

  // 1e9 m in 1000 s (1000 km/s, a hundred times the escape speed): y cancels to 1e-5 of its terms. The same
  // geometry at 1e8 m (100 km/s) is solved.
  p = problem(kMu, {7e6, 0, 0}, {0, 1e9, 0}, 1000.0, 0, fw::LambertBranch::kNone, false);
  expect(p, fw::LambertStatus::kIllConditioned, fw::kLambertMaxIterations);
  Agreement fast;
  fast.add(problem(kMu, {7e6, 0, 0}, {0, 1e8, 0}, 1000.0, 0, fw::LambertBranch::kNone, false));
  INFO("100 km/s: " << fast);
  CHECK(fast.v_relative < 1e-10);
  CHECK(fast.landing_relative < 1e-10);

  // The iteration budget forced small: kNotConverged after exactly that many evaluations.
  for (const int budget : {1, 2}) {
    const auto s = expect(good, fw::LambertStatus::kNotConverged, budget);
    CHECK(s.iterations == budget);
  }
  expect(good, fw::LambertStatus::kNotConverged, 0);
  auto multi = multi_rev_problem(30000.0, 1, fw::LambertBranch::kLow, false);
  const auto s = expect(multi, fw::LambertStatus::kNotConverged, 5);  // within the minimum's search
  CHECK(s.iterations == 5);
  const auto full = fw::solve_lambert(multi);
  REQUIRE(full.status == fw::LambertStatus::kOk);
  expect(multi, fw::LambertStatus::kNotConverged, full.iterations - 1);  // within the root's
}
