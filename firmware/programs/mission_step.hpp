// The step the mission-generic programs (replay.cpp, hil.cpp) fly for one measurement: the mission's flight loop.
// A mission with a guidance arc (the generated header's kHasGuidance) is given the raw measurement and subtracts its
// own reference at sample k onboard, retargeting where the mission asks (fw::guided_step,
// srpctl/firmware/guidance.hpp); one without (an explicit plant) is given the deviation itself
// (ObserverController::step_si). The guidance's state between samples is kept per arithmetic (Guidance).
#pragma once

#include <cstdint>

#include "srpctl/firmware/guidance.hpp"
#include "srpctl/firmware/lanes.hpp"
#include "srpctl/mission.hpp"

namespace srpctl::mission_step {

/// The guidance's state of each arithmetic's lane; cleared with a fresh controller.
struct Guidance {
  srpctl::fw::GuidanceState lane[srpctl::fw::kArithmeticCount];
  // Lane by lane (assigning a whole value-initialised Guidance makes GCC 12 fail internally).
  void clear() {
    for (srpctl::fw::GuidanceState& l : lane) l = srpctl::fw::GuidanceState{};
  }
};

template <typename Controller, typename Measured, typename Command>
[[nodiscard]] srpctl::fw::StepStatus step_measured(Controller& controller, Guidance& guidance, std::uint32_t k,
                                                   const Measured& y, bool valid, Command& u) {
  if constexpr (srpctl::mission::kHasGuidance) {
    constexpr auto a = static_cast<unsigned>(srpctl::fw::arithmetic_of<typename Controller::GainsType::Fmt>());
    return srpctl::fw::guided_step(controller, srpctl::mission::kGuidance, guidance.lane[a],
                                   srpctl::mission::kEstimateUnits[a], k, y, valid, u);
  } else {
    (void)guidance;
    (void)k;
    return controller.step_si(y, valid, u);
  }
}

}  // namespace srpctl::mission_step
