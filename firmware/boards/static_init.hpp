// What every bare-metal board's start-up does before main, shared (arm-m/vectors.cpp, leon3/startup.cpp):
// .data from its load image, .bss zeroed, the static constructors, by the symbols each board's linker script
// defines under these names. Not a board (no board.cmake).
#pragma once

#include <cstdint>

extern "C" {
// Linker-script symbols (arm-m/sections.ld, leon3/leon3.ld).
extern std::uint32_t __data_load__[];
extern std::uint32_t __data_start__[];
extern std::uint32_t __data_end__[];
extern std::uint32_t __bss_start__[];
extern std::uint32_t __bss_end__[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

// The program's main, under the name the linker script gives it: C++ forbids a program to call main itself.
int srpctl_program_main();
}

namespace srpctl::platform {

/// .data, .bss and the static constructors, in that order (a constructor may read both).
inline void static_init() noexcept {
  for (std::uint32_t *src = __data_load__, *dst = __data_start__; dst < __data_end__;) *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start__; dst < __bss_end__;) *dst++ = 0u;
  for (auto* ctor = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
}

}  // namespace srpctl::platform
