// The runtime of flight images on the Arm M-profile boards (the HIL peer): no debugger, no semihosting call
// anywhere (a BKPT without a debugger attached is itself a HardFault on silicon). The processor never stops:
//   main returns  -> it sleeps (WFI) for ever: the program has nothing left to do, the host ends the run;
//   abort(), _exit() or any fault -> a system reset (AIRCR.SYSRESETREQ, Arm DDI0403E B3.2.6): the program
//                    starts again from the reset vector, as a watchdog would restart it.
// The text console drops its text (../flight_console.cpp).
#include <cstdint>

#include "runtime.hpp"

namespace {

[[noreturn]] void system_reset() noexcept {
  // AIRCR (0xE000ED0C): VECTKEY 0x05FA in bits 31:16 or the write is ignored; SYSRESETREQ is bit 2.
  volatile auto* const aircr = reinterpret_cast<volatile std::uint32_t*>(0xE000ED0Cu);
  asm volatile("dsb" ::: "memory");
  *aircr = (0x05FAu << 16) | (*aircr & (0x7u << 8)) | (1u << 2);  // keeps PRIGROUP
  asm volatile("dsb" ::: "memory");
  for (;;) {
  }
}

}  // namespace

extern "C" [[noreturn]] void srpctl_run_ended(int) noexcept {
  for (;;) asm volatile("wfi");
}

extern "C" [[noreturn]] void srpctl_fault_handler() noexcept { system_reset(); }

extern "C" [[noreturn]] void abort() noexcept { system_reset(); }

extern "C" [[noreturn]] void _exit(int) noexcept { system_reset(); }
