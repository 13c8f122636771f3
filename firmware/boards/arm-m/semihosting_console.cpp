// Test images on the Arm M-profile boards: the console is semihosting SYS_WRITE0 in NUL-terminated chunks, the
// input a host file opened through semihosting (flight images: flight_runtime.cpp).
#include <cstdint>

#include "semihosting.hpp"
#include "srpctl/platform/console.hpp"

namespace srpctl::platform {

void console_write(const char* text, std::size_t length) noexcept {
  char chunk[65];
  while (length > 0) {
    const std::size_t n = length < sizeof chunk - 1 ? length : sizeof chunk - 1;
    for (std::size_t i = 0; i < n; ++i) chunk[i] = text[i];
    chunk[n] = '\0';
    semihosting::call(semihosting::Op::kWrite0, chunk);
    text += n;
    length -= n;
  }
}

namespace {
std::uint32_t g_input = 0;
char g_cmdline[256];
const char* g_argument = nullptr;
}  // namespace

const char* input_argument() noexcept { return g_argument; }

bool input_open(int, char**) noexcept {
  // The command line is "KERNEL [ARGS]" (QEMU: the -kernel file, then -append's text).
  std::uint32_t block[2] = {reinterpret_cast<std::uint32_t>(g_cmdline), sizeof g_cmdline - 1};
  const char* path = ":tt";  // the console, by the semihosting convention
  std::uint32_t path_length = 3;
  if (semihosting::call(semihosting::Op::kGetCmdline, block) == 0) {
    g_cmdline[block[1] < sizeof g_cmdline ? block[1] : sizeof g_cmdline - 1] = '\0';
    char* p = g_cmdline;
    while (*p != '\0' && *p != ' ') ++p;  // skip the kernel name
    while (*p == ' ') ++p;
    if (*p != '\0') {
      path = p;
      while (*p != '\0' && *p != ' ') ++p;
      path_length = static_cast<std::uint32_t>(p - path);
      if (*p == ' ') {  // "PATH ARG": the argument is the next word
        *p++ = '\0';
        while (*p == ' ') ++p;
        if (*p != '\0') {
          g_argument = p;
          while (*p != '\0' && *p != ' ') ++p;
          *p = '\0';
        }
      }
    }
  }
  const std::uint32_t open_block[3] = {reinterpret_cast<std::uint32_t>(path), 0u /* "r" */, path_length};
  const std::uint32_t handle = semihosting::call(semihosting::Op::kOpen, open_block);
  if (handle == 0xFFFFFFFFu) return false;
  g_input = handle;
  return true;
}

long input_read(char* buffer, std::size_t capacity) noexcept {
  const std::uint32_t block[3] = {g_input, reinterpret_cast<std::uint32_t>(buffer),
                                  static_cast<std::uint32_t>(capacity)};
  const std::uint32_t not_read = semihosting::call(semihosting::Op::kRead, block);
  if (not_read > capacity) return -1;
  return static_cast<long>(capacity - not_read);
}

}  // namespace srpctl::platform
