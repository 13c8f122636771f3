// statistics.json of a campaign (docs/montecarlo.md): per method, the status counts, the runs that failed,
// lost the link, diverged or saturated, and per metric (run_metrics.hpp) count, missing, mean, sample
// standard deviation (n - 1), p50/p90/p99 (linear between closest ranks, numpy's default), three sigma,
// mean + three sigma and the worst run. The statistics are over the runs whose metric is finite (status
// ok, saturated, or diverged by --diverged-above); failed runs and non-finite values are counted as
// missing and listed. Private to hostsim/sim.
#pragma once

#include <string>
#include <vector>

#include "srpctl/hostsim/campaign.hpp"

namespace srpctl::hostsim::detail {

/// `rows` ordered by (run, method order), as run_campaign returns them.
std::string statistics_json(const Campaign& campaign, const std::vector<RunRow>& rows);

}  // namespace srpctl::hostsim::detail
