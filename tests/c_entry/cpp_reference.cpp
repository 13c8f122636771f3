// The C++ side of the C entry test: the step of the mission's generated C++ header (its Lanes), fed the
// sequence of measurements.h, printing what c_program.c prints from the C entry point. Built per mission
// through "srpctl/mission.hpp" (srpctl_add_mission). The two outputs must be identical (CMakeLists.txt).
#include <cstddef>
#include <cstdint>

#include "measurements.h"
#include "srpctl/firmware/lanes.hpp"
#include "srpctl/mission.hpp"
#include "srpctl/platform/console.hpp"

namespace {

namespace gains = srpctl::mission;
namespace platform = srpctl::platform;
using srpctl::fw::Vec;
constexpr std::size_t NY = gains::kOutputs, NU = gains::kInputs, NZ = gains::kPlantStates + gains::kDisturbanceStates;
constexpr std::uint32_t kSteps = 240;

// The lane's estimate unit (SI per stored unit), by arithmetic.
const Vec<double, NZ>& estimate_unit(srpctl::fw::Arithmetic a) {
  return gains::kEstimateUnits[static_cast<unsigned>(a)];
}

template <typename Controller>
void run_lane(srpctl::fw::Arithmetic a, Controller& controller, double amplitude) {
  srpctl_test_sequence sequence = {0x5EEDull};
  const char* lane = srpctl::fw::name(a);
  for (std::uint32_t k = 0; k < kSteps; ++k) {
    double y_raw[NY];
    const int valid = srpctl_test_measure(&sequence, k, amplitude, y_raw, NY);
    Vec<double, NY> y{};
    for (std::size_t i = 0; i < NY; ++i) y[i] = y_raw[i];
    Vec<double, NU> u{};
    const std::uint32_t status = srpctl::fw::status_word(controller.step_si(y, valid != 0, u));
    platform::console_print(lane);
    platform::console_print(" ");
    platform::console_print_u64(k);
    platform::console_print(" ");
    platform::console_print_hex64(status);
    for (const double c : u) {
      platform::console_print(" ");
      platform::console_print_hex64(srpctl_test_bits(c));
    }
    const auto& z = controller.estimate();
    for (std::size_t i = 0; i < NZ; ++i) {
      platform::console_print(" ");
      platform::console_print_hex64(srpctl_test_bits(srpctl::fw::to_double(z[i]) * estimate_unit(a)[i]));
    }
    platform::console_print("\n");
    if (k == kSteps / 2) controller.reset();
  }
  const srpctl::fw::StepCounters& c = controller.counters();

  platform::console_print("n ");
  platform::console_print(lane);
  srpctl::fw::for_each_counter(c, [](std::uint32_t v) {
    platform::console_print(" ");
    platform::console_print_u64(v);
  });
  platform::console_print("\n");
}

}  // namespace

int main() {
  platform::console_print("mission ");
  platform::console_print(gains::kMissionName);
  platform::console_print(" tables ");
  platform::console_print(gains::kTablesSha256);
  platform::console_print("\n");
  gains::Lanes::Controllers controllers = gains::Lanes::make();
  gains::Lanes::for_each(
      controllers, [](srpctl::fw::Arithmetic a, auto& controller) { run_lane(a, controller, SRPCTL_TEST_AMPLITUDE); });
  return 0;
}
