// `hostsim merge` (docs/montecarlo.md): the shards of a campaign, each written by `hostsim montecarlo
// --shard K/M`, put back together into the files the unsharded campaign writes.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "srpctl/mission/atomic_file.hpp"

namespace srpctl::hostsim {

/// Reads the shard directories (campaign.json + runs.csv) and returns the files of the whole campaign, the
/// same bytes an unsharded run writes. Throws std::invalid_argument, naming the file, when the shards are of
/// different campaigns, one is repeated or missing, or a file is malformed.
mission::OutputFiles merge_shards(const std::vector<std::filesystem::path>& dirs);

/// An output directory that a campaign's files must not be written into (docs/montecarlo.md, "Killed,
/// interrupted, out of space"); std::invalid_argument, so bad input.
struct OutputDirectoryRefused : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

/// Throws OutputDirectoryRefused, naming the file and how to proceed, when `dir` holds
/// - a hidden temporary of one of kCampaignFileNames (".NAME.tmp.*", write_files_atomically's staging): left by
///   a writer that was killed while writing, or one still writing there;
/// - a campaign.json other than `expected_campaign_json` (compared as JSON: another campaign or shard, or none);
/// - runs.csv or statistics.json without a campaign.json (not a complete campaign).
/// Passes for a missing or empty directory, other files, and the same campaign (rewritten: the same bytes).
void check_output_directory(const std::filesystem::path& dir, const std::string& expected_campaign_json);

}  // namespace srpctl::hostsim
