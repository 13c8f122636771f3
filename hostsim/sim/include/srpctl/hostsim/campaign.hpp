// What a Monte Carlo campaign is (docs/montecarlo.md): what identifies it, how it is split into shards,
// and what each of its runs gives per method (a row of runs.csv).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "srpctl/hostsim/dispersion.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::hostsim {

// link_lost: a run flown over the HIL link (CampaignOptions::hil) whose link failed for good (HilLinkError).
enum class RunStatus { ok, saturated, diverged, link_lost, failed };

/// Every status with its name (runs.csv's status column, statistics.json's counts), in that order.
struct RunStatusName {
  RunStatus status;
  const char* name;
};
inline constexpr RunStatusName kRunStatusNames[] = {{RunStatus::ok, "ok"},
                                                    {RunStatus::saturated, "saturated"},
                                                    {RunStatus::diverged, "diverged"},
                                                    {RunStatus::link_lost, "link_lost"},
                                                    {RunStatus::failed, "failed"}};

inline const char* to_string(RunStatus status) {
  for (const RunStatusName& s : kRunStatusNames)
    if (s.status == status) return s.name;
  return "?";
}

struct RunRow {
  long run = 0;
  Method method = Method::open_loop;
  RunStatus status = RunStatus::ok;
  std::string reason;  // failed / diverged: why (no commas or newlines)
  Dispersion dispersion;
  std::optional<Metrics> metrics;  // absent when failed
  std::uint32_t saturated_steps = 0;
  // q31 runs in process (not over the link): whether every signal stayed within its declared [firmware]
  // range (fixed_point.hpp); absent for other arithmetics, failed runs and runs over the link.
  std::optional<bool> ranges_hold;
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

}  // namespace srpctl::hostsim
