// Formatting on top of console_write, shared by every platform.
#include "srpctl/platform/console.h"
#include "srpctl/platform/console.hpp"

namespace srpctl::platform {

void console_print(const char* text) noexcept {
  std::size_t n = 0;
  while (text[n] != '\0') ++n;
  console_write(text, n);
}

void console_print_hex64(std::uint64_t v) noexcept {
  char digits[16];
  for (int i = 15; i >= 0; --i) {
    const auto nibble = static_cast<unsigned>(v & 0xFu);
    digits[i] = static_cast<char>(nibble < 10u ? '0' + nibble : 'a' + (nibble - 10u));
    v >>= 4u;
  }
  console_write(digits, sizeof digits);
}

void console_print_u64(std::uint64_t v) noexcept {
  char digits[20];
  std::size_t n = 0;
  do {
    digits[sizeof digits - 1 - n] = static_cast<char>('0' + static_cast<int>(v % 10u));
    v /= 10u;
    ++n;
  } while (v != 0u);
  console_write(digits + sizeof digits - n, n);
}

}  // namespace srpctl::platform

extern "C" void srpctl_console_write(const char* text, size_t length) { srpctl::platform::console_write(text, length); }
