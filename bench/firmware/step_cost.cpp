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

// The step as one function of its own, so that its code size is a symbol of the image (and -O3
// cannot spread it over the loop).
template <typename Controller, typename Y, typename U>
__attribute__((noinline)) srpctl::fw::StepStatus step_once(Controller& controller, const Y& y, U& u) {
  return controller.step(y, true, u);
}

// The compiler must not see the table's values (it would fold this mission's zeros and ones into
// the code): the step reads them from flash, as a step built for any table does.
template <typename Table>
const Table& in_flash(const Table& table) {
  const Table* p = &table;
  asm volatile("" : "+r"(p));
  return *p;
}

// The controller in RAM as a flight program keeps it (a global: its symbol's size is its RAM).
auto g_controller = srpctl::fw::make_controller(in_flash(paper::SRPCTL_TABLE));

template <typename Controller>
void run(Controller& controller) {
  using Measurement = typename Controller::Measurement;
  srpctl::fw::Vec<typename Controller::Command, paper::kInputs> u{};
  for (int k = 0; k < g_steps; ++k) {
    srpctl::fw::Vec<Measurement, paper::kOutputs> y{};
    if constexpr (srpctl::fw::is_q_v<Measurement>) {
      y[0] = Measurement::from_raw(g_y0 + k);
      y[1] = Measurement::from_raw(g_y1);
    } else {
      y[0] = static_cast<Measurement>(g_y0 + k) * Measurement(1e-3);
      y[1] = static_cast<Measurement>(g_y1) * Measurement(1e-3);
    }
    const srpctl::fw::StepStatus status = step_once(controller, y, u);
    g_sink = g_sink + status.saturated;
  }
}

}  // namespace

int main() {
  run(g_controller);
  return 0;
}
