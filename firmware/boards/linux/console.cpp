// Board linux (host, AArch64, RISC-V under qemu-user): the console is stdout through write(2).
#include "srpctl/platform/console.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace srpctl::platform {

void console_write(const char* text, std::size_t length) noexcept {
  while (length > 0) {
    const ssize_t n = ::write(1, text, length);
    if (n <= 0) return;
    text += n;
    length -= static_cast<std::size_t>(n);
  }
}

namespace {
int g_input = 0;  // stdin unless a file was named
const char* g_argument = nullptr;
}  // namespace

bool input_open(int argc, char** argv) noexcept {
  if (argc < 2) return true;
  if (argc >= 3) g_argument = argv[2];
  g_input = ::open(argv[1], O_RDONLY);
  return g_input >= 0;
}

const char* input_argument() noexcept { return g_argument; }

long input_read(char* buffer, std::size_t capacity) noexcept {
  for (;;) {
    const ssize_t n = ::read(g_input, buffer, capacity);
    if (n >= 0) return static_cast<long>(n);
    if (errno != EINTR) return -1;
  }
}

}  // namespace srpctl::platform
