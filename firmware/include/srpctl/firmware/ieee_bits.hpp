// The IEEE 754 bit pattern of a float or double as an unsigned integer of its width, and back: what the
// digests (digest.hpp), the HIL link (srpctl/link/messages.hpp), the replay traces (docs/trace-format.md)
// and the exponent arithmetic of reference_arc.hpp's square root see of a value. A copy of the object's
// bytes (memcpy), so the integer is the pattern's value (sign in the top bit) on every byte order as long
// as floating-point values are stored in the integers' byte order: GCC says so with __FLOAT_WORD_ORDER__,
// checked below (equal to __BYTE_ORDER__ on x86-64, Arm, AArch64, RISC-V and big-endian PowerPC; not on the
// old mixed-endian Arm FPA, which Clang, defining no such macro, does not target). Whoever writes the
// pattern to bytes does so with shifts, in the byte order its format defines.
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace srpctl::fw {

#if defined(__FLOAT_WORD_ORDER__)
static_assert(__FLOAT_WORD_ORDER__ == __BYTE_ORDER__,
              "ieee_bits: floating-point values are not stored in the integers' byte order on this target");
#endif

/// The unsigned integer of T's width (float: 32 bits, double: 64).
template <typename T>
using IeeeBits = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;

/// x's IEEE 754 bit pattern.
template <typename T>
IeeeBits<T> ieee_bits(T x) {
  static_assert(std::is_floating_point_v<T> && sizeof(T) == sizeof(IeeeBits<T>), "ieee_bits: float or double");
  IeeeBits<T> b{};
  std::memcpy(&b, &x, sizeof b);
  return b;
}

/// The T of an IEEE 754 bit pattern.
template <typename T>
T ieee_value(IeeeBits<T> b) {
  static_assert(std::is_floating_point_v<T> && sizeof(T) == sizeof(IeeeBits<T>), "ieee_value: float or double");
  T x{};
  std::memcpy(&x, &b, sizeof x);
  return x;
}

}  // namespace srpctl::fw
