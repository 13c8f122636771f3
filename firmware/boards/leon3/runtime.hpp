// How a run on the LEON3 ends, defined by the image's runtime: test_runtime.cpp (test images: the status goes to
// leon3_run.py over the console, then the emulation ends) or flight_runtime.cpp (flight images: the processor
// never stops). start.cpp's trap entries and startup.cpp call these.
#pragma once

#include <cstdint>

extern "C" {
/// main returned `status`.
[[noreturn]] void srpctl_run_ended(int status) noexcept;
/// Any trap but reset and the window traps (start.cpp), with traps disabled; `tbr` holds the trap type.
[[noreturn]] void srpctl_leon3_fault(std::uint32_t tbr) noexcept;
/// Jumps to the reset entry with traps disabled: the program starts again (start.cpp).
[[noreturn]] void srpctl_leon3_reset() noexcept;
[[noreturn]] void abort() noexcept;
[[noreturn]] void _exit(int status) noexcept;
}
