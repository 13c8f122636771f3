// Linux targets (host, AArch64, RISC-V under qemu-user): stdout through write(2).
#include <unistd.h>

#include "srpctl/platform/console.hpp"

namespace srpctl::platform {

void console_write(const char* text, std::size_t length) noexcept {
  while (length > 0) {
    const ssize_t n = ::write(1, text, length);
    if (n <= 0) return;
    text += n;
    length -= static_cast<std::size_t>(n);
  }
}

}  // namespace srpctl::platform
