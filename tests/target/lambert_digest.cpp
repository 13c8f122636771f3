// The firmware's Lambert solver (srpctl/firmware/lambert.hpp) on a target: self-checks of its statuses and of
// the landing identity (r1, v1 flown for tof by arc_state reaches r2), then a digest of every output bit
// (velocities, status, iteration count) of a fixed set of problems. The digests of host, Cortex-M4F,
// Cortex-M7, AArch64 and RISC-V must be identical (tests/target/compare-digests.sh): the solver uses no library
// elementary function, so they can be.
#include <cstddef>
#include <cstdint>
#include <limits>

#include "runner.hpp"
#include "srpctl/firmware/lambert.hpp"

namespace {

namespace fw = srpctl::fw;
using srpctl::target_test::Runner;
using srpctl::target_test::SplitMix64;

constexpr double kMu = 3.986004418e14;  // m^3/s^2

struct LambertCase {
  double r1_N[3];
  double r2_N[3];
  double tof_s;
  int revs;
  fw::LambertBranch branch;
  bool retrograde;
};

// leo-cubesat's, the paper's and srp-drift-24h's arcs (missions/*.toml), the multi-revolution geometry of
// tests/host/firmware_lambert_test.cpp (7000 km to 9000 km, 100° apart, the plane inclined 0.4 rad; r2 as
// bits) with N = 0, 1, 2 both branches, prograde and retrograde, and a plane containing the z axis.
constexpr double kR2Multi[3] = {-0x1.7d8d199583831p+20, 0x1.f2447048b99c6p+22, 0x1.a553fe97a0715p+21};
constexpr LambertCase kCases[] = {
    {{6878137.0, 0.0, 0.0}, {-2813918.0, 3899126.0, 4919472.0}, 1800.0, 0, fw::LambertBranch::kNone, false},
    {{4292870.0, 8924170.0, 0.0}, {-2000000.0, 8878000.0, 0.0}, 4000.0, 0, fw::LambertBranch::kNone, false},
    {{6878137.0, 0.0, 0.0}, {-2813509.0941928364, 6276379.144671169, 0.0}, 1800.0, 0, fw::LambertBranch::kNone, false},
    {{7000e3, 0.0, 0.0}, {kR2Multi[0], kR2Multi[1], kR2Multi[2]}, 30000.0, 0, fw::LambertBranch::kNone, false},
    {{7000e3, 0.0, 0.0}, {kR2Multi[0], kR2Multi[1], kR2Multi[2]}, 30000.0, 1, fw::LambertBranch::kLow, false},
    {{7000e3, 0.0, 0.0}, {kR2Multi[0], kR2Multi[1], kR2Multi[2]}, 30000.0, 1, fw::LambertBranch::kHigh, false},
    {{7000e3, 0.0, 0.0}, {kR2Multi[0], kR2Multi[1], kR2Multi[2]}, 30000.0, 2, fw::LambertBranch::kLow, false},
    {{7000e3, 0.0, 0.0}, {kR2Multi[0], kR2Multi[1], kR2Multi[2]}, 30000.0, 2, fw::LambertBranch::kHigh, false},
    {{7000e3, 0.0, 0.0}, {kR2Multi[0], kR2Multi[1], kR2Multi[2]}, 30000.0, 0, fw::LambertBranch::kNone, true},
    {{7000e3, 0.0, 0.0}, {kR2Multi[0], kR2Multi[1], kR2Multi[2]}, 30000.0, 1, fw::LambertBranch::kLow, true},
    {{7000e3, 0.0, 0.0}, {kR2Multi[0], kR2Multi[1], kR2Multi[2]}, 30000.0, 1, fw::LambertBranch::kHigh, true},
    {{7000e3, 0.0, 0.0}, {0.0, 0.0, 8000e3}, 2000.0, 0, fw::LambertBranch::kNone, false},
    {{7000e3, 0.0, 0.0}, {0.0, 0.0, 8000e3}, 2000.0, 0, fw::LambertBranch::kNone, true},
};

fw::LambertProblem make_problem(const LambertCase& c) {
  fw::LambertProblem p{};
  p.mu = kMu;
  for (std::size_t i = 0; i < 3; ++i) {
    p.r1_N[i] = c.r1_N[i];
    p.r2_N[i] = c.r2_N[i];
  }
  p.tof_s = c.tof_s;
  p.revs = c.revs;
  p.branch = c.branch;
  p.retrograde = c.retrograde;
  return p;
}

void fold(Runner& run, const fw::LambertSolution& s) {
  run.digest().add(static_cast<std::uint32_t>(s.status));
  run.digest().add(static_cast<std::uint32_t>(s.iterations));
  for (std::size_t i = 0; i < 3; ++i) {
    run.digest().add(s.v1_N[i]);
    run.digest().add(s.v2_N[i]);
  }
}

bool zero_velocities(const fw::LambertSolution& s) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!(s.v1_N[i] == 0.0 && s.v2_N[i] == 0.0)) return false;
  return true;
}

// (r1, v1) flown for tof lands on r2 within 1e-9 |r2| (lambert.hpp's stated landing accuracy).
bool lands(const fw::LambertProblem& p, const fw::LambertSolution& s) {
  const fw::ReferenceArc<double> arc{p.mu, {p.r1_N, s.v1_N}, p.tof_s};
  const fw::ArcSample<double> end = fw::arc_state(arc, p.tof_s);
  if (end.status != fw::ArcStatus::kOk) return false;
  fw::Vec<double, 3> miss{};
  for (std::size_t i = 0; i < 3; ++i) miss[i] = end.x.r_N[i] - p.r2_N[i];
  return fw::detail::dot3(miss, miss) <= 1e-18 * fw::detail::dot3(p.r2_N, p.r2_N);
}

void solve_and_fold(Runner& run, const fw::LambertProblem& p) {
  const fw::LambertSolution s = fw::solve_lambert(p);
  run.check(s.status == fw::LambertStatus::kOk, "solve_lambert: every problem of the set is solved");
  run.check(lands(p, s), "solve_lambert: (r1, v1) flown for tof lands on r2");
  fold(run, s);
}

void fixed_cases(Runner& run) {
  for (const LambertCase& c : kCases) solve_and_fold(run, make_problem(c));
}

// Random single-revolution problems from an integer generator (the same doubles on every target): each
// coordinate of r1 and r2 in ±4e7 m (|r| at least 6.6e6 m), tof 0.05..3 periods of the circle of |r1|.
void random_cases(Runner& run) {
  SplitMix64 rng(0x1a3be27ull);
  int solved = 0;
  while (solved < 200) {
    fw::LambertProblem p{};
    p.mu = kMu;
    for (std::size_t i = 0; i < 3; ++i) {
      p.r1_N[i] = 4e7 * rng.symmetric_unit();
      p.r2_N[i] = 4e7 * rng.symmetric_unit();
    }
    const double r1 = fw::detail::sqrt_positive(fw::detail::dot3(p.r1_N, p.r1_N));
    const double r2 = fw::detail::sqrt_positive(fw::detail::dot3(p.r2_N, p.r2_N));
    const double cosine = fw::detail::dot3(p.r1_N, p.r2_N) / (r1 * r2);
    if (r1 < 6.6e6 || r2 < 6.6e6 || cosine > 0.999 || cosine < -0.999) continue;
    const double period = 2.0 * fw::detail::kLambertPi * r1 * fw::detail::sqrt_positive(r1 / kMu);
    p.tof_s = period * (1.525 + 1.475 * rng.symmetric_unit());
    p.retrograde = (rng.next() & 3u) == 0u;
    solve_and_fold(run, p);
    ++solved;
  }
}

void bad_input_cases(Runner& run) {
  const fw::LambertProblem good = make_problem(kCases[0]);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto expect = [&run](const fw::LambertProblem& p, fw::LambertStatus status, int max_iterations,
                             const char* what) {
    const fw::LambertSolution s = fw::solve_lambert(p, max_iterations);
    run.check(s.status == status && zero_velocities(s), what);
    fold(run, s);
  };
  auto p = good;
  p.r1_N = {0.0, 0.0, 0.0};
  expect(p, fw::LambertStatus::kInvalidProblem, fw::kLambertMaxIterations, "solve_lambert: r1 = 0 is invalid");
  p = good;
  p.r2_N[1] = nan;
  expect(p, fw::LambertStatus::kInvalidProblem, fw::kLambertMaxIterations, "solve_lambert: a NaN r2 is invalid");
  p = good;
  p.mu = -1.0;
  expect(p, fw::LambertStatus::kInvalidProblem, fw::kLambertMaxIterations, "solve_lambert: mu < 0 is invalid");
  p = good;
  p.tof_s = 0.0;
  expect(p, fw::LambertStatus::kInvalidProblem, fw::kLambertMaxIterations, "solve_lambert: tof = 0 is invalid");
  p = good;
  p.r2_N = {-2.0 * good.r1_N[0], 0.0, 0.0};
  expect(p, fw::LambertStatus::kDegenerateTransfer, fw::kLambertMaxIterations,
         "solve_lambert: a 180 degree transfer is degenerate");
  p.r2_N = {3.0 * good.r1_N[0], 0.0, 0.0};
  expect(p, fw::LambertStatus::kDegenerateTransfer, fw::kLambertMaxIterations,
         "solve_lambert: a 0 degree transfer is degenerate");
  p = good;
  p.revs = 1;
  p.branch = fw::LambertBranch::kLow;
  expect(p, fw::LambertStatus::kNoSolution, fw::kLambertMaxIterations,
         "solve_lambert: 1800 s is below the 1-revolution minimum time");
  expect(good, fw::LambertStatus::kNotConverged, 2, "solve_lambert: two evaluations are too few");
  p = good;
  p.r2_N = {0.0, 1e9, 0.0};
  p.tof_s = 1000.0;
  expect(p, fw::LambertStatus::kIllConditioned, fw::kLambertMaxIterations,
         "solve_lambert: 1e9 m in 1000 s (1000 km/s) is ill-conditioned");
}

}  // namespace

int main() {
  Runner run("lambert");
  fixed_cases(run);
  random_cases(run);
  bad_input_cases(run);
  return run.finish();
}
