// Helpers shared by the tests that read the gravity file or fly the composed force model (gravity_field_test.cpp,
// force_model_test.cpp, differential_correction_test.cpp).
#pragma once

#include <string>

#include "srpctl/astro/time.hpp"

namespace srpctl::astro::test {

// The shipped gravity file, data/gravity/GGM03S-degree20.txt (docs/gravity.md), through the target's
// SRPCTL_SOURCE_DIR.
inline std::string gravity_file() { return std::string(SRPCTL_SOURCE_DIR) + "/data/gravity/GGM03S-degree20.txt"; }

// 2024-03-20T00:00:00Z: no leap second within the days propagated by the tests.
inline Epoch force_model_epoch0() { return Epoch::parse("2024-03-20T00:00:00Z"); }

}  // namespace srpctl::astro::test
