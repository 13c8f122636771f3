// LEON3 start-up, the C++ half (start.cpp has set up the trap table, the windows, the stack and the FPU): the
// UART on, .data from its load image, .bss, static constructors (../static_init.hpp) and main, whose status goes
// to the runtime (runtime.hpp). .data is copied although QEMU's -kernel loads it in place, so that a flight image
// restarting after a fault (flight_runtime.cpp) starts from the initial values, not from those the failed run
// left.
#include "../static_init.hpp"
#include "apbuart.hpp"
#include "runtime.hpp"

extern "C" [[noreturn]] void srpctl_leon3_start() noexcept;

extern "C" [[noreturn]] void srpctl_leon3_start() noexcept {
  srpctl::platform::leon3::uart_enable();
  srpctl::platform::static_init();
  srpctl_run_ended(srpctl_program_main());
}
