// Reset and exception entry of the Arm M-profile boards (ARMv7-M: mps2, stm32f405), shared: the vector table,
// .data/.bss initialisation, FPU enable, static constructors and main. How a run ends is the runtime's
// (runtime.hpp): a test image ends the emulator through semihosting (test_runtime.cpp), a flight image never
// ends (flight_runtime.cpp).
#include <cstdint>

#include "../static_init.hpp"
#include "runtime.hpp"

extern "C" {
extern std::uint32_t __stack_top__[];  // sections.ld
[[noreturn]] void srpctl_reset_handler() noexcept;
void srpctl_systick_handler() noexcept;  // systick_clock.cpp: the tick clock's wraps
}

namespace {

using Handler = void (*)();

// Exception numbers 0..15 of ARMv7-M: initial SP, reset, NMI, HardFault, MemManage, BusFault,
// UsageFault, 4 reserved, SVCall, DebugMonitor, reserved, PendSV, SysTick. The one interrupt is SysTick's, the tick
// clock's wraps (systick_clock.cpp, enabled by board_init(): a program that never calls it, as bench/firmware's
// counted images, runs with no interrupt); the boards poll their UART, and any other exception here is a fault.
__attribute__((section(".vectors"), used)) const Handler kVectorTable[16] = {
    reinterpret_cast<Handler>(__stack_top__),
    reinterpret_cast<Handler>(srpctl_reset_handler),
    reinterpret_cast<Handler>(srpctl_fault_handler),  // NMI
    reinterpret_cast<Handler>(srpctl_fault_handler),  // HardFault
    reinterpret_cast<Handler>(srpctl_fault_handler),  // MemManage
    reinterpret_cast<Handler>(srpctl_fault_handler),  // BusFault
    reinterpret_cast<Handler>(srpctl_fault_handler),  // UsageFault
    nullptr,
    nullptr,
    nullptr,
    nullptr,
    reinterpret_cast<Handler>(srpctl_fault_handler),  // SVCall
    reinterpret_cast<Handler>(srpctl_fault_handler),  // DebugMonitor
    nullptr,
    reinterpret_cast<Handler>(srpctl_fault_handler),    // PendSV
    reinterpret_cast<Handler>(srpctl_systick_handler),  // SysTick
};

void enable_fpu() noexcept {
#if defined(__ARM_FP)
  // CPACR (0xE000ED88): full access to coprocessors 10 and 11, the FPU. Until this is set, the first
  // floating-point instruction faults.
  volatile auto* const cpacr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED88u);
  *cpacr = *cpacr | (0xFu << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
#endif
}

}  // namespace

extern "C" [[noreturn]] void srpctl_reset_handler() noexcept {
  enable_fpu();
  srpctl::platform::static_init();
  srpctl_run_ended(srpctl_program_main());
}
