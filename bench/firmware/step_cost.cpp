// Cost of the firmware step on a bare-metal target: SRPCTL_STEPS steps of the paper mission's
// generated tables in one arithmetic (SRPCTL_TABLE). Built for 0 and for 100 steps; the difference of
// the two runs' executed-instruction counts (count-instructions.sh, QEMU single-step trace) divided by
// 100 is the exact number of instructions per step, start-up and measurement synthesis included in
// neither. The measurement changes every step so the step cannot be folded away.
#include <srpctl/gains/paper.hpp>

#include "srpctl/firmware/controller.hpp"

namespace {

namespace paper = srpctl::gains::paper;

volatile int g_steps = SRPCTL_STEPS;
volatile std::int32_t g_y0 = 1000;
volatile std::int32_t g_y1 = -2000;
volatile std::uint32_t g_sink;

template <typename Table>
void run(const Table& table) {
  auto controller = srpctl::fw::make_controller(table);
  using Measurement = typename decltype(controller)::Measurement;
  srpctl::fw::Vec<typename decltype(controller)::Command, paper::kInputs> u{};
  for (int k = 0; k < g_steps; ++k) {
    srpctl::fw::Vec<Measurement, paper::kOutputs> y{};
    if constexpr (srpctl::fw::is_q_v<Measurement>) {
      y[0] = Measurement::from_raw(g_y0 + k);
      y[1] = Measurement::from_raw(g_y1);
    } else {
      y[0] = static_cast<Measurement>(g_y0 + k) * Measurement(1e-3);
      y[1] = static_cast<Measurement>(g_y1) * Measurement(1e-3);
    }
    const srpctl::fw::StepStatus status = controller.step(y, true, u);
    g_sink = g_sink + status.saturated;
  }
}

}  // namespace

int main() {
  run(paper::SRPCTL_TABLE);
  return 0;
}
