// LEON3 start-up, the C++ half (the assembly half, start.S, has set up the trap table, the windows, the
// stack and the FPU): .bss, static constructors, main, and the end of every run with a status, as on the
// Arm boards (firmware/platform/baremetal/startup.cpp):
//   main returns n -> n;  abort() -> 134;  any other trap (processor fault) -> 135.
// QEMU's LEON3 has no semihosting: the status goes out on the console as EOT (0x04), its decimal digits
// and a newline, which the runner (leon3_run.py) turns into its exit status; a run that ends without that
// line fails there. Then start.S's srpctl_leon3_shutdown ends the emulation.
// Also the C library functions the compiler and the platform call (memcpy, memset, memmove, memcmp, strlen): images link no libc,
// only libgcc (toolchains/leon3.cmake).
#include <cstddef>
#include <cstdint>

#include "apbuart.hpp"
#include "srpctl/platform/console.hpp"

extern "C" {
extern std::uint32_t __bss_start__[];
extern std::uint32_t __bss_end__[];
extern void (*__init_array_start[])();
extern void (*__init_array_end[])();

int srpctl_program_main();  // main, under the name leon3.ld gives it
[[noreturn]] void srpctl_leon3_shutdown() noexcept;
[[noreturn]] void srpctl_leon3_start() noexcept;
[[noreturn]] void srpctl_leon3_fault(std::uint32_t tbr) noexcept;
[[noreturn]] void abort() noexcept;
[[noreturn]] void _exit(int status) noexcept;
void* memcpy(void* dst, const void* src, std::size_t n) noexcept;
void* memmove(void* dst, const void* src, std::size_t n) noexcept;
void* memset(void* dst, int c, std::size_t n) noexcept;
int memcmp(const void* a, const void* b, std::size_t n) noexcept;
std::size_t strlen(const char* s) noexcept;
}

namespace srpctl::board::leon3 {
namespace {

constexpr int kAbortStatus = 134;
constexpr int kFaultStatus = 135;
constexpr std::uint8_t kEndOfRun = 0x04;  // EOT: the status line's mark (leon3_run.py)

std::uint32_t g_uart_errors = 0;

[[noreturn]] void end_run(int status) noexcept {
  uart_enable();
  uart_put(kEndOfRun);
  auto value = static_cast<std::uint32_t>(status) & 0xFFu;  // an exit status is 8 bits, as on POSIX
  char digits[3];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10u);
    value /= 10u;
  } while (value != 0u);
  while (n > 0) uart_put(static_cast<std::uint8_t>(digits[--n]));
  uart_put('\n');
  srpctl_leon3_shutdown();
}

}  // namespace

std::uint32_t uart_errors() noexcept { return g_uart_errors; }

std::uint32_t uart_status() noexcept {
  const std::uint32_t status = uart_reg(0x4);
  if ((status & kErrors) != 0) {
    ++g_uart_errors;
    uart_reg(0x4) = 0u;
  }
  return status;
}

}  // namespace srpctl::board::leon3

extern "C" [[noreturn]] void srpctl_leon3_start() noexcept {
  srpctl::board::leon3::uart_enable();
  for (std::uint32_t* dst = __bss_start__; dst < __bss_end__;) *dst++ = 0u;
  for (auto* ctor = __init_array_start; ctor < __init_array_end; ++ctor) (*ctor)();
  srpctl::board::leon3::end_run(srpctl_program_main());
}

// tbr: the trap base register at the trap; its bits 4..11 are the trap type (V8 manual, table 7-1:
// 0x02 illegal instruction, 0x07 misaligned address, 0x08 FP exception, 0x09 data access ...).
extern "C" [[noreturn]] void srpctl_leon3_fault(std::uint32_t tbr) noexcept {
  static const char kHex[] = "0123456789abcdef";
  const std::uint32_t tt = (tbr >> 4) & 0xFFu;
  const char type[3] = {kHex[tt >> 4], kHex[tt & 0xFu], '\0'};
  srpctl::platform::console_print("srpctl: processor fault (trap type 0x");
  srpctl::platform::console_print(type);
  srpctl::platform::console_print(")\n");
  srpctl::board::leon3::end_run(srpctl::board::leon3::kFaultStatus);
}

extern "C" [[noreturn]] void abort() noexcept {
  srpctl::platform::console_print("srpctl: abort\n");
  srpctl::board::leon3::end_run(srpctl::board::leon3::kAbortStatus);
}

extern "C" [[noreturn]] void _exit(int status) noexcept { srpctl::board::leon3::end_run(status); }

// Byte loops: this file is compiled with -fno-tree-loop-distribute-patterns (toolchains/leon3.cmake's board
// sources), so that GCC does not turn them back into calls to themselves. Bytes only, so no access is
// misaligned.
extern "C" void* memcpy(void* dst, const void* src, std::size_t n) noexcept {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  for (std::size_t i = 0; i < n; ++i) d[i] = s[i];
  return dst;
}

extern "C" void* memmove(void* dst, const void* src, std::size_t n) noexcept {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  if (reinterpret_cast<std::uintptr_t>(d) < reinterpret_cast<std::uintptr_t>(s)) {
    for (std::size_t i = 0; i < n; ++i) d[i] = s[i];
  } else {
    for (std::size_t i = n; i > 0; --i) d[i - 1] = s[i - 1];
  }
  return dst;
}

extern "C" void* memset(void* dst, int c, std::size_t n) noexcept {
  auto* d = static_cast<unsigned char*>(dst);
  for (std::size_t i = 0; i < n; ++i) d[i] = static_cast<unsigned char>(c);
  return dst;
}

extern "C" int memcmp(const void* a, const void* b, std::size_t n) noexcept {
  const auto* x = static_cast<const unsigned char*>(a);
  const auto* y = static_cast<const unsigned char*>(b);
  for (std::size_t i = 0; i < n; ++i)
    if (x[i] != y[i]) return x[i] < y[i] ? -1 : 1;
  return 0;
}

extern "C" std::size_t strlen(const char* s) noexcept {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}
