// Bare-metal console: semihosting SYS_WRITE0 in NUL-terminated chunks.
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

}  // namespace srpctl::platform
