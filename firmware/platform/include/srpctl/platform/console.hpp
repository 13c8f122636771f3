// The one output channel of a target program: text to the host (semihosting on bare metal,
// stdout on Linux). Dependency-free; no stdio, so no heap behind it.
#pragma once

#include <cstddef>
#include <cstdint>

namespace srpctl::platform {

/// Writes `length` bytes of `text` to the host console. Best effort: a target without a console drops it.
void console_write(const char* text, std::size_t length) noexcept;

/// Writes a NUL-terminated string.
void console_print(const char* text) noexcept;

/// Writes v as 16 lower-case hex digits.
void console_print_hex64(std::uint64_t v) noexcept;

/// Opens the program's input: on Linux the file named by argv[1], or stdin without one; on bare metal
/// the host file named by the semihosting command line (QEMU -append PATH), or the console without one.
/// False when it cannot be opened.
bool input_open(int argc, char** argv) noexcept;

/// The program's argument after the input's name (Linux: argv[2]; bare metal: the second word of the
/// semihosting command line, QEMU -append "PATH ARG"), or nullptr without one. Valid after input_open.
const char* input_argument() noexcept;

/// Reads up to `capacity` bytes of the input into `buffer`: the number read, 0 at its end, -1 on error.
long input_read(char* buffer, std::size_t capacity) noexcept;

/// Writes v in decimal.
void console_print_u64(std::uint64_t v) noexcept;

}  // namespace srpctl::platform
