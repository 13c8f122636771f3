// `hostsim montecarlo`: flying a campaign's runs, and its output files (montecarlo.hpp).
#include "srpctl/hostsim/montecarlo.hpp"

#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "campaign_json.hpp"
#include "runs_csv.hpp"
#include "srpctl/hostsim/fixed_point.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "statistics.hpp"
#include "worker_pool.hpp"

namespace srpctl::hostsim {
namespace {

RunStatus classify(const MethodResult& r, const Campaign& c, std::string& reason) {
  const Metrics& m = r.metrics;
  for (const double v : {m.terminal_error_m, m.rms_error_m, m.control_energy, m.steady_state_error_m, m.peak_error_m}) {
    if (!std::isfinite(v)) {
      reason = "non-finite metrics (the state left the floating-point range)";
      return RunStatus::diverged;
    }
  }
  if (c.diverged_above_m && m.terminal_error_m > *c.diverged_above_m) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "terminal error %.6g m above --diverged-above %.6g m", m.terminal_error_m,
                  *c.diverged_above_m);
    reason = buf;
    return RunStatus::diverged;
  }
  if (r.saturated_steps > 0) {
    reason = std::to_string(r.saturated_steps) + " firmware steps saturated";
    return RunStatus::saturated;
  }
  return RunStatus::ok;
}

}  // namespace

CampaignInterrupted::CampaignInterrupted(int signal_number_in, std::size_t runs_done_in, std::size_t runs_in_shard_in)
    : std::runtime_error("interrupted by signal " + std::to_string(signal_number_in) + " after " +
                         std::to_string(runs_done_in) + " of " + std::to_string(runs_in_shard_in) + " runs"),
      signal_number(signal_number_in),
      runs_done(runs_done_in),
      runs_in_shard(runs_in_shard_in) {}

std::vector<RunRow> run_campaign(const mission::Mission& mission, const CampaignOptions& o) {
  const Campaign& c = o.campaign;
  std::vector<PreparedMethod> prepared;
  std::string tables_sha256;  // over the link: what the peer must fly
  if (o.hil) {
    tables_sha256 = own_tables_sha256(mission);
  } else {
    for (const Method m : c.methods) prepared.push_back(prepare_method(mission, m, o.module));
  }
  std::vector<long> runs;
  for (long i = o.shard.index; i < c.runs; i += o.shard.count) runs.push_back(i);
  const std::size_t nm = c.methods.size();
  const int dimension = mission.plant.model == mission::PlantModel::explicit_matrices ? 0 : mission.plant.dimension;
  // The guidance every run follows (dispersed_scenario): solved once, on the nominal mission.
  const Scenario nominal = build_scenario(mission);
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  const auto stop_requested = [&o, &done, &runs] {
    const int signal_number = o.stop != nullptr ? o.stop->load() : 0;
    if (signal_number != 0) {
      if (o.progress) std::fprintf(stderr, "\n");
      throw CampaignInterrupted(signal_number, done.load(), runs.size());
    }
  };
  // Run j of the shard, one row a method.
  const auto fly_run = [&](std::size_t j) {
    stop_requested();
    const long run = runs[j];
    const Dispersion d = draw_dispersion(mission.montecarlo, dimension, c.seed, static_cast<std::uint64_t>(run));
    std::optional<mission::Mission> dm;
    std::optional<Scenario> sc;
    std::string setup_error;
    try {
      dm.emplace(dispersed_mission(mission, d));
      sc.emplace(dispersed_scenario(*dm, d, nominal));
    } catch (const std::exception& e) {
      setup_error = e.what();
    }
    std::vector<RunRow> out(nm);
    for (std::size_t k = 0; k < nm; ++k) {
      RunRow& r = out[k];
      r.run = run;
      r.method = c.methods[k];
      r.dispersion = d;
      if (!setup_error.empty()) {
        r.status = RunStatus::failed;
        r.reason = setup_error;
        continue;
      }
      try {
        // q31 in process: the signals against the declared ranges (fixed_point.hpp), maxima only, no trace.
        std::optional<FixedPointWatch> watch;
        StepObserver observer;
        if (!o.hil && c.arithmetic == mission::Arithmetic::q31 && c.methods[k] != Method::open_loop) {
          watch.emplace(*sc, mission.firmware);
          observer = [&watch](const StepSignals& signals) { (*watch)(signals); };
        }
        const MethodResult res = o.hil ? fly_hil(*sc, mission, c.methods[k], c.arithmetic, tables_sha256, *o.hil).result
                                       : fly_method(*sc, prepared[k], c.arithmetic, {}, observer);
        if (watch) r.ranges_hold = watch->result(res.firmware_counters).ranges_hold();
        r.metrics = res.metrics;
        r.saturated_steps = res.saturated_steps;
        r.status = classify(res, c, r.reason);
      } catch (const HilLinkError& e) {
        r.status = RunStatus::link_lost;
        r.reason = e.what();
      } catch (const std::exception& e) {
        r.status = RunStatus::failed;
        r.reason = e.what();
      }
    }
    const std::size_t n_done = ++done;
    if (o.progress) {
      const std::lock_guard<std::mutex> lock(progress_mutex);
      std::fprintf(stderr, "\rhostsim montecarlo: %zu/%zu runs", n_done, runs.size());
      if (n_done == runs.size()) std::fprintf(stderr, "\n");
    }
    return out;
  };
  std::vector<RunRow> rows;
  rows.reserve(runs.size() * nm);
  for (std::vector<RunRow>& of_run : detail::run_indexed(runs.size(), o.jobs, fly_run)) {
    for (RunRow& r : of_run) {
      // The reasons as runs.csv holds them, so that statistics.json says the same after a merge of shards.
      r.reason = detail::csv_reason(std::move(r.reason));
      rows.push_back(std::move(r));
    }
  }
  stop_requested();  // a signal during the last runs: still interrupted, nothing written
  return rows;
}

std::string campaign_json(const Campaign& c, const Shard& shard) {
  nlohmann::ordered_json j = c;
  j["shard"] = shard;
  return j.dump(2) + "\n";
}

mission::OutputFiles campaign_files(const Campaign& c, const Shard& shard, const std::vector<RunRow>& rows) {
  return {{kCampaignFileNames[0], detail::runs_csv(rows)},
          {kCampaignFileNames[1], detail::statistics_json(c, rows)},
          {kCampaignFileNames[2], campaign_json(c, shard)}};
}

}  // namespace srpctl::hostsim
