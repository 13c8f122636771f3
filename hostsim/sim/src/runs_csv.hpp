// runs.csv, one row a run and method (docs/montecarlo.md): written by a campaign, read back by the merge of
// its shards, from one list of its columns. Numbers in shortest round-trip form (append_number), so that a
// row read back prints as the same bytes. Private to hostsim/sim.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "srpctl/hostsim/campaign.hpp"

namespace srpctl::hostsim::detail {

/// The reason as runs.csv holds it: no separators inside (',', '"', newlines become ';').
std::string csv_reason(std::string reason);

std::string runs_csv(const std::vector<RunRow>& rows);

/// The rows of a runs.csv that `file` held (named in the errors). Throws std::invalid_argument naming
/// file:line when the header is not runs_csv's or a row is malformed.
std::vector<RunRow> parse_runs_csv(const std::string& text, const std::filesystem::path& file);

}  // namespace srpctl::hostsim::detail
