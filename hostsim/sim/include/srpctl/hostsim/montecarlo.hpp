// `hostsim montecarlo` and `hostsim merge` (docs/montecarlo.md): a campaign of dispersed runs of the
// mission, each flying the chosen methods through the firmware in the loop (simulate.hpp), with
// results that do not depend on how the campaign is split (threads, shards, machines).
//
// Run i's random stream: Random(run_seed(S, i)), run_seed = splitmix64(splitmix64(S) xor i·0xD1B54A32D192ED03)
// (two SplitMix64 finalizations, so that neighbouring indices and seeds give unrelated xoshiro states;
// design.md 4: from (campaign seed, run index), never per worker). The draws are taken in a fixed order,
// every one of them whatever the sigmas (a zero sigma gives the nominal value), so that adding a dispersion
// to a mission does not change which numbers the others get:
//   dr (3 normals) · σ_r, dv (3) · σ_v, area factor 1 + σ_A n, mass factor 1 + σ_m n, reflectivity factor
//   1 + σ_ρ n, incidence offset σ_θ n, sensor-noise factor 1 + σ_n n, sensor bias (3) · σ_b, thrust scale
//   1 + σ_T n, thrust misalignment σ_α n, then the run's sensor seed (next_u64).
// Planar missions: the z draws are consumed and set to 0 (what is applied is what is written).
// Statistics (per method and metric) are over the runs whose metric is finite (status ok, saturated, or
// diverged by --diverged-above); failed runs and non-finite ones are counted and listed.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "srpctl/hostsim/hil.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::hostsim {

/// Run i's seed from the campaign seed (see the header comment).
std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t run_index);

struct Dispersion {
  std::array<double, 3> dr_m{}, dv_m_s{};  // added to the injection errors
  double area_factor = 1.0, mass_factor = 1.0, reflectivity_factor = 1.0;
  double incidence_rad = 0.0;               // added to the SRP incidence (flat plate, constant)
  double noise_factor = 1.0;                // multiplies sensors.position_noise
  std::array<double, 3> bias_m{};           // added to sensors.bias
  double thrust_scale = 1.0, thrust_misalignment_rad = 0.0;
  std::uint64_t sensor_seed = 0;            // replaces sensors.seed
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
/// the metrics only). `dispersed` (dispersed_mission's) must outlive it. Throws what build_scenario throws.
Scenario dispersed_scenario(const mission::Mission& dispersed, const Dispersion& d);

// link_lost: a run flown over the HIL link (CampaignOptions::hil) whose link failed for good (HilLinkError).
enum class RunStatus { ok, saturated, diverged, link_lost, failed };
const char* to_string(RunStatus status);

struct RunRow {
  long run = 0;
  Method method = Method::open_loop;
  RunStatus status = RunStatus::ok;
  std::string reason;  // failed / diverged: why (no commas or newlines)
  Dispersion dispersion;
  std::optional<Metrics> metrics;  // absent when failed
  std::uint32_t saturated_steps = 0;
};

/// What identifies a campaign: shards of one campaign agree on all of it.
struct Campaign {
  std::string mission_sha256;
  std::uint64_t seed = 0;
  long runs = 0;
  std::vector<Method> methods;
  mission::Arithmetic arithmetic = mission::Arithmetic::float64;
  std::optional<double> diverged_above_m;  // terminal error above it: diverged
  std::string firmware = "sil";            // "sil" (linked in) or "hil TARGET[ link-faults SPEC]" (over the link)
};

struct Shard {
  long index = 0, count = 1;  // runs with run % count == index
};

struct CampaignOptions {
  Campaign campaign;
  Shard shard;
  int jobs = 1;
  bool progress = false;  // on stderr
  // Set: every run flies the mission's own design (hil_method, the only method then) with the firmware in
  // a peer process of its own over the link (hil.hpp); campaign.firmware says which.
  std::optional<HilOptions> hil;
  ModuleOptions module;  // how the firmware step is compiled or loaded (firmware_module.hpp)
};

/// Flies the shard's runs on `jobs` threads; rows ordered by (run, method order). Throws what
/// prepare_method throws (design infeasible) before any run.
std::vector<RunRow> run_campaign(const mission::Mission& mission, const CampaignOptions& options);

/// The output files of a campaign or a shard of it, ordered as written: runs.csv, statistics.json,
/// campaign.json. `rows` ordered by (run, method order).
std::vector<std::pair<std::string, std::string>> campaign_files(const Campaign& campaign, const Shard& shard,
                                                                const std::vector<RunRow>& rows);

/// Reads the shard directories (campaign.json + runs.csv) and returns the files of the whole campaign, the
/// same bytes an unsharded run writes. Throws std::invalid_argument, naming the file, when the shards are of
/// different campaigns, one is repeated or missing, or a file is malformed.
std::vector<std::pair<std::string, std::string>> merge_shards(const std::vector<std::filesystem::path>& dirs);

/// Writes the files into dir (created if missing): all staged whole under hidden names first
/// (mission::write_file_atomically), then renamed; a failure while staging leaves none of them.
/// Also what `hostsim run` writes with.
void write_files_atomically(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace srpctl::hostsim
