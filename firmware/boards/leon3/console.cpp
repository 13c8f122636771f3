// LEON3 console and program input, both on the APBUART (apbuart.hpp), which leon3_run.py connects to the
// host. Without semihosting the input file is sent over the UART on request:
//   image -> host: ENQ (0x05) once the receiver is on;
//   host -> image: "LENGTH\n" (decimal; -1: the file cannot be opened), "ARGUMENT\n" (the word after the
//                  path in QEMU's -append "PATH ARG", possibly empty), then LENGTH bytes of the file.
// So the image reads its input with the same calls as on the Arm boards (console.hpp), and the end of the
// input is the end of LENGTH, not a character that a trace might hold.
#include <cstdint>

#include "apbuart.hpp"
#include "srpctl/platform/console.hpp"

namespace srpctl::platform {

namespace leon3 = srpctl::board::leon3;

void console_write(const char* text, std::size_t length) noexcept {
  for (std::size_t i = 0; i < length; ++i) leon3::uart_put(static_cast<std::uint8_t>(text[i]));
}

namespace {
constexpr std::uint8_t kInputRequest = 0x05;  // ENQ
std::uint32_t g_remaining = 0;
char g_argument[64];

// One header line, up to '\n', into `line` (NUL-terminated, truncated to its capacity).
void read_line(char* line, std::size_t capacity) noexcept {
  std::size_t n = 0;
  for (char c = static_cast<char>(leon3::uart_get()); c != '\n'; c = static_cast<char>(leon3::uart_get()))
    if (n + 1 < capacity) line[n++] = c;
  line[n] = '\0';
}
}  // namespace

const char* input_argument() noexcept { return g_argument[0] != '\0' ? g_argument : nullptr; }

bool input_open(int, char**) noexcept {
  leon3::uart_enable();
  leon3::uart_put(kInputRequest);
  char length[16];
  read_line(length, sizeof length);
  read_line(g_argument, sizeof g_argument);
  if (length[0] < '0' || length[0] > '9') return false;  // "-1" or garbage: no input
  std::uint32_t value = 0;
  for (const char* p = length; *p >= '0' && *p <= '9'; ++p) value = value * 10u + static_cast<std::uint32_t>(*p - '0');
  g_remaining = value;
  return true;
}

long input_read(char* buffer, std::size_t capacity) noexcept {
  std::size_t n = 0;
  while (n < capacity && g_remaining > 0) {
    buffer[n++] = static_cast<char>(leon3::uart_get());
    --g_remaining;
  }
  return static_cast<long>(n);
}

}  // namespace srpctl::platform
