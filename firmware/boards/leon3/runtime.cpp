// The run-time support GCC calls on 32-bit SPARC V8 that would otherwise come from libgcc and libc: memcpy,
// memmove, memset, memcmp, strlen and strcmp (byte loops: no access is misaligned), 64-bit shifts
// by a variable count and the conversions between double and 64-bit integers. Debian's 32-bit SPARC
// libgcc (the sparc64 compiler's -m32 multilib) is built for V8+ (UltraSPARC: fdtox, fxtod, `return`), which
// a LEON3 cannot execute, so the images link no libgcc and the few routines they reference are here, in
// 32-bit integer and V8 FPU operations only (a 64-bit shift by a variable count or a 64-bit conversion in
// this file would call itself). A routine missing here is a link error ("undefined reference to __...").
//
// Semantics are libgcc's (GCC Internals, "The GCC low-level runtime library", section 4.1 "Routines for
// integer arithmetic" and 4.2 "Routines for floating point emulation"): the shifts for counts 0..63; the
// conversions to double rounded to nearest (the FSR's mode, set at reset), from double truncated toward
// zero. The digests (tests/target/compare-digests.sh) hold these against the host's x86-64 instructions.
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace {

struct Words {
  std::uint32_t hi, lo;
};

Words split(std::uint64_t v) { return {static_cast<std::uint32_t>(v >> 32), static_cast<std::uint32_t>(v)}; }
std::uint64_t join(Words w) { return (std::uint64_t{w.hi} << 32) | w.lo; }

// a << n and a >> n (logical) for n in 0..63, in 32-bit operations.
Words shift_left(Words a, unsigned n) {
  if (n == 0) return a;
  if (n >= 32) return {a.lo << (n - 32), 0u};
  return {(a.hi << n) | (a.lo >> (32 - n)), a.lo << n};
}
Words shift_right(Words a, unsigned n) {
  if (n == 0) return a;
  if (n >= 32) return {0u, a.hi >> (n - 32)};
  return {a.hi >> n, (a.lo >> n) | (a.hi << (32 - n))};
}

// An unsigned 32-bit word as a double, exactly: V8's fitod converts signed words only.
double from_u32(std::uint32_t w) {
  const double low = static_cast<double>(static_cast<std::int32_t>(w & 0x7FFFFFFFu));
  return (w & 0x80000000u) != 0 ? low + 2147483648.0 : low;  // exact: < 2^32
}

}  // namespace

extern "C" {
void* memcpy(void* dst, const void* src, std::size_t n) noexcept;
void* memmove(void* dst, const void* src, std::size_t n) noexcept;
void* memset(void* dst, int c, std::size_t n) noexcept;
int memcmp(const void* a, const void* b, std::size_t n) noexcept;
std::size_t strlen(const char* s) noexcept;
std::uint64_t __lshrdi3(std::uint64_t a, int n);
std::uint64_t __ashldi3(std::uint64_t a, int n);
std::int64_t __ashrdi3(std::int64_t a, int n);
double __floatdidf(std::int64_t v);
double __floatundidf(std::uint64_t v);
std::int64_t __fixdfdi(double x);
std::uint64_t __fixunsdfdi(double x);
int strcmp(const char* a, const char* b) noexcept;
}

extern "C" std::uint64_t __lshrdi3(std::uint64_t a, int n) {
  return join(shift_right(split(a), static_cast<unsigned>(n) & 63u));
}

extern "C" std::uint64_t __ashldi3(std::uint64_t a, int n) {
  return join(shift_left(split(a), static_cast<unsigned>(n) & 63u));
}

extern "C" std::int64_t __ashrdi3(std::int64_t a, int n) {
  const auto count = static_cast<unsigned>(n) & 63u;
  Words w = shift_right(split(static_cast<std::uint64_t>(a)), count);
  if (a < 0 && count != 0) {  // fill the vacated top bits with ones
    const Words ones = shift_left({0xFFFFFFFFu, 0xFFFFFFFFu}, 64u - count);
    w = {w.hi | ones.hi, w.lo | ones.lo};
  }
  return static_cast<std::int64_t>(join(w));
}

// hi * 2^32 + lo: both terms are exact doubles (|hi| < 2^32, lo < 2^32), so the one rounding is the sum's,
// the correctly rounded value of v.
extern "C" double __floatdidf(std::int64_t v) {
  const Words w = split(static_cast<std::uint64_t>(v));
  return static_cast<double>(static_cast<std::int32_t>(w.hi)) * 4294967296.0 + from_u32(w.lo);
}

extern "C" double __floatundidf(std::uint64_t v) {
  const Words w = split(v);
  return from_u32(w.hi) * 4294967296.0 + from_u32(w.lo);
}

namespace {

struct Parts {
  bool negative, nan;
  int exponent;    // unbiased
  Words mantissa;  // 1.f * 2^52 (for finite, normal x)
};

Parts parts(double x) {
  std::uint32_t bits[2];  // big-endian: bits[0] holds sign, exponent and the top of the fraction
  std::memcpy(bits, &x, sizeof bits);
  const int exponent = static_cast<int>((bits[0] >> 20) & 0x7FFu) - 1023;
  return {(bits[0] >> 31) != 0,
          exponent == 1024 && ((bits[0] & 0xFFFFFu) | bits[1]) != 0,
          exponent,
          {(bits[0] & 0xFFFFFu) | 0x100000u, bits[1]}};
}

// trunc(|x|) for 0 <= exponent < 64.
Words truncated_magnitude(const Parts& p) {
  return p.exponent >= 52 ? shift_left(p.mantissa, static_cast<unsigned>(p.exponent - 52))
                          : shift_right(p.mantissa, static_cast<unsigned>(52 - p.exponent));
}

}  // namespace

// Truncation toward zero of |x| < 2^63 (C++ leaves other values undefined; here they saturate to the
// nearest of INT64_MIN and INT64_MAX, NaN to 0, as the Arm targets' vcvt does).
extern "C" std::int64_t __fixdfdi(double x) {
  const Parts p = parts(x);
  if (p.nan || p.exponent < 0) return 0;
  if (p.exponent >= 63) return p.negative ? INT64_MIN : INT64_MAX;
  const Words magnitude = truncated_magnitude(p);
  if (!p.negative) return static_cast<std::int64_t>(join(magnitude));
  const Words inverted = {~magnitude.hi, ~magnitude.lo};  // two's complement: ~m + 1
  const std::uint32_t lo = inverted.lo + 1u;
  return static_cast<std::int64_t>(join({inverted.hi + (lo == 0u ? 1u : 0u), lo}));
}

// Truncation toward zero of 0 <= x < 2^64 (outside: saturated to 0 and UINT64_MAX, NaN to 0, as vcvt).
extern "C" std::uint64_t __fixunsdfdi(double x) {
  const Parts p = parts(x);
  if (p.nan || p.exponent < 0 || p.negative) return 0;
  if (p.exponent >= 64) return UINT64_MAX;
  return join(truncated_magnitude(p));
}

extern "C" int strcmp(const char* a, const char* b) noexcept {
  while (*a != '\0' && *a == *b) {
    ++a;
    ++b;
  }
  return static_cast<unsigned char>(*a) - static_cast<unsigned char>(*b);
}

// Byte loops, kept loops: without no-tree-loop-distribute-patterns GCC would turn them back into calls to
// themselves.
#define SRPCTL_BYTE_LOOP __attribute__((optimize("no-tree-loop-distribute-patterns")))

extern "C" SRPCTL_BYTE_LOOP void* memcpy(void* dst, const void* src, std::size_t n) noexcept {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  for (std::size_t i = 0; i < n; ++i) d[i] = s[i];
  return dst;
}

extern "C" SRPCTL_BYTE_LOOP void* memmove(void* dst, const void* src, std::size_t n) noexcept {
  auto* d = static_cast<unsigned char*>(dst);
  const auto* s = static_cast<const unsigned char*>(src);
  if (reinterpret_cast<std::uintptr_t>(d) < reinterpret_cast<std::uintptr_t>(s)) {
    for (std::size_t i = 0; i < n; ++i) d[i] = s[i];
  } else {
    for (std::size_t i = n; i > 0; --i) d[i - 1] = s[i - 1];
  }
  return dst;
}

extern "C" SRPCTL_BYTE_LOOP void* memset(void* dst, int c, std::size_t n) noexcept {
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

extern "C" SRPCTL_BYTE_LOOP std::size_t strlen(const char* s) noexcept {
  std::size_t n = 0;
  while (s[n] != '\0') ++n;
  return n;
}
