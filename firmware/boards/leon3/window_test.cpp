// A test image of the leon3 board: call chains far deeper than the 8 register windows, so that every save
// spills through window_overflow and every restore fills through window_underflow (start.cpp), with values
// live in the locals and ins of every frame across the calls. The results against their closed forms: the sum
// 1 + ... + n = n (n + 1) / 2 and, in double (exact below 2^53), the sum of squares n (n + 1) (2n + 1) / 6,
// for chains of 1 to 596 frames (each spilling and filling a window per frame). Exit 0 when all hold.
#include <cstdint>

#include "srpctl/platform/console.hpp"

namespace {

namespace sp = srpctl::platform;

struct Sums {
  std::uint32_t sum;
  double squares;
};

// Not a tail call and not foldable into a loop: the frame's own values are used after the call returns.
__attribute__((noinline)) Sums chain(std::uint32_t n, volatile std::uint32_t* trace) {
  if (n == 0) return {0u, 0.0};
  const std::uint32_t mine = n ^ trace[0];  // trace[0] is 0: mine == n, unknown to the compiler
  const double square = static_cast<double>(mine) * static_cast<double>(mine);
  const Sums inner = chain(n - 1u, trace);
  return {inner.sum + mine, inner.squares + square};
}

}  // namespace

int main() {
  static volatile std::uint32_t trace[1] = {0u};
  int failures = 0;
  for (std::uint32_t n = 1; n <= 600; n += 7) {
    const Sums s = chain(n, trace);
    const std::uint32_t sum = n * (n + 1u) / 2u;
    const double squares = static_cast<double>(n) * (n + 1.0) * (2.0 * n + 1.0) / 6.0;
    if (s.sum != sum || s.squares != squares) {
      sp::console_print("window_test: FAILED at depth ");
      sp::console_print_u64(n);
      sp::console_print("\n");
      ++failures;
    }
  }
  sp::console_print(failures == 0 ? "window_test: chains of 1 to 596 frames through 8 windows hold\n" : "");
  return failures == 0 ? 0 : 1;
}
