// The negative of heap_free_closure.cpp: firmware-style code that allocates. Its link must fail;
// the test `link.heap_use_is_a_link_error` builds it and expects the failure.
#include <cstdint>

namespace {
std::uint32_t* volatile g_escape;  // the allocation escapes, so the compiler cannot elide it
}

extern "C" [[noreturn]] void srpctl_link_check_entry() {
  g_escape = new std::uint32_t(7);
  for (;;) {
  }
}
