// The consumer's program: the installed firmware step, from the tables the package's gaingen generated,
// closes the loop in double around the design's own discrete model (as tests/target/loop_digest.cpp)
// from 1 output unit off the arc with a constant disturbance; exit 0 when the error has settled to
// rounding, 1 otherwise. The same source runs on the host and on the emulated Cortex-M4F.
#include <cstddef>
#include <cstring>

#include "srpctl/firmware/controller.hpp"
#include "srpctl/gains/paper.hpp"
#include "srpctl/platform/console.hpp"
#include "srpctl/version.hpp"

// The package find_package(srpctl 0.2) accepted (SameMajorVersion).
static_assert(SRPCTL_VERSION_MAJOR == 0 && SRPCTL_VERSION_MINOR >= 2, "srpctl/version.hpp: not the package's");

extern "C" const char* consumer_srpctl_version(void);  // version.c, compiled as C99

namespace {

namespace gains = srpctl::gains::paper;
using srpctl::fw::Vec;

constexpr std::size_t NX = gains::kPlantStates;
constexpr std::size_t ND = gains::kDisturbanceStates;
constexpr std::size_t NU = gains::kInputs;
constexpr std::size_t NY = gains::kOutputs;
constexpr std::size_t N = NX + ND;
constexpr int kSteps = 2000;  // 200 s at the paper's 0.1 s: closed-loop poles at |s| >= 0.45 1/s

double squared_norm(const Vec<double, NY>& y) {
  double s = 0.0;
  for (const double v : y) s += v * v;
  return s;
}

// "MAJOR.MINOR.PATCH" of the macros, as SRPCTL_VERSION_STRING must read.
bool version_string_matches_macros(const char* text) {
  char expected[32] = {};
  std::size_t n = 0;
  for (const int part : {SRPCTL_VERSION_MAJOR, SRPCTL_VERSION_MINOR, SRPCTL_VERSION_PATCH}) {
    if (n > 0) expected[n++] = '.';
    char digits[12] = {};
    std::size_t d = 0;
    for (int v = part; d == 0 || v > 0; v /= 10) digits[d++] = static_cast<char>('0' + v % 10);
    while (d > 0) expected[n++] = digits[--d];
  }
  return std::strcmp(text, expected) == 0;
}

}  // namespace

int main() {
  if (!version_string_matches_macros(consumer_srpctl_version())) {
    srpctl::platform::console_print("consumer: SRPCTL_VERSION_STRING disagrees with the version macros\n");
    return 1;
  }
  auto controller = srpctl::fw::make_controller(gains::kDouble);
  // z = [x; d], z+ = z + (Phi - I) z + Gamma u on the plant states, d constant, y = C_x x (tables' -C_x).
  Vec<double, N> z{};
  Vec<double, NY> ones{};
  for (double& v : ones) v = 1.0;
  z = srpctl::fw::mul<double>(gains::kDouble.init, ones);
  for (std::size_t i = NX; i < N; ++i) z[i] = 1e-6;
  const auto measure = [&z] {
    Vec<double, NX> x{};
    for (std::size_t i = 0; i < NX; ++i) x[i] = z[i];
    Vec<double, NY> y = srpctl::fw::mul<double>(gains::kDouble.minus_c, x);
    for (double& v : y) v = -v;
    return y;
  };
  const double initial = squared_norm(measure());
  for (int k = 0; k < kSteps; ++k) {
    Vec<double, NU> u{};
    (void)controller.step_si(measure(), true, u);
    const Vec<double, NX> dx =
        srpctl::fw::mul_add<double>(srpctl::fw::mul<double>(gains::kDouble.phi_minus_i, z), gains::kDouble.gamma, u);
    for (std::size_t i = 0; i < NX; ++i) z[i] = z[i] + dx[i];
  }
  const double final_error = squared_norm(measure());
  const srpctl::fw::StepCounters& c = controller.counters();
  const bool ok = initial > 0.0 && final_error < 1e-18 * initial && c.steps == static_cast<unsigned>(kSteps) &&
                  c.measurements_used == static_cast<unsigned>(kSteps);
  srpctl::platform::console_print(ok ? "consumer: srpctl " SRPCTL_VERSION_STRING ", paper mission loop settled\n"
                                     : "consumer: the loop did not settle\n");
  return ok ? 0 : 1;
}
