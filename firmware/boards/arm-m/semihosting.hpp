// Arm semihosting (Arm IHI 0096 "Semihosting for AArch32 and AArch64"), as QEMU's
// -semihosting-config enable=on,target=native implements it on M-profile cores.
#pragma once

#include <cstdint>

namespace srpctl::platform::semihosting {

enum class Op : std::uint32_t {
  kOpen = 0x01,          // open a host file: {name, mode, name length} -> handle or -1
  kWrite0 = 0x04,        // write a NUL-terminated string to the debug console
  kRead = 0x06,          // read from a handle: {handle, buffer, length} -> bytes NOT read
  kGetCmdline = 0x15,    // the command line: {buffer, length} -> 0, length updated
  kExitExtended = 0x20,  // end the run with an exit status (QEMU's own exit status)
};

/// The semihosting trap: BKPT 0xAB with the operation in r0 and its argument block in r1.
inline std::uint32_t call(Op op, const void* argument) noexcept {
  register std::uint32_t r0 asm("r0") = static_cast<std::uint32_t>(op);
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

/// Ends the emulated run; `status` becomes the emulator's exit status.
[[noreturn]] inline void exit(int status) noexcept {
  constexpr std::uint32_t kAdpStoppedApplicationExit = 0x20026;
  const std::uint32_t block[2] = {kAdpStoppedApplicationExit, static_cast<std::uint32_t>(status)};
  call(Op::kExitExtended, block);
  for (;;) {
  }
}

}  // namespace srpctl::platform::semihosting
