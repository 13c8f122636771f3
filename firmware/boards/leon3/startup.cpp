// LEON3 start-up, the C++ half (start.cpp has set up the trap table, the windows, the stack and the FPU): .data
// from its load image, .bss, static constructors and main, whose status goes to the runtime (runtime.hpp).
// .data is copied although QEMU's -kernel loads it in place, so that a flight image restarting after a fault
// (flight_runtime.cpp) starts from the initial values, not from those the failed run left.
#include <cstdint>

#include "apbuart.hpp"
#include "runtime.hpp"

extern "C" {
// Linker-script symbols (leon3.ld).
extern std::uint32_t __data_load__[];
extern std::uint32_t __data_start__[];
extern std::uint32_t __data_end__[];
extern std::uint32_t __bss_start__[];
extern std::uint32_t __bss_end__[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

int srpctl_program_main();  // main, under the name leon3.ld gives it: C++ forbids a program to call main itself
[[noreturn]] void srpctl_leon3_start() noexcept;
}

extern "C" [[noreturn]] void srpctl_leon3_start() noexcept {
  for (std::uint32_t *src = __data_load__, *dst = __data_start__; dst < __data_end__;) *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start__; dst < __bss_end__;) *dst++ = 0u;
  srpctl::platform::leon3::uart_enable();
  for (auto* ctor = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  srpctl_run_ended(srpctl_program_main());
}
