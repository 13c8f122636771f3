// q31 software in the loop from the compiled-in tables of the shipped missions (docs/hostsim.md).
// The Q formats of each coefficient matrix are template parameters chosen by gaingen per mission, so
// q31 tables cannot be instantiated at run time for an arbitrary mission: hostsim links the generated
// gains.hpp of missions/{paper,leo-cubesat,explicit-example}.toml (and of the processor-in-the-loop test
// mission tests/target/missions/pil-saturation.toml) and flies kQ31 when the mission file's
// SHA-256 equals the one it was generated from and the method is the mission's own design (the only
// one the header carries). Before flying, the compiled table is compared bit for bit with the one
// gains_from_design builds from this run's design and quantization.
#pragma once

#include <string>

#include "srpctl/gaingen/design.hpp"
#include "srpctl/hostsim/simulate.hpp"

namespace srpctl::hostsim::detail {

/// The name of the compiled-in tables generated from the mission file with this SHA-256; throws
/// Unsupported (exit 2) saying how to compile a mission in when there are none.
const char* compiled_q31_tables(const std::string& mission_sha256);

/// The mission's own design, the one method its generated tables implement: hinf when
/// controller.design = "hinf", else observer-lqr-dob with disturbance states, observer-lqr without.
Method own_method(const mission::Mission& mission);

/// Throws Unsupported (exit 2) with what to do when no compiled-in table fits.
void fly_q31(const Scenario& s, const gaingen::Design& design, bool full_state, Method method,
             const std::string& mission_sha256, MethodResult& out, const Progress& progress);

}  // namespace srpctl::hostsim::detail
