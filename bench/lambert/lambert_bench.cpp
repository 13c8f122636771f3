// Google Benchmark of srpctl::astro::solve_lambert. Problems (km, s, μ = 398600.4418 km³/s²):
//   single: Vallado Example 7-5 (one solution);
//   multi2: r1 = (7000, 0, 0), r2 = (−3000, 6000, 2000), tof = 3 circular periods at 7000 km, max_revs = 2
//           (five solutions: N = 0, then low/high for N = 1 and 2);
//   random: 256 random 3D problems (fixed seed), single revolution, cycled.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "srpctl/astro/lambert.hpp"

namespace {

constexpr double kMu = 398600.4418;

void BM_LambertSingleRevolution(benchmark::State& state) {
  const Eigen::Vector3d r1(15945.34, 0.0, 0.0);
  const Eigen::Vector3d r2(12214.83899, 10249.46731, 0.0);
  for (auto _ : state) benchmark::DoNotOptimize(srpctl::astro::solve_lambert(kMu, r1, r2, 4560.0));
}
BENCHMARK(BM_LambertSingleRevolution);

void BM_LambertUpToTwoRevolutions(benchmark::State& state) {
  const Eigen::Vector3d r1(7000.0, 0.0, 0.0);
  const Eigen::Vector3d r2(-3000.0, 6000.0, 2000.0);
  const double tof = 3.0 * 2.0 * M_PI * std::sqrt(7000.0 * 7000.0 * 7000.0 / kMu);
  for (auto _ : state) benchmark::DoNotOptimize(srpctl::astro::solve_lambert(kMu, r1, r2, tof, 2));
  state.counters["solutions"] = 5;
}
BENCHMARK(BM_LambertUpToTwoRevolutions);

void BM_LambertRandomSingleRevolution(benchmark::State& state) {
  std::mt19937_64 gen(42);
  auto u = [&gen](double lo, double hi) { return lo + (hi - lo) * static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  struct Problem {
    Eigen::Vector3d r1, r2;
    double tof;
  };
  std::vector<Problem> problems;
  while (problems.size() < 256) {
    Eigen::Vector3d r1(u(-1, 1), u(-1, 1), u(-1, 1));
    Eigen::Vector3d r2(u(-1, 1), u(-1, 1), u(-1, 1));
    if (r1.norm() < 0.1 || r2.norm() < 0.1 || r1.normalized().cross(r2.normalized()).norm() < 1e-3) continue;
    r1 *= 20000.0;
    r2 *= 20000.0;
    problems.push_back({r1, r2, u(600.0, 20000.0)});
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const Problem& p = problems[i++ & 255u];
    benchmark::DoNotOptimize(srpctl::astro::solve_lambert(kMu, p.r1, p.r2, p.tof));
  }
}
BENCHMARK(BM_LambertRandomSingleRevolution);

}  // namespace
