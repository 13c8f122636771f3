// The onboard guidance table (firmware/include/srpctl/firmware/guidance.hpp) of a physical mission with [guidance]:
// the guidance arc (mission/guidance_arc.hpp) as epochs the firmware propagates by Kepler, emitted into the tables as
// kGuidance, so that the firmware subtracts its own reference from the raw measurement.
//
// A two-body arc (guidance.reference = "kepler", or no [forces]) is one epoch, its initial state, a_N = 0, E = N + 1. A
// corrected arc is one epoch every E samples: the arc's state at k_i = i E, and a_N such that the epoch's motion r(τ) +
// ½ a_N τ² lands on the arc's position at the next epoch (or the arc's last sample),
//   a_N = 2 (ρ(k_{i+1}) − r(τ_{i+1})) / τ_{i+1}²,   τ_{i+1} = (k_{i+1} − k_i) T.
// E is the largest of N, N/2, N/4, ... 1 (N the arc's samples) whose table, evaluated by the firmware's own
// fw::reference_at, stays within kOnboardReferenceTolerance_m of the arc at every sample k = 0 .. N.
#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "srpctl/firmware/guidance.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::gaingen {

/// The largest distance [m] the onboard reference may be from the guidance arc at a sample.
inline constexpr double kOnboardReferenceTolerance_m = 1e-3;

struct OnboardGuidance {
  double mu_m3_s2 = 0.0;
  double sample_time_s = 0.0;
  std::uint32_t samples_per_epoch = 1;
  std::uint32_t last_sample = 0;
  std::uint32_t dimension = 3;
  fw::GuidanceFrame frame = fw::GuidanceFrame::kInertial;
  std::vector<fw::GuidanceEpoch> epochs;
  fw::GuidanceRetarget retarget;  // guidance.retarget_at: at the nearest sample (≥ 1); at_sample 0 without
  double max_deviation_m = 0.0;   // |fw::reference_at − ρ| at the worst sample [m]
};

/// The table in the firmware's form, in a fw::GuidanceTable of Capacity ≥ g.epochs.size() epochs (the unused ones
/// zero: fw::reference_at never reads past the last epoch of g). Heap-allocated: a host tool's, of any capacity.
template <std::size_t Capacity>
std::unique_ptr<fw::GuidanceTable<Capacity>> firmware_table(const OnboardGuidance& g) {
  if (g.epochs.size() > Capacity) throw std::length_error("firmware_table: more epochs than the table holds");
  auto t = std::make_unique<fw::GuidanceTable<Capacity>>();
  t->mu_m3_s2 = g.mu_m3_s2;
  t->sample_time_s = g.sample_time_s;
  t->samples_per_epoch = g.samples_per_epoch;
  t->last_sample = g.last_sample;
  t->dimension = g.dimension;
  t->frame = g.frame;
  std::copy(g.epochs.begin(), g.epochs.end(), t->epochs);
  t->retarget = g.retarget;
  return t;
}

/// The table of a mission (above); empty for an explicit plant (no arc). Throws what mission::guidance_arc throws.
std::optional<OnboardGuidance> onboard_guidance(const mission::Mission& m);

}  // namespace srpctl::gaingen
