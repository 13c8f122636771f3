// The C++ flight loop of the example: every arithmetic the mission emits (its generated Lanes) closes the
// loop around the design's own discrete model (z+ = z + (Phi - I) z + Gamma u, from the double tables),
// started 1 m off station per axis with a constant disturbance, as a flight software team's own harness
// would before SIL/PIL/HIL. Exit 0 when every lane brings the position error below 1e-3 of where it started,
// measured every step; 1 otherwise. The same source runs on the host and on the Cortex-M4F.
#include <cstddef>

#include "srpctl/firmware/controller.hpp"
#include "srpctl/firmware/lanes.hpp"
#include "srpctl/gains/my_sat.hpp"
#include "srpctl/platform/console.hpp"
#include "srpctl/version.hpp"

namespace {

namespace gains = srpctl::gains::my_sat;
namespace platform = srpctl::platform;
using srpctl::fw::Vec;

constexpr std::size_t NX = gains::kPlantStates, ND = gains::kDisturbanceStates, NU = gains::kInputs,
                      NY = gains::kOutputs, N = NX + ND;
constexpr int kSteps = 900;  // 15 min at 1 s: the closed loop's slowest pole is |z| = 0.991

double squared_norm(const Vec<double, NY>& y) {
  double s = 0.0;
  for (const double v : y) s += v * v;
  return s;
}

template <typename Controller>
bool fly(srpctl::fw::Arithmetic a, Controller& controller) {
  Vec<double, N> z{};
  for (std::size_t i = 0; i < NX; ++i) z[i] = i < NY ? 1.0 : 0.0;  // 1 m off station per axis
  for (std::size_t i = NX; i < N; ++i) z[i] = 1e-6;                // [m/s^2]
  const auto measure = [&z] {
    Vec<double, NY> y{};
    for (std::size_t r = 0; r < NY; ++r)
      for (std::size_t c = 0; c < NX; ++c) y[r] = y[r] - gains::kDouble.minus_c[r][c] * z[c];
    return y;
  };
  const double initial = squared_norm(measure());
  for (int k = 0; k < kSteps; ++k) {
    Vec<double, NU> u{};
    (void)controller.step_si(measure(), true, u);  // the status word is the flight software's to log
    Vec<double, NX> dx{};
    for (std::size_t r = 0; r < NX; ++r) {
      for (std::size_t c = 0; c < N; ++c) dx[r] = dx[r] + gains::kDouble.phi_minus_i[r][c] * z[c];
      for (std::size_t j = 0; j < NU; ++j) dx[r] = dx[r] + gains::kDouble.gamma[r][j] * u[j];
    }
    for (std::size_t i = 0; i < NX; ++i) z[i] = z[i] + dx[i];
  }
  const double final_error = squared_norm(measure());
  const srpctl::fw::StepCounters& c = controller.counters();
  const bool ok = initial > 0.0 && final_error < 1e-6 * initial && c.steps == static_cast<unsigned>(kSteps) &&
                  c.measurements_used == static_cast<unsigned>(kSteps);
  platform::console_print("flight_cpp: ");
  platform::console_print(srpctl::fw::name(a));
  platform::console_print(ok ? ": on station after " : ": NOT on station after ");
  platform::console_print_u64(c.steps);
  platform::console_print(" steps\n");
  return ok;
}

}  // namespace

int main() {
  platform::console_print("flight_cpp: mission ");
  platform::console_print(gains::kMissionName);
  platform::console_print(", srpctl " SRPCTL_VERSION_STRING ", tables ");
  platform::console_print(gains::kTablesSha256);
  platform::console_print("\n");
  bool ok = true;
  gains::Lanes::Controllers controllers = gains::Lanes::make();
  gains::Lanes::for_each(controllers,
                         [&ok](srpctl::fw::Arithmetic a, auto& controller) { ok = fly(a, controller) && ok; });
  return ok ? 0 : 1;
}
