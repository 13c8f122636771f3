// What the seam between hostsim and the firmware costs: one step of the paper mission's own design through
// the loaded C entry point (function pointers into the shared object hostsim compiles, as its ModuleStep
// calls them: step_si, estimate_si, counters) against the same step compiled into the caller from the
// generated header (srpctl/gains/paper.hpp), per arithmetic. Both step the same measurement sequence.
// The per-sample cost of a whole `hostsim run` (integrator and all) is what this is to be compared with
// (module_bench.py prints both).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "srpctl/firmware/lanes.hpp"
#include "srpctl/gains/paper.hpp"
#include "srpctl/hostsim/firmware_module.hpp"

namespace {

namespace gains = srpctl::gains::paper;
namespace hs = srpctl::hostsim;

const hs::FirmwareModule& module() {
  static const std::shared_ptr<const hs::FirmwareModule> m = [] {
    const char* path = std::getenv("SRPCTL_SEAM_MODULE");
    if (path == nullptr) throw std::runtime_error("set SRPCTL_SEAM_MODULE to libsrpctl_paper_sil.so");
    return hs::FirmwareModule::load(path, "paper", path);
  }();
  return *m;
}

double reading(std::size_t k, std::size_t i) { return 5.0 * static_cast<double>((k * 7 + i * 3) % 11) - 25.0; }

void through_module(benchmark::State& state, srpctl::mission::Arithmetic a) {
  const hs::ModuleLane& lane = module().lane(a);
  std::vector<double> storage(module().storage_bytes() / sizeof(double) + 1);
  (void)lane.create(storage.data());
  std::size_t k = 0;
  double y[gains::kOutputs], u[gains::kInputs], z[gains::kPlantStates + gains::kDisturbanceStates];
  srpctl_step_counters c{};
  for (auto _ : state) {
    for (std::size_t i = 0; i < gains::kOutputs; ++i) y[i] = reading(k, i);
    benchmark::DoNotOptimize(lane.step_si(storage.data(), y, 1, u));
    lane.estimate_si(storage.data(), z);
    lane.counters(storage.data(), &c);
    benchmark::DoNotOptimize(u);
    benchmark::DoNotOptimize(z);
    ++k;
  }
}

template <const auto& Table>
void compiled_in(benchmark::State& state) {
  auto controller = srpctl::fw::make_controller(Table);
  std::size_t k = 0;
  srpctl::fw::Vec<double, gains::kOutputs> y{};
  srpctl::fw::Vec<double, gains::kInputs> u{};
  for (auto _ : state) {
    for (std::size_t i = 0; i < gains::kOutputs; ++i) y[i] = reading(k, i);
    benchmark::DoNotOptimize(controller.step_si(y, true, u));
    benchmark::DoNotOptimize(controller.estimate());
    benchmark::DoNotOptimize(controller.counters());
    ++k;
  }
}

void BM_module_double(benchmark::State& s) { through_module(s, srpctl::mission::Arithmetic::float64); }
void BM_module_float(benchmark::State& s) { through_module(s, srpctl::mission::Arithmetic::float32); }
void BM_module_q31(benchmark::State& s) { through_module(s, srpctl::mission::Arithmetic::q31); }
BENCHMARK(BM_module_double);
BENCHMARK(compiled_in<gains::kDouble>)->Name("BM_compiled_in_double");
BENCHMARK(BM_module_float);
BENCHMARK(compiled_in<gains::kFloat>)->Name("BM_compiled_in_float");
BENCHMARK(BM_module_q31);
BENCHMARK(compiled_in<gains::kQ31>)->Name("BM_compiled_in_q31");

}  // namespace

BENCHMARK_MAIN();
