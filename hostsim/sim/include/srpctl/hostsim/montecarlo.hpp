// `hostsim montecarlo` (docs/montecarlo.md): a campaign (campaign.hpp) of dispersed runs of the mission
// (dispersion.hpp), each flying the chosen methods through the firmware in the loop (simulate.hpp), with
// results that do not depend on how the campaign is split (threads, shards, machines: merge_shards.hpp).
#pragma once

#include <optional>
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
};

/// Flies the shard's runs on `jobs` threads; rows ordered by (run, method order). Throws what
/// prepare_method throws (design infeasible) before any run.
std::vector<RunRow> run_campaign(const mission::Mission& mission, const CampaignOptions& options);

/// The output files of a campaign or a shard of it, ordered as written (write_files_atomically):
/// runs.csv, statistics.json, campaign.json. `rows` ordered by (run, method order).
mission::OutputFiles campaign_files(const Campaign& campaign, const Shard& shard, const std::vector<RunRow>& rows);

}  // namespace srpctl::hostsim
