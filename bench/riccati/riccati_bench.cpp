// CARE and DARE solve time (balancing, ordered Schur, Newton refinement, all checks) for n = 4, 6,
// 20, 60 states and m = max(1, n/2) inputs. Systems: A, B with i.i.d. N(0, 1/n) entries from a
// fixed-seed std::mt19937_64 (generically controllable, hence stabilizable), Q = I, R = I.
#include <benchmark/benchmark.h>

#include <random>

#include "srpctl/control/riccati.hpp"

namespace {

struct System {
  Eigen::MatrixXd A, B, Q, R;
};

System random_system(Eigen::Index n) {
  const Eigen::Index m = std::max<Eigen::Index>(1, n / 2);
  std::mt19937_64 gen(20240601u + static_cast<unsigned>(n));
  std::normal_distribution<double> g(0.0, 1.0 / std::sqrt(static_cast<double>(n)));
  System s{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, m), Eigen::MatrixXd::Identity(n, n),
           Eigen::MatrixXd::Identity(m, m)};
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) s.A(i, j) = g(gen);
    for (Eigen::Index j = 0; j < m; ++j) s.B(i, j) = g(gen);
  }
  return s;
}

void BM_care(benchmark::State& state) {
  const System s = random_system(state.range(0));
  double residual = 0.0;
  for (auto _ : state) {
    const auto sol = srpctl::control::care(s.A, s.B, s.Q, s.R);
    residual = sol.relative_residual;
    benchmark::DoNotOptimize(sol.X.data());
  }
  state.counters["rel_residual"] = residual;
}

void BM_dare(benchmark::State& state) {
  const System s = random_system(state.range(0));
  double residual = 0.0;
  for (auto _ : state) {
    const auto sol = srpctl::control::dare(s.A, s.B, s.Q, s.R);
    residual = sol.relative_residual;
    benchmark::DoNotOptimize(sol.X.data());
  }
  state.counters["rel_residual"] = residual;
}

}  // namespace

BENCHMARK(BM_care)->Arg(4)->Arg(6)->Arg(20)->Arg(60)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_dare)->Arg(4)->Arg(6)->Arg(20)->Arg(60)->Unit(benchmark::kMicrosecond);
