// `hostsim merge` (merge_shards.hpp).
#include "srpctl/hostsim/merge_shards.hpp"

#include <algorithm>
#include <cstddef>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "campaign_json.hpp"
#include "runs_csv.hpp"
#include "srpctl/hostsim/montecarlo.hpp"

namespace srpctl::hostsim {
namespace {

using Json = nlohmann::ordered_json;

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument(file.string() + ": cannot read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

mission::OutputFiles merge_shards(const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw std::invalid_argument("no shard directories given");
  std::optional<Json> first;
  std::filesystem::path first_dir;
  Campaign c;
  // The shards given, of a split into `shards` (a set, not a flag per shard: a malformed count such as
  // 10^18 must not allocate its size; found by tests/fuzz/merge_fuzz.cpp).
  long shards = 0;
  std::set<long> seen;
  std::vector<RunRow> rows;
  for (const auto& dir : dirs) {
    const std::filesystem::path cf = dir / "campaign.json";
    Json j;
    try {
      j = Json::parse(read_text(cf));
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument(cf.string() + ": not JSON: " + e.what());
    }
    if (!j.contains("shard") || !j["shard"].is_array() || j["shard"].size() != 2)
      throw std::invalid_argument(cf.string() + ": no shard [K, M]: not a hostsim montecarlo output");
    Shard shard;
    try {
      shard = j["shard"].get<Shard>();
    } catch (const nlohmann::json::exception&) {
      throw std::invalid_argument(cf.string() + ": shard: expected [K, M] integers");
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument(cf.string() + ": shard: expected [K, M] integers");
    }
    j.erase("shard");
    const long k = shard.index, count = shard.count;
    if (!first) {
      first = j;
      first_dir = dir;
      try {
        c = j.get<Campaign>();
      } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(cf.string() + ": malformed campaign: " + e.what());
      } catch (const std::invalid_argument& e) {  // an unknown method or arithmetic
        throw std::invalid_argument(cf.string() + ": " + e.what());
      }
      shards = count > 0 ? count : 0;
    } else if (j != *first) {
      throw std::invalid_argument(
          cf.string() + ": a different campaign from " + (first_dir / "campaign.json").string() +
          " (mission sha256, seed, runs, methods, arithmetic, --diverged-above or firmware differ): " + j.dump() +
          " vs " + first->dump());
    }
    if (count < 1 || k < 0 || k >= count || count != shards)
      throw std::invalid_argument(cf.string() + ": shard [" + std::to_string(k) + ", " + std::to_string(count) +
                                  "] does not belong to a split into " + std::to_string(shards) + " shards");
    if (seen.count(k) != 0)
      throw std::invalid_argument(cf.string() + ": shard " + std::to_string(k) + "/" + std::to_string(count) +
                                  " given twice");
    seen.insert(k);
    const std::filesystem::path rf = dir / "runs.csv";
    std::vector<RunRow> part = detail::parse_runs_csv(read_text(rf), rf);
    for (const RunRow& r : part)
      if (r.run % count != k || r.run >= c.runs)
        throw std::invalid_argument(rf.string() + ": run " + std::to_string(r.run) + " does not belong to shard " +
                                    std::to_string(k) + "/" + std::to_string(count));
    rows.insert(rows.end(), part.begin(), part.end());
  }
  for (long k = 0; k < shards; ++k)  // ends at the first missing one: at most dirs.size() + 1 steps
    if (seen.count(k) == 0)
      throw std::invalid_argument("shard " + std::to_string(k) + "/" + std::to_string(shards) + " is missing");
  std::map<Method, std::size_t> order;
  for (std::size_t i = 0; i < c.methods.size(); ++i) order[c.methods[i]] = i;
  std::stable_sort(rows.begin(), rows.end(), [&](const RunRow& a, const RunRow& b) {
    return a.run != b.run ? a.run < b.run : order[a.method] < order[b.method];
  });
  if (rows.size() != static_cast<std::size_t>(c.runs) * c.methods.size())
    throw std::invalid_argument("the shards hold " + std::to_string(rows.size()) + " rows; the campaign has " +
                                std::to_string(static_cast<std::size_t>(c.runs) * c.methods.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (rows[i].run != static_cast<long>(i / c.methods.size()) || rows[i].method != c.methods[i % c.methods.size()])
      throw std::invalid_argument("run " + std::to_string(rows[i].run) + " " + to_string(rows[i].method) +
                                  ": repeated or missing in the shards");
  return campaign_files(c, Shard{0, 1}, rows);
}

void check_output_directory(const std::filesystem::path& dir, const std::string& expected_campaign_json) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return;  // created by the writer (or it names the failure)
  const std::string how = "; remove " + dir.string() + " (or choose another --out) and run again";
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    for (const char* file : kCampaignFileNames)
      if (name.rfind("." + std::string(file) + ".tmp.", 0) == 0)
        throw OutputDirectoryRefused(entry.path().string() +
                                     ": a temporary file left by a writer that was killed while writing its "
                                     "outputs (or one still writing there): the directory is incomplete" +
                                     how);
  }
  const std::filesystem::path cf = dir / "campaign.json";
  if (!std::filesystem::exists(cf)) {
    for (const char* file : kCampaignFileNames)
      if (std::filesystem::exists(dir / file))
        throw OutputDirectoryRefused((dir / file).string() + " without a campaign.json: not a complete campaign" + how);
    return;
  }
  nlohmann::json found;
  try {
    found = nlohmann::json::parse(read_text(cf));
  } catch (const nlohmann::json::exception& e) {
    throw OutputDirectoryRefused(cf.string() + ": not JSON (" + e.what() + "): not a campaign" + how);
  }
  const nlohmann::json expected = nlohmann::json::parse(expected_campaign_json);
  if (found == expected) return;
  std::string differs;
  for (const auto& item : expected.items())
    if (!found.is_object() || !found.contains(item.key()) || found[item.key()] != item.value())
      differs += (differs.empty() ? "" : ", ") + item.key();
  throw OutputDirectoryRefused(cf.string() + ": holds another campaign (" +
                               (differs.empty() ? std::string("other fields") : differs) + " differ: " + found.dump() +
                               " here, " + expected.dump() + " now)" + how);
}

}  // namespace srpctl::hostsim
