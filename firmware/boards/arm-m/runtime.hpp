// How a run on an Arm M-profile board ends, defined by the image's runtime: test_runtime.cpp (test images:
// semihosting carries the exit status to the emulator) or flight_runtime.cpp (flight images: no debugger, the
// processor never stops). vectors.cpp's reset handler and vector table call these.
#pragma once

extern "C" {
/// main returned `status`.
[[noreturn]] void srpctl_run_ended(int status) noexcept;
/// Any processor exception (HardFault, MemManage, BusFault, UsageFault, NMI, ...).
[[noreturn]] void srpctl_fault_handler() noexcept;
[[noreturn]] void abort() noexcept;
[[noreturn]] void _exit(int status) noexcept;
}
