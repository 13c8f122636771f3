// The dispersions of a Monte Carlo run (docs/montecarlo.md): what run i of a campaign draws, and the mission
// and truth scenario it then flies.
//
// Run i's random stream: Random(run_seed(S, i)), run_seed = splitmix64(splitmix64(S) xor i·0xD1B54A32D192ED03)
// (two SplitMix64 finalizations, so that neighbouring indices and seeds give unrelated xoshiro states;
// from (campaign seed, run index), never per worker). The draws are taken in a fixed order, every one of
// them whatever the sigmas (a zero sigma gives the nominal value), so that adding a dispersion to a mission
// does not change which numbers the others get:
//   dr (3 normals) · σ_r, dv (3) · σ_v, area factor 1 + σ_A n, mass factor 1 + σ_m n, reflectivity factor
//   1 + σ_ρ n, incidence offset σ_θ n, sensor-noise factor 1 + σ_n n, sensor bias (3) · σ_b, thrust scale
//   1 + σ_T n, thrust misalignment σ_α n, then the run's sensor seed (next_u64).
// Planar missions: the z draws are consumed and set to 0 (what is applied is what is written).
#pragma once

#include <array>
#include <cstdint>

#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::hostsim {

/// Run i's seed from the campaign seed (see the header comment).
std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t run_index);

struct Dispersion {
  std::array<double, 3> dr_m{}, dv_m_s{};  // added to the injection errors
  double area_factor = 1.0, mass_factor = 1.0, reflectivity_factor = 1.0;
  double incidence_rad = 0.0;      // added to the SRP incidence (flat plate, constant)
  double noise_factor = 1.0;       // multiplies sensors.position_noise
  std::array<double, 3> bias_m{};  // added to sensors.bias
  double thrust_scale = 1.0, thrust_misalignment_rad = 0.0;
  std::uint64_t sensor_seed = 0;                                 // replaces sensors.seed
  double drag_coefficient_factor = 1.0, drag_area_factor = 1.0;  // multiply forces.drag_coefficient, drag_area
};

/// The draws of run i (fixed order, header comment); `dimension` 2 zeroes the z components.
Dispersion draw_dispersion(const mission::MonteCarloSection& mc, int dimension, std::uint64_t campaign_seed,
                           std::uint64_t run_index);

/// The mission with the dispersion applied (constant SRP: acceleration · area·reflectivity/mass, direction
/// turned by the incidence offset about z). Throws std::invalid_argument when a dispersed value leaves its
/// physical range (mass <= 0, reflectivity outside [0, 1], ...): that run fails with this reason.
mission::Mission dispersed_mission(const mission::Mission& nominal, const Dispersion& d);

/// The truth scenario of a run: build_scenario(dispersed) with the thrusters' dispersion (thrust_map =
/// thrust_scale · R_z(misalignment); explicit plants: the scale only) and no trace (record_trace = false:
/// the metrics only), following `nominal`'s guidance (build_scenario). `dispersed` (dispersed_mission's) must outlive
/// it. Throws what build_scenario throws.
Scenario dispersed_scenario(const mission::Mission& dispersed, const Dispersion& d, const Scenario& nominal);

}  // namespace srpctl::hostsim
