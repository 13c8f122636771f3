// `hostsim merge` (docs/montecarlo.md): the shards of a campaign, each written by `hostsim montecarlo
// --shard K/M`, put back together into the files the unsharded campaign writes.
#pragma once

#include <filesystem>
#include <vector>

#include "srpctl/mission/atomic_file.hpp"

namespace srpctl::hostsim {

/// Reads the shard directories (campaign.json + runs.csv) and returns the files of the whole campaign, the
/// same bytes an unsharded run writes. Throws std::invalid_argument, naming the file, when the shards are of
/// different campaigns, one is repeated or missing, or a file is malformed.
mission::OutputFiles merge_shards(const std::vector<std::filesystem::path>& dirs);

}  // namespace srpctl::hostsim
