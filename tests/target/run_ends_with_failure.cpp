// Bare-metal start-up: a run must end with a failure status, not hang, when the program aborts
// (SRPCTL_END_BY_ABORT) or the processor faults (an undefined instruction, SRPCTL_END_BY_FAULT; a word
// loaded through a misaligned pointer, SRPCTL_END_BY_MISALIGNED, on the targets that trap on one).
#include <cstdint>
#include <cstdlib>

#include "srpctl/platform/console.hpp"

int main() {
  srpctl::platform::console_print("ending the run on purpose\n");
#if defined(SRPCTL_END_BY_ABORT)
  std::abort();
#elif defined(SRPCTL_END_BY_FAULT) && defined(__sparc__)
  asm volatile("unimp 0");  // illegal instruction (trap type 0x02)
#elif defined(SRPCTL_END_BY_FAULT)
  asm volatile("udf #0");
#elif defined(SRPCTL_END_BY_MISALIGNED)
  // An ld from an address that is not a multiple of 4 (trap type 0x07 on SPARC), in assembly: in C++ the
  // access would be undefined behaviour, which the compiler may turn into anything.
  alignas(4) static volatile std::uint8_t bytes[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  std::uint32_t word = 0;
  asm volatile("ld [%1 + 1], %0" : "=r"(word) : "r"(bytes) : "memory");
  srpctl::platform::console_print_u64(word);  // not reached
#endif
  return 0;
}
