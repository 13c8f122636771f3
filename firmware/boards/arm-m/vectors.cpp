// Reset and exception entry of the Arm M-profile boards (ARMv7-M: mps2, stm32f405), shared: the vector table,
// .data/.bss initialisation, FPU enable, static constructors and main. How a run ends is the runtime's
// (runtime.hpp): a test image ends the emulator through semihosting (test_runtime.cpp), a flight image never
// ends (flight_runtime.cpp).
#include <cstdint>

#include "runtime.hpp"

extern "C" {
// Linker-script symbols (sections.ld).
extern std::uint32_t __data_load__[];
extern std::uint32_t __data_start__[];
extern std::uint32_t __data_end__[];
extern std::uint32_t __bss_start__[];
extern std::uint32_t __bss_end__[];
extern std::uint32_t __stack_top__[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

// The program's main, under the name sections.ld gives it: C++ forbids a program to call main itself.
int srpctl_program_main();
[[noreturn]] void srpctl_reset_handler() noexcept;
}

namespace {

using Handler = void (*)();

// Exception numbers 0..15 of ARMv7-M: initial SP, reset, NMI, HardFault, MemManage, BusFault,
// UsageFault, 4 reserved, SVCall, DebugMonitor, reserved, PendSV, SysTick. No interrupts are used: the
// boards poll their UART and the SysTick's COUNTFLAG, so an exception here is a fault.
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
    reinterpret_cast<Handler>(srpctl_fault_handler),  // PendSV
    reinterpret_cast<Handler>(srpctl_fault_handler),  // SysTick (its interrupt is never enabled)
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
  for (std::uint32_t *src = __data_load__, *dst = __data_start__; dst < __data_end__;) *dst++ = *src++;
  for (std::uint32_t* dst = __bss_start__; dst < __bss_end__;) *dst++ = 0u;
  for (Handler* ctor = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  srpctl_run_ended(srpctl_program_main());
}
