// What the shared Arm M-profile code (systick_clock.cpp, vectors.cpp) needs from the board it runs on, and gives it.
#pragma once

#include <cstdint>

namespace srpctl::platform::arm_m {

/// The core clock board_init() set up [Hz] (the SysTick counts it). The board's.
std::uint32_t core_hz() noexcept;

/// Starts the SysTick tick clock (systick_clock.cpp); each Arm board's board_init() calls it first.
void clock_start() noexcept;

}  // namespace srpctl::platform::arm_m
