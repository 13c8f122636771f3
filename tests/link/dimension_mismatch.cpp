// Must not compile: a 4-state controller handed the tables of a 4 + 2 state design. The test
// `link.dimension_mismatch_is_a_compile_error` builds it and expects the controller's diagnostic.
#include "srpctl/firmware/controller.hpp"

namespace {
using Formats = srpctl::fw::IeeeFormats<float>;
constexpr srpctl::fw::Gains<Formats, 4, 2, 2, 2> kTables{};
}  // namespace

extern "C" [[noreturn]] void srpctl_link_check_entry() {
  srpctl::fw::ObserverController<Formats, 4, 0, 2, 2> controller(kTables);
  (void)controller;
  for (;;) {
  }
}
