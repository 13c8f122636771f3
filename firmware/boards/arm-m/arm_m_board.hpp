// What the shared Arm M-profile code (sample_timer.cpp) needs from the board it runs on.
#pragma once

#include <cstdint>

namespace srpctl::platform::arm_m {

/// The core clock board_init() set up [Hz] (the SysTick counts it).
std::uint32_t core_hz() noexcept;

}  // namespace srpctl::platform::arm_m
