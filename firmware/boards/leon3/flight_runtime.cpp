// The runtime of LEON3 flight images (the HIL peer): the processor never stops and never ends the emulation
// (no `ta`; test_runtime.cpp has the one):
//   main returns  -> power-down mode (%asr19, GRLIB LEON3 manual "Power-down") for ever: the program has nothing
//                    left to do, the host ends the run;
//   abort(), _exit() or any fault -> the reset entry with traps disabled: the program starts again, .data from
//                    its load image (startup.cpp), as a watchdog would restart it.
// The console drops its text (../flight_console.cpp): the APBUART is the link.
#include <cstdint>

#include "runtime.hpp"

extern "C" [[noreturn]] void srpctl_run_ended(int) noexcept {
  for (;;) asm volatile("wr %%g0, %%asr19" ::: "memory");
}

extern "C" [[noreturn]] void srpctl_leon3_fault(std::uint32_t) noexcept { srpctl_leon3_reset(); }

extern "C" [[noreturn]] void abort() noexcept {
  asm volatile("rd %%psr, %%g1\n\tandn %%g1, 0x20, %%g1\n\twr %%g1, %%psr\n\tnop\n\tnop\n\tnop" ::: "g1", "memory");
  srpctl_leon3_reset();
}

extern "C" [[noreturn]] void _exit(int) noexcept { abort(); }
