// The guidance arc of a physical mission: the reference the spacecraft is kept on, from MECO to the target. The one
// computation of it, used by gaingen (the onboard table it emits, guidance_table.hpp) and by hostsim (the arc its
// truth measures deviations from), so that both follow the same arc.
//
// The arc (the paper's Lambert guidance, section 2): the Lambert arc (astro::solve_lambert) from
// scenario.meco_position to guidance.target_position in guidance.time_of_flight with guidance.revolutions and
// guidance.branch, flown by Kepler. With [forces] (docs/force-models.md), guidance.reference = "kepler" keeps it (and
// reports its own miss of the target under the forces); "corrected" replaces its initial velocity by
// astro::correct_transfer_velocity's (single shooting under the forces, u = 0, to the target at the time of flight)
// and the arc by that perturbed one, sampled at the firmware's samples (astro::sample_reference_arc). The
// perturbed arc is carried as its offset from the Kepler arc through the corrected initial state.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "srpctl/astro/dopri5.hpp"
#include "srpctl/astro/force_model.hpp"
#include "srpctl/astro/state.hpp"
#include "srpctl/mission/exit_status.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::mission {

/// A [forces] section the truth cannot build: the gravity file unreadable, truncated or not as declared, no gravity
/// file given (forces.gravity_file: the tools fill in the shipped one, parse_mission_with_shipped_data), or a
/// correction that fails (exit status 2).
class ForcesError : public std::runtime_error {
 public:
  explicit ForcesError(const std::string& what) : std::runtime_error(what) {}
};

/// How the CLIs report the arc's errors: no Lambert arc (astro::LambertError) as
/// `WHERE: error: guidance: no reference arc: WHAT` + `suffix` (exit status 2), WHERE the file or FILE:0:0: the arc
/// depends on several keys together (positions, time of flight, revolutions), so on no one position; ForcesError as
/// `FILE: error: forces: WHAT` (exit status 2); a re-entry of the orbit under the forces (astro::ReentryError) as
/// `FILE: error: truth: WHAT` (exit status 1: the mission flies into the Earth).
ErrorKind no_reference_arc_error(std::string_view where, std::string suffix = {});
ErrorKind forces_error(std::string_view file);
ErrorKind reentry_error(std::string_view file);

/// The astro model of a mission's force name (the two spell every name alike: tested).
astro::ForceKind astro_force(ForceName name);

/// The mission's [forces] as an astro::ForceModel. Throws ForcesError.
std::shared_ptr<const astro::ForceModel> force_model(const Mission& m);

/// [forces]: the reference arc flown under the forces from MECO, without errors or commands.
struct GuidanceCheck {
  bool checked = false;           // [forces] present
  double open_loop_miss_m = 0.0;  // the Lambert arc's miss of the target at the time of flight [m]
  double reference_miss_m = 0.0;  // the followed reference's (the Lambert arc's, or the corrected arc's) [m]
  double correction_m_s = 0.0;    // |corrected v1 − Lambert v1| [m/s]
  int iterations = 0;             // Newton corrections (corrected)
};

struct GuidanceArc {
  astro::CartesianState x0_N;  // the Kepler arc's state at t = 0: (r1, Lambert or corrected v1) [m, m/s]
  // "corrected": the guidance arc − the Kepler arc through x0_N at t = kT, k = 0 .. samples, [δr; δv]; null else.
  std::shared_ptr<const std::vector<astro::Vector6d>> offset;
  GuidanceCheck check;
};

/// The guidance arc of a mission with [guidance] (above), sampled (for "corrected") at k = 0 .. samples of
/// controller.sample_time; `forces`: the mission's force model (force_model), null without [forces]. Throws
/// astro::LambertError (no arc), ForcesError (a correction that fails) and astro::ReentryError.
GuidanceArc guidance_arc(const Mission& m, const astro::ForceModel* forces, long samples);

/// The samples of the mission's horizon, horizon / sample time rounded to the nearest integer.
long horizon_samples(const Mission& m);

/// The guidance arc's state at sample k (t = kT): Kepler from x0_N, plus offset[k] when corrected.
astro::CartesianState guidance_state(const GuidanceArc& arc, double mu_m3_s2, double sample_time_s, long k);

}  // namespace srpctl::mission
