// The runtime of test images on the Arm M-profile boards (digests, replay, PIL): every way out of the program
// ends the emulator with a status through semihosting (QEMU -semihosting-config enable=on,target=native):
//   main returns n -> n;  abort() -> 134;  any fault -> 135.
// Flight images link flight_runtime.cpp instead and never execute a semihosting call.
#include "runtime.hpp"
#include "semihosting.hpp"
#include "srpctl/platform/console.hpp"

namespace {
constexpr int kAbortStatus = 134;
constexpr int kFaultStatus = 135;
}  // namespace

extern "C" [[noreturn]] void srpctl_run_ended(int status) noexcept { srpctl::platform::semihosting::exit(status); }

extern "C" [[noreturn]] void srpctl_fault_handler() noexcept {
  srpctl::platform::console_print("srpctl: processor fault\n");
  srpctl::platform::semihosting::exit(kFaultStatus);
}

extern "C" [[noreturn]] void abort() noexcept {
  srpctl::platform::console_print("srpctl: abort\n");
  srpctl::platform::semihosting::exit(kAbortStatus);
}

extern "C" [[noreturn]] void _exit(int status) noexcept { srpctl::platform::semihosting::exit(status); }
