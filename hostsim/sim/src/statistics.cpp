// statistics.json of a campaign (statistics.hpp).
#include "statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "campaign_json.hpp"
#include "run_metrics.hpp"

namespace srpctl::hostsim::detail {
namespace {

using Json = nlohmann::ordered_json;

// Percentile p of sorted values, linear between closest ranks: rank (n - 1) p / 100 (numpy's default).
double percentile(const std::vector<double>& sorted, double p) {
  const double rank = static_cast<double>(sorted.size() - 1) * p / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double f = rank - static_cast<double>(lo);
  return sorted[lo] + f * (sorted[hi] - sorted[lo]);
}

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

}  // namespace

std::string statistics_json(const Campaign& c, const std::vector<RunRow>& rows) {
  Json out;
  out["campaign"] = c;
  out["runs_in_file"] = rows.size() / std::max<std::size_t>(1, c.methods.size());
  Json methods;
  for (const Method m : c.methods) {
    Json jm;
    std::map<RunStatus, long> counts;
    Json failed = Json::array(), diverged = Json::array(), saturated = Json::array(), link_lost = Json::array();
    Json ranges_not_held = Json::array();
    long ranges_checked = 0;
    std::vector<const RunRow*> mine;
    for (const RunRow& r : rows) {
      if (r.method != m) continue;
      mine.push_back(&r);
      ++counts[r.status];
      if (r.status == RunStatus::failed) failed.push_back(Json{{"run", r.run}, {"reason", r.reason}});
      if (r.status == RunStatus::diverged) diverged.push_back(Json{{"run", r.run}, {"reason", r.reason}});
      if (r.status == RunStatus::saturated) saturated.push_back(r.run);
      if (r.status == RunStatus::link_lost) link_lost.push_back(Json{{"run", r.run}, {"reason", r.reason}});
      if (r.ranges_hold) {
        ++ranges_checked;
        if (!*r.ranges_hold) ranges_not_held.push_back(r.run);
      }
    }
    jm["runs"] = mine.size();
    Json jc;
    for (const RunStatusName& s : kRunStatusNames) jc[s.name] = counts[s.status];
    jm["status"] = jc;
    jm["failed"] = failed;
    jm["link_lost"] = link_lost;
    jm["diverged"] = diverged;
    jm["saturated"] = saturated;
    // q31 in process: the runs whose signals left a declared [firmware] range (runs.csv ranges_hold = 0).
    jm["ranges"] =
        Json{{"checked", ranges_checked}, {"not_held", ranges_not_held.size()}, {"runs_not_held", ranges_not_held}};
    Json jmetrics;
    for (const RunMetric& metric : kRunMetrics) {
      std::vector<double> v;
      long worst_run = -1;
      double worst = -std::numeric_limits<double>::infinity();
      long missing = 0;
      for (const RunRow* r : mine) {
        const std::optional<double> x = r->metrics ? metric.of(*r->metrics) : std::nullopt;
        if (!x || !std::isfinite(*x)) {
          ++missing;
          continue;
        }
        v.push_back(*x);
        if (*x > worst) {  // ties: the lowest run index (rows are in run order)
          worst = *x;
          worst_run = r->run;
        }
      }
      Json s;
      s["count"] = v.size();
      // Failed runs, non-finite values, and (settling_time_s) runs that never settle.
      s["missing"] = missing;
      if (v.empty()) {
        for (const auto* k : {"mean", "std", "p50", "p90", "p99", "three_sigma", "mean_plus_three_sigma", "worst"})
          s[k] = nullptr;
        s["worst_run"] = nullptr;
      } else {
        double sum = 0.0;
        for (const double x : v) sum += x;
        const double mean = sum / static_cast<double>(v.size());
        double ss = 0.0;
        for (const double x : v) ss += (x - mean) * (x - mean);
        // Sample standard deviation (n - 1); 0 for one value.
        const double sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        s["mean"] = number(mean);
        s["std"] = number(sd);
        s["p50"] = number(percentile(sorted, 50.0));
        s["p90"] = number(percentile(sorted, 90.0));
        s["p99"] = number(percentile(sorted, 99.0));
        s["three_sigma"] = number(3.0 * sd);
        s["mean_plus_three_sigma"] = number(mean + 3.0 * sd);
        s["worst"] = number(worst);
        s["worst_run"] = worst_run;
      }
      jmetrics[metric.name] = s;
    }
    jm["metrics"] = jmetrics;
    methods[to_string(m)] = jm;
  }
  out["methods"] = methods;
  return out.dump(2) + "\n";
}

}  // namespace srpctl::hostsim::detail
