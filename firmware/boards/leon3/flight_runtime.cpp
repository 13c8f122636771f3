// The runtime of LEON3 flight images (the HIL peer): the processor never stops and never ends the emulation
// (no `ta`; test_runtime.cpp has the one):
//   main returns  -> power-down mode (%asr19, GRLIB LEON3 manual "Power-down") for ever: the program has nothing
//                    left to do, the host ends the run;
//   abort(), _exit() or any fault -> the reset entry with traps disabled: the program starts again, .data from
//                    its load image (startup.cpp), as a watchdog would restart it.
// The console drops its text: the APBUART is the link, and a flight image has no other channel.
#include <cstddef>
#include <cstdint>

#include "runtime.hpp"
#include "srpctl/platform/console.hpp"

extern "C" [[noreturn]] void srpctl_run_ended(int) noexcept {
  for (;;) asm volatile("wr %%g0, %%asr19" ::: "memory");
}

extern "C" [[noreturn]] void srpctl_leon3_fault(std::uint32_t) noexcept { srpctl_leon3_reset(); }

extern "C" [[noreturn]] void abort() noexcept {
  asm volatile("rd %%psr, %%g1\n\tandn %%g1, 0x20, %%g1\n\twr %%g1, %%psr\n\tnop\n\tnop\n\tnop" ::: "g1", "memory");
  srpctl_leon3_reset();
}

extern "C" [[noreturn]] void _exit(int) noexcept { abort(); }

namespace srpctl::platform {

void console_write(const char*, std::size_t) noexcept {}

bool input_open(int, char**) noexcept { return false; }

const char* input_argument() noexcept { return nullptr; }

long input_read(char*, std::size_t) noexcept { return -1; }

}  // namespace srpctl::platform
