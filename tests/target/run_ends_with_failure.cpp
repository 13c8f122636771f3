// Bare-metal start-up: a run must end with a failure status, not hang, when the program aborts
// (SRPCTL_END_BY_ABORT) or the processor faults (an undefined instruction, SRPCTL_END_BY_FAULT).
#include <cstdlib>

#include "srpctl/platform/console.hpp"

int main() {
  srpctl::platform::console_print("ending the run on purpose\n");
#if defined(SRPCTL_END_BY_ABORT)
  std::abort();
#elif defined(SRPCTL_END_BY_FAULT)
  asm volatile("udf #0");
#endif
  return 0;
}
