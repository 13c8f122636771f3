// `hostsim montecarlo` (docs/montecarlo.md): a campaign (campaign.hpp) of dispersed runs of the mission
// (dispersion.hpp), each flying the chosen methods through the firmware in the loop (simulate.hpp), with
// results that do not depend on how the campaign is split (threads, shards, machines: merge_shards.hpp).
#pragma once

#include <atomic>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "srpctl/hostsim/campaign.hpp"
#include "srpctl/hostsim/dispersion.hpp"
#include "srpctl/hostsim/firmware_module.hpp"
#include "srpctl/hostsim/hil.hpp"
#include "srpctl/mission/atomic_file.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::hostsim {

struct CampaignOptions {
  Campaign campaign;
  Shard shard;
  int jobs = 1;
  bool progress = false;  // on stderr
  // Set: every run flies the mission's own design (hil_method, the only method then) with the firmware in
  // a peer process of its own over the link (hil.hpp); campaign.firmware says which.
  std::optional<HilOptions> hil;
  ModuleOptions module;  // how the firmware step is compiled or loaded (firmware_module.hpp)
  // Set and nonzero (a signal number, stored by a signal handler): no run is started after it (the runs under
  // way are flown to their end) and run_campaign throws CampaignInterrupted. Null: never interrupted.
  const std::atomic<int>* stop = nullptr;
};

/// What run_campaign throws when CampaignOptions::stop was set: the signal and how far the shard got.
struct CampaignInterrupted : std::runtime_error {
  CampaignInterrupted(int signal_number, std::size_t runs_done, std::size_t runs_in_shard);
  int signal_number;
  std::size_t runs_done, runs_in_shard;
};

/// Flies the shard's runs on `jobs` threads; rows ordered by (run, method order). Throws what
/// prepare_method throws (design infeasible) before any run, CampaignInterrupted (above).
std::vector<RunRow> run_campaign(const mission::Mission& mission, const CampaignOptions& options);

/// The names of a campaign's output files, in the order campaign_files writes them.
inline constexpr const char* kCampaignFileNames[] = {"runs.csv", "statistics.json", "campaign.json"};

/// DIR/campaign.json of the campaign (or shard): the fingerprint, then `shard`.
std::string campaign_json(const Campaign& campaign, const Shard& shard);

/// The output files of a campaign or a shard of it, ordered as written (write_files_atomically):
/// runs.csv, statistics.json, campaign.json. `rows` ordered by (run, method order).
mission::OutputFiles campaign_files(const Campaign& campaign, const Shard& shard, const std::vector<RunRow>& rows);

}  // namespace srpctl::hostsim
