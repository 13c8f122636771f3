// The designs hostsim flies beside the mission's own (docs/hostsim.md, "Methods"), each as a Design whose
// tables the firmware step runs unchanged, with the mission whose firmware section (measurement ranges,
// innovation gate) fits those tables. gaingen makes them, so that no caller patches a design afterwards.
#pragma once

#include "srpctl/gaingen/design.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::gaingen {

struct VariantDesign {
  mission::Mission mission;  // the mission the tables were designed from and are checked against
  Design design;
};

/// State feedback u = -K x on the exact state (hostsim's method lqr), in the firmware's current form:
/// the mission without disturbance states (without_disturbance_states), and observer tables
/// C = L = Init = I, Phi = A_d, so that the estimate after each correction is the measured state;
/// K_augmented = K. The measurement is the whole state, so its ranges are the declared state ranges
/// (firmware.state_error_range) and there is no innovation gate (nothing to estimate).
/// Precondition: a mission that passed mission::parse_mission.
VariantDesign full_state_feedback_design(const mission::Mission& mission);

/// The observer alone (hostsim's method observer): the mission without disturbance states, its observer
/// as designed and K_augmented = 0, so the command is always zero. Its trajectory leaves every declared
/// range (the paper's passes the 10 km position range after 1.3 s), so the measurements are not range
/// checked (firmware.output_error_range unset). Precondition: as full_state_feedback_design.
VariantDesign estimation_only_design(const mission::Mission& mission);

}  // namespace srpctl::gaingen
