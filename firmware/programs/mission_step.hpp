// The step the mission-generic programs (replay.cpp, hil.cpp) fly for one measurement: the mission's flight loop.
// A mission with a guidance arc (the generated header's kHasGuidance) is given the raw measurement and subtracts its
// own reference at sample k onboard (fw::guided_step, srpctl/firmware/guidance.hpp); one without (an explicit plant)
// is given the deviation itself (ObserverController::step_si).
#pragma once

#include <cstdint>

#include "srpctl/firmware/guidance.hpp"
#include "srpctl/mission.hpp"

namespace srpctl::mission_step {

template <typename Controller, typename Measured, typename Command>
[[nodiscard]] srpctl::fw::StepStatus step_measured(Controller& controller, std::uint32_t k, const Measured& y,
                                                   bool valid, Command& u) {
  if constexpr (srpctl::mission::kHasGuidance) {
    return srpctl::fw::guided_step(controller, srpctl::mission::kGuidance, k, y, valid, u);
  } else {
    (void)k;
    return controller.step_si(y, valid, u);
  }
}

}  // namespace srpctl::mission_step
