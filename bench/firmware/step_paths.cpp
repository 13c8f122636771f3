// Cost of the firmware step on each of its paths, for the worst case a flight budget needs: SRPCTL_STEPS steps
// of one mission's tables (SRPCTL_GAINS_HEADER, namespace SRPCTL_MISSION, table SRPCTL_TABLE) in one arithmetic,
// every step driven down the path SRPCTL_PATH:
//   nominal   a valid measurement near the estimate: corrected, no limit hit;
//   rejected  the measurement flagged invalid: prediction only, the rejection counted;
//   gate      a measurement 1.5 innovation gates away: the innovation formed, then rejected (the mission's gate);
//   limits    a measurement 0.8 gates away: corrected, every command axis saturated and the norm limited.
// Built for 0 and for 100 steps (count-step-paths.sh: the difference of the two runs' exact QEMU counts divided by
// 100). Every counted step starts from the same state, a copy of the controller settled on the path (a loop held
// at its limits for long enough lets its disturbance estimate take the offset, and the limits go), so that each is
// the same step; the copies are made in both images, 100 in each, and cancel. The path is checked on every counted
// step: a step that took another path ends the run with status 3, so a count is never of a path the tables do not
// reach.
#include SRPCTL_GAINS_HEADER

#include <new>

#include "srpctl/firmware/controller.hpp"

namespace {

namespace mission = srpctl::gains::SRPCTL_MISSION;
namespace fw = srpctl::fw;

#define SRPCTL_PATH_nominal 0
#define SRPCTL_PATH_rejected 1
#define SRPCTL_PATH_gate 2
#define SRPCTL_PATH_limits 3
#define SRPCTL_PATH_ID(p) SRPCTL_PATH_ID_(p)
#define SRPCTL_PATH_ID_(p) SRPCTL_PATH_##p
constexpr int kPath = SRPCTL_PATH_ID(SRPCTL_PATH);
constexpr int kWarmUpSteps = 5;  // before the copies: the estimate settles onto the path
constexpr int kMostSteps = 100;

volatile int g_steps = SRPCTL_STEPS;
volatile std::uint32_t g_sink;

template <typename Table>
const Table& in_flash(const Table& table) {
  const Table* p = &table;
  asm volatile("" : "+r"(p));
  return *p;
}

// The step as one function of its own, so that its code is a symbol of the image (and -O3 cannot spread it over
// the loop).
template <typename Controller, typename Y, typename U>
__attribute__((noinline)) fw::StepStatus step_once(Controller& controller, const Y& y, bool valid, U& u) {
  return controller.step(y, valid, u);
}

auto g_controller = fw::make_controller(in_flash(mission::SRPCTL_TABLE));
using Controller = decltype(g_controller);
alignas(Controller) unsigned char g_copies[kMostSteps][sizeof(Controller)];

bool took_path(const fw::StepStatus& s, fw::SaturationMask all_axes) {
  switch (kPath) {
    case SRPCTL_PATH_nominal:
      return s.rejection == fw::Rejection::kNone && s.measurement_used && s.saturated == 0 && !s.norm_limited;
    case SRPCTL_PATH_rejected:
      return s.rejection == fw::Rejection::kFlaggedInvalid;
    case SRPCTL_PATH_gate:
      return s.rejection == fw::Rejection::kInnovationGate;
    default:
      return s.rejection == fw::Rejection::kNone && s.saturated == all_axes && s.norm_limited;
  }
}

// Inlined into main: the loop around the step is main's, and outside "in step" (step_footprint.py).
__attribute__((always_inline)) inline int run(Controller& controller) {
  using Measurement = typename Controller::Measurement;
  constexpr std::size_t kNY = mission::kOutputs, kNU = mission::kInputs;
  const auto& table = mission::SRPCTL_TABLE;
  fw::Vec<typename Controller::Command, kNU> u{};
  // The path's measurement in stored units, formed once, outside the counted step.
  fw::Vec<Measurement, kNY> y_path{};
  for (std::size_t i = 0; i < kNY; ++i) {
    const double gate = fw::to_double(table.innovation_gate[i]);  // stored units
    double v = 0.5 * table.measurement_scale[i];                  // 0.5 m
    if (kPath == SRPCTL_PATH_gate) v = 1.5 * gate;
    if (kPath == SRPCTL_PATH_limits) v = (i % 2 == 0 ? 0.8 : -0.8) * gate;
    y_path[i] = fw::from_double<Measurement>(v);
  }
  const bool valid = kPath != SRPCTL_PATH_rejected;
  const fw::Vec<Measurement, kNY> zero{};
  (void)step_once(controller, zero, true, u);  // the estimate's initialisation
  for (int k = 0; k < kWarmUpSteps; ++k) (void)step_once(controller, y_path, valid, u);
  Controller* copies[kMostSteps];
  for (int k = 0; k < kMostSteps; ++k) copies[k] = new (g_copies[k]) Controller(controller);
  constexpr auto kAllAxes = static_cast<fw::SaturationMask>((1u << kNU) - 1u);
  int off_path = 0;
  for (int k = 0; k < g_steps && k < kMostSteps; ++k) {
    const fw::StepStatus status = step_once(*copies[k], y_path, valid, u);
    if (!took_path(status, kAllAxes)) ++off_path;
    g_sink = g_sink + status.saturated;
  }
  return off_path == 0 ? 0 : 3;
}

}  // namespace

int main() { return run(g_controller); }
