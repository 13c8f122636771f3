// Monte Carlo campaigns, shards and their merge (montecarlo.hpp).
#include "srpctl/hostsim/montecarlo.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "srpctl/hostsim/output.hpp"
#include "srpctl/hostsim/random.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/mission/atomic_file.hpp"

namespace srpctl::hostsim {
namespace {

using Json = nlohmann::ordered_json;

void put(std::string& out, double v) { append_number(out, v); }

template <typename Int>
void put_int(std::string& out, Int v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

// The CSV's reason field: no separators inside.
std::string clean(std::string s) {
  for (char& c : s)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = ';';
  return s;
}

constexpr const char* kMetricNames[] = {"terminal_error_m", "rms_error_m", "control_energy", "settling_time_s",
                                        "steady_state_error_m", "peak_error_m"};

std::optional<double> metric(const Metrics& m, std::size_t i) {
  switch (i) {
    case 0: return m.terminal_error_m;
    case 1: return m.rms_error_m;
    case 2: return m.control_energy;
    case 3: return m.settling_time_s;
    case 4: return m.steady_state_error_m;
    default: return m.peak_error_m;
  }
}

const char* kHeader =
    "run,method,status,reason,dr_x_m,dr_y_m,dr_z_m,dv_x_m_s,dv_y_m_s,dv_z_m_s,srp_area_factor,srp_mass_factor,"
    "srp_reflectivity_factor,srp_incidence_offset_rad,sensor_noise_factor,sensor_bias_x_m,sensor_bias_y_m,"
    "sensor_bias_z_m,thrust_scale,thrust_misalignment_rad,sensor_seed,terminal_error_m,rms_error_m,control_energy,"
    "settling_time_s,steady_state_error_m,peak_error_m,saturated_steps\n";

std::string runs_csv(const std::vector<RunRow>& rows) {
  std::string out = kHeader;
  for (const RunRow& r : rows) {
    put_int(out, r.run);
    out += ',';
    out += to_string(r.method);
    out += ',';
    out += to_string(r.status);
    out += ',';
    out += clean(r.reason);
    const Dispersion& d = r.dispersion;
    for (const double v : {d.dr_m[0], d.dr_m[1], d.dr_m[2], d.dv_m_s[0], d.dv_m_s[1], d.dv_m_s[2], d.area_factor,
                           d.mass_factor, d.reflectivity_factor, d.incidence_rad, d.noise_factor, d.bias_m[0],
                           d.bias_m[1], d.bias_m[2], d.thrust_scale, d.thrust_misalignment_rad}) {
      out += ',';
      put(out, v);
    }
    out += ',';
    put_int(out, d.sensor_seed);
    for (std::size_t i = 0; i < std::size(kMetricNames); ++i) {
      out += ',';
      // Empty: failed run, or never settles.
      if (r.metrics)
        if (const auto v = metric(*r.metrics, i)) put(out, *v);
    }
    out += ',';
    put_int(out, r.saturated_steps);
    out += '\n';
  }
  return out;
}

// Percentile p of sorted values, linear between closest ranks: rank (n - 1) p / 100 (numpy's default).
double percentile(const std::vector<double>& sorted, double p) {
  const double rank = static_cast<double>(sorted.size() - 1) * p / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double f = rank - static_cast<double>(lo);
  return sorted[lo] + f * (sorted[hi] - sorted[lo]);
}

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json campaign_json(const Campaign& c) {
  Json j;
  j["mission_sha256"] = c.mission_sha256;
  j["seed"] = c.seed;
  j["runs"] = c.runs;
  j["methods"] = Json::array();
  for (const Method m : c.methods) j["methods"].push_back(to_string(m));
  j["arithmetic"] = std::string(mission::to_string(c.arithmetic));
  j["diverged_above_m"] = c.diverged_above_m ? Json(*c.diverged_above_m) : Json(nullptr);
  j["firmware"] = c.firmware;
  return j;
}

std::string statistics_json(const Campaign& c, const std::vector<RunRow>& rows) {
  Json out;
  out["campaign"] = campaign_json(c);
  out["runs_in_file"] = rows.size() / std::max<std::size_t>(1, c.methods.size());
  Json methods;
  for (const Method m : c.methods) {
    Json jm;
    std::map<std::string, long> counts{{"ok", 0}, {"saturated", 0}, {"diverged", 0}, {"link_lost", 0}, {"failed", 0}};
    Json failed = Json::array(), diverged = Json::array(), saturated = Json::array(), link_lost = Json::array();
    std::vector<const RunRow*> mine;
    for (const RunRow& r : rows) {
      if (r.method != m) continue;
      mine.push_back(&r);
      ++counts[to_string(r.status)];
      if (r.status == RunStatus::failed) failed.push_back(Json{{"run", r.run}, {"reason", r.reason}});
      if (r.status == RunStatus::diverged) diverged.push_back(Json{{"run", r.run}, {"reason", r.reason}});
      if (r.status == RunStatus::saturated) saturated.push_back(r.run);
      if (r.status == RunStatus::link_lost) link_lost.push_back(Json{{"run", r.run}, {"reason", r.reason}});
    }
    jm["runs"] = mine.size();
    Json jc;
    for (const auto* s : {"ok", "saturated", "diverged", "link_lost", "failed"}) jc[s] = counts[s];
    jm["status"] = jc;
    jm["failed"] = failed;
    jm["link_lost"] = link_lost;
    jm["diverged"] = diverged;
    jm["saturated"] = saturated;
    Json jmetrics;
    for (std::size_t i = 0; i < std::size(kMetricNames); ++i) {
      std::vector<double> v;
      long worst_run = -1;
      double worst = -std::numeric_limits<double>::infinity();
      long missing = 0;
      for (const RunRow* r : mine) {
        const std::optional<double> x = r->metrics ? metric(*r->metrics, i) : std::nullopt;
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
      jmetrics[kMetricNames[i]] = s;
    }
    jm["metrics"] = jmetrics;
    methods[to_string(m)] = jm;
  }
  out["methods"] = methods;
  return out.dump(2) + "\n";
}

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

// ---- reading shards back ----

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::invalid_argument(file.string() + ": cannot read");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (const char ch : line) {
    if (ch == ',') {
      out.emplace_back();
    } else {
      out.back() += ch;
    }
  }
  return out;
}

double parse_double(const std::string& s, const std::string& where) {
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) throw std::invalid_argument(where + ": not a number: \"" + s + "\"");
  return v;
}

template <typename Int>
Int parse_int(const std::string& s, const std::string& where) {
  Int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) throw std::invalid_argument(where + ": not an integer: \"" + s + "\"");
  return v;
}

std::optional<RunStatus> parse_status(const std::string& s) {
  for (const RunStatus st : {RunStatus::ok, RunStatus::saturated, RunStatus::diverged, RunStatus::link_lost, RunStatus::failed})
    if (s == to_string(st)) return st;
  return std::nullopt;
}

std::vector<RunRow> parse_runs_csv(const std::string& text, const std::filesystem::path& file) {
  std::vector<RunRow> rows;
  std::istringstream in(text);
  std::string line;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = file.string() + ":" + std::to_string(line_no);
    if (line_no == 1) {
      if (line + "\n" != kHeader) throw std::invalid_argument(where + ": not a hostsim montecarlo runs.csv header");
      continue;
    }
    const std::vector<std::string> f = split(line);
    if (f.size() != 28) throw std::invalid_argument(where + ": expected 28 fields, got " + std::to_string(f.size()));
    RunRow r;
    r.run = parse_int<long>(f[0], where);
    const auto m = parse_method(f[1]);
    if (!m) throw std::invalid_argument(where + ": unknown method \"" + f[1] + "\"");
    r.method = *m;
    const auto st = parse_status(f[2]);
    if (!st) throw std::invalid_argument(where + ": unknown status \"" + f[2] + "\"");
    r.status = *st;
    r.reason = f[3];
    double d[16];
    for (int i = 0; i < 16; ++i) d[i] = parse_double(f[static_cast<std::size_t>(4 + i)], where);
    Dispersion& x = r.dispersion;
    x.dr_m = {d[0], d[1], d[2]};
    x.dv_m_s = {d[3], d[4], d[5]};
    x.area_factor = d[6];
    x.mass_factor = d[7];
    x.reflectivity_factor = d[8];
    x.incidence_rad = d[9];
    x.noise_factor = d[10];
    x.bias_m = {d[11], d[12], d[13]};
    x.thrust_scale = d[14];
    x.thrust_misalignment_rad = d[15];
    x.sensor_seed = parse_int<std::uint64_t>(f[20], where);
    if (r.status != RunStatus::failed && r.status != RunStatus::link_lost) {  // those rows have no metrics
      Metrics mt;
      mt.terminal_error_m = parse_double(f[21], where);
      mt.rms_error_m = parse_double(f[22], where);
      mt.control_energy = parse_double(f[23], where);
      if (!f[24].empty()) mt.settling_time_s = parse_double(f[24], where);
      mt.steady_state_error_m = parse_double(f[25], where);
      mt.peak_error_m = parse_double(f[26], where);
      r.metrics = mt;
    }
    r.saturated_steps = parse_int<std::uint32_t>(f[27], where);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t run_index) {
  std::uint64_t a = campaign_seed;
  std::uint64_t b = splitmix64(a) ^ (run_index * 0xD1B54A32D192ED03ULL);
  return splitmix64(b);
}

Dispersion draw_dispersion(const mission::MonteCarloSection& mc, int dimension, std::uint64_t campaign_seed,
                           std::uint64_t run_index) {
  Random rng(run_seed(campaign_seed, run_index));
  Dispersion d;
  for (double& v : d.dr_m) v = mc.injection_position_sigma_m * rng.normal();
  for (double& v : d.dv_m_s) v = mc.injection_velocity_sigma_m_s * rng.normal();
  d.area_factor = 1.0 + mc.srp_area_sigma * rng.normal();
  d.mass_factor = 1.0 + mc.srp_mass_sigma * rng.normal();
  d.reflectivity_factor = 1.0 + mc.srp_reflectivity_sigma * rng.normal();
  d.incidence_rad = mc.srp_incidence_sigma_rad * rng.normal();
  d.noise_factor = 1.0 + mc.sensor_noise_sigma * rng.normal();
  for (double& v : d.bias_m) v = mc.sensor_bias_sigma_m * rng.normal();
  d.thrust_scale = 1.0 + mc.thrust_scale_sigma * rng.normal();
  d.thrust_misalignment_rad = mc.thrust_misalignment_sigma_rad * rng.normal();
  d.sensor_seed = rng.next_u64();
  if (dimension == 2) d.dr_m[2] = d.dv_m_s[2] = d.bias_m[2] = 0.0;
  // -0.0 from 0 * negative normal prints as "-0": write the nominal zero.
  for (auto* a : {&d.dr_m, &d.dv_m_s, &d.bias_m})
    for (double& v : *a) v += 0.0;
  d.incidence_rad += 0.0;
  d.thrust_misalignment_rad += 0.0;
  return d;
}

mission::Mission dispersed_mission(const mission::Mission& nominal, const Dispersion& d) {
  mission::Mission m = nominal;
  const auto positive = [](double f, const char* what) {
    if (!(f > 0.0)) throw std::invalid_argument(std::string("dispersed ") + what + " factor " + std::to_string(f) + " is not positive");
  };
  const bool physical = m.plant.model != mission::PlantModel::explicit_matrices;
  if (physical) {
    for (Eigen::Index i = 0; i < m.scenario.injection_position_error_m.size() && i < 3; ++i) {
      m.scenario.injection_position_error_m(i) += d.dr_m[static_cast<std::size_t>(i)];
      m.scenario.injection_velocity_error_m_s(i) += d.dv_m_s[static_cast<std::size_t>(i)];
    }
  }
  if (m.srp) {
    mission::SrpSection& s = *m.srp;
    positive(d.area_factor, "SRP area");
    positive(d.mass_factor, "SRP mass");
    switch (s.model) {
      case mission::SrpModel::constant: {
        // a = w (A/m) C_R: scaled by area·reflectivity/mass, its direction turned by the incidence offset.
        const double scale = d.area_factor * d.reflectivity_factor / d.mass_factor;
        if (!(scale >= 0.0)) throw std::invalid_argument("dispersed SRP reflectivity factor is negative");
        Eigen::VectorXd& a = s.constant_acceleration_m_s2;
        if (physical && a.size() >= 2) {
          const double c = std::cos(d.incidence_rad), sn = std::sin(d.incidence_rad);
          const double ax = a(0), ay = a(1);
          a(0) = c * ax - sn * ay;
          a(1) = sn * ax + c * ay;
        }
        a *= scale;
        break;
      }
      case mission::SrpModel::cannonball:
        s.area_m2 *= d.area_factor;
        s.mass_kg *= d.mass_factor;
        s.cr *= d.reflectivity_factor;
        if (!(s.cr >= 1.0 && s.cr <= 2.0))
          throw std::invalid_argument("dispersed cr " + std::to_string(s.cr) + " outside [1, 2]");
        break;
      case mission::SrpModel::flat_plate:
        s.area_m2 *= d.area_factor;
        s.mass_kg *= d.mass_factor;
        s.reflectivity *= d.reflectivity_factor;
        s.incidence_rad += d.incidence_rad;
        if (!(s.reflectivity >= 0.0 && s.reflectivity + s.diffuse <= 1.0))
          throw std::invalid_argument("dispersed reflectivity " + std::to_string(s.reflectivity) +
                                      " outside [0, 1 - diffuse]");
        break;
    }
  }
  if (!(d.noise_factor >= 0.0)) throw std::invalid_argument("dispersed sensor noise factor is negative");
  m.sensors.position_noise_m *= d.noise_factor;
  for (Eigen::Index i = 0; i < m.sensors.bias_m.size() && i < 3; ++i)
    m.sensors.bias_m(i) += d.bias_m[static_cast<std::size_t>(i)];
  m.sensors.seed = d.sensor_seed;
  return m;
}

Scenario dispersed_scenario(const mission::Mission& dispersed, const Dispersion& d) {
  Scenario sc = build_scenario(dispersed);
  sc.record_trace = false;  // metrics only
  if (d.thrust_scale != 1.0 || d.thrust_misalignment_rad != 0.0) {
    const double ct = std::cos(d.thrust_misalignment_rad), st = std::sin(d.thrust_misalignment_rad);
    Eigen::Matrix3d map = Eigen::Matrix3d::Identity();
    // A rotation about z (the orbit normal of planar missions); explicit plants: the scale only.
    if (sc.physical) map.topLeftCorner<2, 2>() << ct, -st, st, ct;
    sc.thrust_map = d.thrust_scale * map;
  }
  return sc;
}

const char* to_string(RunStatus status) {
  switch (status) {
    case RunStatus::ok: return "ok";
    case RunStatus::saturated: return "saturated";
    case RunStatus::diverged: return "diverged";
    case RunStatus::link_lost: return "link_lost";
    case RunStatus::failed: return "failed";
  }
  return "?";
}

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
  std::vector<RunRow> rows(runs.size() * nm);
  const int dimension = mission.plant.model == mission::PlantModel::explicit_matrices ? 0 : mission.plant.dimension;
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  const auto worker = [&]() {
    for (std::size_t j = next++; j < runs.size(); j = next++) {
      const long run = runs[j];
      const Dispersion d = draw_dispersion(mission.montecarlo, dimension, c.seed, static_cast<std::uint64_t>(run));
      std::optional<mission::Mission> dm;
      std::optional<Scenario> sc;
      std::string setup_error;
      try {
        dm.emplace(dispersed_mission(mission, d));
        sc.emplace(dispersed_scenario(*dm, d));
      } catch (const std::exception& e) {
        setup_error = e.what();
      }
      for (std::size_t k = 0; k < nm; ++k) {
        RunRow& r = rows[j * nm + k];
        r.run = run;
        r.method = c.methods[k];
        r.dispersion = d;
        if (!setup_error.empty()) {
          r.status = RunStatus::failed;
          r.reason = setup_error;
          continue;
        }
        try {
          const MethodResult res = o.hil ? fly_hil(*sc, mission, c.methods[k], c.arithmetic, tables_sha256, *o.hil).result
                                         : fly_method(*sc, prepared[k], c.arithmetic);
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
    }
  };
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(1, runs.size()))));
  std::vector<std::thread> threads;
  for (int t = 1; t < jobs; ++t) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  for (RunRow& r : rows) r.reason = clean(r.reason);
  return rows;
}

std::vector<std::pair<std::string, std::string>> campaign_files(const Campaign& c, const Shard& shard,
                                                                const std::vector<RunRow>& rows) {
  Json j = campaign_json(c);
  j["shard"] = {shard.index, shard.count};
  return {{"runs.csv", runs_csv(rows)}, {"statistics.json", statistics_json(c, rows)}, {"campaign.json", j.dump(2) + "\n"}};
}

std::vector<std::pair<std::string, std::string>> merge_shards(const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw std::invalid_argument("no shard directories given");
  std::optional<Json> first;
  std::filesystem::path first_dir;
  Campaign c;
  std::vector<bool> seen;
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
    const Json shard = j["shard"];
    j.erase("shard");
    long k = 0, count = 0;
    try {
      k = shard[0].get<long>();
      count = shard[1].get<long>();
    } catch (const nlohmann::json::exception&) {
      throw std::invalid_argument(cf.string() + ": shard: expected [K, M] integers");
    }
    if (!first) {
      first = j;
      first_dir = dir;
      try {
        c.mission_sha256 = j.at("mission_sha256").get<std::string>();
        c.seed = j.at("seed").get<std::uint64_t>();
        c.runs = j.at("runs").get<long>();
        for (const auto& m : j.at("methods")) {
          const auto pm = parse_method(m.get<std::string>());
          if (!pm) throw std::invalid_argument(cf.string() + ": unknown method " + m.dump());
          c.methods.push_back(*pm);
        }
        const std::string a = j.at("arithmetic").get<std::string>();
        c.arithmetic = mission::parse_keyword<mission::Arithmetic>(a, cf.string() + ": malformed campaign: arithmetic");
        if (!j.at("diverged_above_m").is_null()) c.diverged_above_m = j.at("diverged_above_m").get<double>();
        c.firmware = j.at("firmware").get<std::string>();
      } catch (const nlohmann::json::exception& e) {
        throw std::invalid_argument(cf.string() + ": malformed campaign: " + e.what());
      }
      seen.assign(static_cast<std::size_t>(count > 0 ? count : 0), false);
    } else if (j != *first) {
      throw std::invalid_argument(cf.string() + ": a different campaign from " + (first_dir / "campaign.json").string() +
                                  " (mission sha256, seed, runs, methods, arithmetic, --diverged-above or firmware differ): " +
                                  j.dump() + " vs " + first->dump());
    }
    if (count < 1 || k < 0 || k >= count || static_cast<std::size_t>(count) != seen.size())
      throw std::invalid_argument(cf.string() + ": shard [" + std::to_string(k) + ", " + std::to_string(count) +
                                  "] does not belong to a split into " + std::to_string(seen.size()) + " shards");
    if (seen[static_cast<std::size_t>(k)])
      throw std::invalid_argument(cf.string() + ": shard " + std::to_string(k) + "/" + std::to_string(count) + " given twice");
    seen[static_cast<std::size_t>(k)] = true;
    const std::filesystem::path rf = dir / "runs.csv";
    std::vector<RunRow> part = parse_runs_csv(read_text(rf), rf);
    for (const RunRow& r : part)
      if (r.run % count != k || r.run >= c.runs)
        throw std::invalid_argument(rf.string() + ": run " + std::to_string(r.run) + " does not belong to shard " +
                                    std::to_string(k) + "/" + std::to_string(count));
    rows.insert(rows.end(), part.begin(), part.end());
  }
  for (std::size_t k = 0; k < seen.size(); ++k)
    if (!seen[k]) throw std::invalid_argument("shard " + std::to_string(k) + "/" + std::to_string(seen.size()) + " is missing");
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

void write_files_atomically(const std::filesystem::path& dir, const std::vector<std::pair<std::string, std::string>>& files) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> staged;
  try {
    for (const auto& [name, text] : files) {
      staged.push_back(dir / ("." + name + ".hostsim-staged"));
      mission::write_file_atomically(staged.back(), text);
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& path : staged) std::filesystem::remove(path, ignored);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) std::filesystem::rename(staged[i], dir / files[i].first);
}

}  // namespace srpctl::hostsim
