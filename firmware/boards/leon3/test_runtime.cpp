// The runtime of LEON3 test images (digests, replay, PIL): the console and the program's input on the APBUART,
// and every way out of the program ends the emulation with a status, as the Arm boards' test images do through
// semihosting, which QEMU's LEON3 lacks:
//   main returns n -> n;  abort() -> 134;  any other trap (processor fault) -> 135.
// The status goes out on the console as EOT (0x04), its decimal digits and a newline, which the runner
// (leon3_run.py, the preset's emulator) turns into its exit status; a run ending without that line fails there.
// Then `ta 0` with traps disabled: a trap with ET = 0 puts a V8 processor into error mode, and QEMU's LEON3
// (CPU_FEATURE_TA0_SHUTDOWN, target/sparc/int32_helper.c) shuts the machine down on exactly that trap, with exit
// status 0 (measured). Flight images link flight_runtime.cpp instead, which has no such instruction.
//
// The input (console.hpp): there are no host files, so the runner has QEMU load it into RAM before the image
// starts (-device loader at srpctl_leon3_input, leon3.ld), as
//   "LENGTH\n" (decimal; -1: the file cannot be read), "ARGUMENT\n" (the word after the path in -append
//   "PATH ARG", possibly empty), then LENGTH bytes of the file;
// no input at all (zero bytes there: QEMU's RAM starts zeroed) reads as no file. The end of the input is the end
// of LENGTH, not a character that a trace might hold. (Through the APBUART, as before, a trace came in at about
// 1 KB/s: 22 s for the 22.9 KB fault trace.)
#include <cstddef>
#include <cstdint>

#include "apbuart.hpp"
#include "runtime.hpp"
#include "srpctl/platform/console.hpp"

// The input region (leon3.ld).
extern "C" const char srpctl_leon3_input[];
extern "C" const char srpctl_leon3_input_end[];

namespace {

namespace leon3 = srpctl::platform::leon3;

constexpr int kAbortStatus = 134;
constexpr int kFaultStatus = 135;
constexpr std::uint8_t kEndOfRun = 0x04;  // EOT: the status line's mark

[[noreturn]] void end_run(int status) noexcept {
  leon3::uart_enable();
  leon3::uart_put(kEndOfRun);
  auto value = static_cast<std::uint32_t>(status) & 0xFFu;  // an exit status is 8 bits, as on POSIX
  char digits[3];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10u);
    value /= 10u;
  } while (value != 0u);
  while (n > 0) leon3::uart_put(static_cast<std::uint8_t>(digits[--n]));
  leon3::uart_put('\n');
  asm volatile(
      "rd %%psr, %%g1\n\t"
      "andn %%g1, 0x20, %%g1\n\t"  // PSR.ET = 0
      "wr %%g1, %%psr\n\t"
      "nop\n\tnop\n\tnop\n\t"
      "ta 0" ::
          : "g1", "memory");
  for (;;) {
  }
}

std::uint32_t g_remaining = 0;
char g_argument[64];
const volatile char* g_input = nullptr;  // the next byte of the input region (volatile: QEMU wrote it, not C++)
const volatile char* g_input_end = nullptr;

// The next byte of the input region; NUL past its end.
char next_input() noexcept { return g_input < g_input_end ? *g_input++ : '\0'; }

// One header line, up to '\n' (or a NUL: no input), into `line` (NUL-terminated, truncated to its capacity).
void read_line(char* line, std::size_t capacity) noexcept {
  std::size_t n = 0;
  for (char c = next_input(); c != '\n' && c != '\0'; c = next_input())
    if (n + 1 < capacity) line[n++] = c;
  line[n] = '\0';
}

}  // namespace

extern "C" [[noreturn]] void srpctl_run_ended(int status) noexcept { end_run(status); }

// The trap type is bits 4..11 of the trap base register (V8 manual, table 7-1: 0x02 illegal instruction,
// 0x07 misaligned address, 0x08 FP exception, 0x09 data access exception, ...).
extern "C" [[noreturn]] void srpctl_leon3_fault(std::uint32_t tbr) noexcept {
  static const char kHex[] = "0123456789abcdef";
  const std::uint32_t tt = (tbr >> 4) & 0xFFu;
  const char type[3] = {kHex[tt >> 4], kHex[tt & 0xFu], '\0'};
  srpctl::platform::console_print("srpctl: processor fault (trap type 0x");
  srpctl::platform::console_print(type);
  srpctl::platform::console_print(")\n");
  end_run(kFaultStatus);
}

extern "C" [[noreturn]] void abort() noexcept {
  srpctl::platform::console_print("srpctl: abort\n");
  end_run(kAbortStatus);
}

extern "C" [[noreturn]] void _exit(int status) noexcept { end_run(status); }

namespace srpctl::platform {

void console_write(const char* text, std::size_t length) noexcept {
  for (std::size_t i = 0; i < length; ++i) leon3::uart_put(static_cast<std::uint8_t>(text[i]));
}

const char* input_argument() noexcept { return g_argument[0] != '\0' ? g_argument : nullptr; }

bool input_open(int, char**) noexcept {
  g_input = srpctl_leon3_input;
  g_input_end = srpctl_leon3_input_end;
  char length[16];
  read_line(length, sizeof length);
  read_line(g_argument, sizeof g_argument);
  if (length[0] < '0' || length[0] > '9') return false;  // "-1" or garbage: no input
  std::uint32_t value = 0;
  for (const char* p = length; *p >= '0' && *p <= '9'; ++p) value = value * 10u + static_cast<std::uint32_t>(*p - '0');
  if (value > static_cast<std::uint32_t>(g_input_end - g_input)) return false;  // longer than the region
  g_remaining = value;
  return true;
}

long input_read(char* buffer, std::size_t capacity) noexcept {
  std::size_t n = 0;
  while (n < capacity && g_remaining > 0) {
    buffer[n++] = next_input();
    --g_remaining;
  }
  return static_cast<long>(n);
}

}  // namespace srpctl::platform
