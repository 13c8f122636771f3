// CSV, metrics.json and the summary table (output.hpp).
#include "srpctl/hostsim/output.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <optional>

#include "number_format.hpp"
#include "run_metrics.hpp"

namespace srpctl::hostsim {

using detail::kMaxField;
using detail::put;

namespace {

std::vector<std::string> state_names(const Scenario& s, const std::string& prefix_pos, const std::string& hat) {
  std::vector<std::string> names;
  if (s.physical) {
    const char* axes[] = {"x", "y", "z"};
    for (int i = 0; i < s.dimension; ++i) names.push_back(prefix_pos + axes[i] + hat + "_m");
    for (int i = 0; i < s.dimension; ++i) names.push_back(prefix_pos + "v" + axes[i] + hat + "_m_s");
  } else {
    for (Eigen::Index i = 0; i < s.n; ++i) names.push_back(prefix_pos + "x" + std::to_string(i + 1) + hat + "_u");
  }
  return names;
}

std::vector<std::string> axis_names(const Scenario& s, Eigen::Index count, const std::string& prefix,
                                    const std::string& unit) {
  std::vector<std::string> names;
  const char* axes[] = {"x", "y", "z"};
  for (Eigen::Index i = 0; i < count; ++i)
    names.push_back(prefix + (s.physical && i < 3 ? std::string(axes[i]) : std::to_string(i + 1)) +
                    (s.physical ? unit : "_u"));
  return names;
}

}  // namespace

ReferenceTrack reference_track(const Scenario& s, const std::vector<double>& t_s) {
  ReferenceTrack track;
  if (!s.physical || s.hill) return track;  // the Hill frame's CSVs have no ref_* columns
  track.t_s = t_s;
  track.r_N_m.reserve(t_s.size());
  for (const double t : t_s) track.r_N_m.push_back(guidance_at(s, std::lround(t / s.sample_time_s)).r_N);
  return track;
}

void write_trace_csv(const Scenario& s, const MethodResult& r, const mission::ByteSink& sink,
                     const ReferenceTrack* track) {
  const Trace& tr = r.trace;
  std::vector<std::string> cols{"t_s"};
  for (const auto& c : state_names(s, "", "")) cols.push_back(c);
  if (tr.nz > 0) {
    for (const auto& c : state_names(s, "", "hat")) cols.push_back(c);
    for (const auto& c : axis_names(s, tr.nd, "dhat_", "_m_s2")) cols.push_back(c);
  }
  for (const auto& c : axis_names(s, tr.nu, "cmd_", "_m_s2")) cols.push_back(c);
  for (const auto& c : axis_names(s, tr.nu, "u", "_m_s2")) cols.push_back(c);
  if (tr.full_state) {
    for (const auto& c : state_names(s, "meas_", "")) cols.push_back(c);
  } else {
    for (const auto& c : axis_names(s, tr.ny, "meas_", "_m")) cols.push_back(c);
  }
  for (const char* c : {"valid", "used", "rejection", "degraded", "saturated"}) cols.emplace_back(c);
  // Physical plants: the reference arc itself (absolute position = reference + deviation). Not in the Hill
  // frame (clohessy-wiltshire), whose deviation is not along the inertial axes of the arc's position.
  const bool reference_columns = s.physical && !s.hill;
  const char* ref_axes[] = {"ref_x_m", "ref_y_m", "ref_z_m"};
  if (reference_columns)
    for (int i = 0; i < s.dimension; ++i) cols.emplace_back(ref_axes[i]);
  std::string header;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i != 0) header += ',';
    header += cols[i];
  }
  header += '\n';
  sink(header);
  // The rows are formatted into one buffer, handed on whenever less than a longest row is left: large
  // writes, and no fresh memory to fault in for each file (the CSVs are most of hostsim run's time).
  const std::size_t row_capacity = cols.size() * (kMaxField + 1);
  std::vector<char> buffer(std::max<std::size_t>(std::size_t{1} << 18, 2 * row_capacity));
  char* const begin = buffer.data();
  char* const flush_at = begin + buffer.size() - row_capacity;
  char* p = begin;
  for (long k = 0; k < tr.rows; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    const auto group = [&](const std::vector<double>& v, Eigen::Index width) {
      for (Eigen::Index i = 0; i < width; ++i) {
        *p++ = ',';
        p = put(p, v[static_cast<std::size_t>(k * width + i)]);
      }
    };
    p = put(p, tr.t[ku]);
    group(tr.x, tr.n);
    group(tr.z, tr.nz);
    group(tr.command, tr.nu);
    group(tr.u, tr.nu);
    group(tr.y, tr.ny);
    for (const unsigned v : {unsigned{tr.valid[ku]}, unsigned{tr.used[ku]}, unsigned{tr.rejection[ku]},
                             unsigned{tr.degraded[ku]}, unsigned{tr.saturated[ku]}}) {
      *p++ = ',';
      p = put(p, v);
    }
    if (reference_columns) {
      const bool tracked = track != nullptr && ku < track->t_s.size() && track->t_s[ku] == tr.t[ku];
      const Eigen::Vector3d ref =
          tracked ? track->r_N_m[ku] : guidance_at(s, std::lround(tr.t[ku] / s.sample_time_s)).r_N;
      for (int i = 0; i < s.dimension; ++i) {
        *p++ = ',';
        p = put(p, ref(i));
      }
    }
    *p++ = '\n';
    if (p > flush_at) {
      sink(std::string_view(begin, static_cast<std::size_t>(p - begin)));
      p = begin;
    }
  }
  sink(std::string_view(begin, static_cast<std::size_t>(p - begin)));
}

std::string trace_csv(const Scenario& s, const MethodResult& r) {
  std::string out;
  write_trace_csv(s, r, [&out](std::string_view bytes) { out.append(bytes); });
  return out;
}

namespace {

// metrics.json "fixed_point" (fixed_point.hpp), the differences keyed by the CSV's column names.
nlohmann::ordered_json fixed_point_json(const Scenario& s, const Trace& tr, const FixedPointReport& f) {
  nlohmann::ordered_json j;
  const auto number = [](double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); };
  const auto keyed = [&](const std::vector<std::string>& names, const std::vector<double>& values) {
    nlohmann::ordered_json o = nlohmann::ordered_json::object();
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) o[names[i]] = number(values[i]);
    return o;
  };
  const std::vector<std::string> command = axis_names(s, tr.nu, "cmd_", "_m_s2");
  std::vector<std::string> estimate = state_names(s, "", "hat");
  for (const auto& c : axis_names(s, tr.nd, "dhat_", "_m_s2")) estimate.push_back(c);
  // The keys both comparisons have; the true state only in the closed loop's.
  const auto commanded = [&](nlohmann::ordered_json& o, const ReferenceDifference& d) {
    o["max_command_difference_m_s2"] = number(d.max_command);
    o["max_command_difference_of_limit"] =
        d.max_command_of_limit ? number(*d.max_command_of_limit) : nlohmann::ordered_json();
    o["command_difference"] = keyed(command, d.command);
  };
  j["reference"] = std::string(mission::to_string(f.reference));
  commanded(j, f.difference);
  j["max_state_difference"] = keyed(state_names(s, "", ""), f.difference.state);
  j["max_estimate_difference"] = keyed(estimate, f.difference.estimate);
  nlohmann::ordered_json same_input;
  commanded(same_input, f.same_input);
  same_input["max_estimate_difference"] = keyed(estimate, f.same_input.estimate);
  j["same_input"] = same_input;
  nlohmann::ordered_json signals = nlohmann::ordered_json::array();
  if (f.check) {
    for (const FixedPointSignal& x : f.check->signals) {
      signals.push_back({{"key", x.key},
                         {"axis", x.axis},
                         {"signal", x.signal},
                         {"unit", x.unit},
                         {"max_abs", number(x.max_abs)},
                         {"t_s", number(x.t_s)},
                         {"declared", x.declared ? number(*x.declared) : nlohmann::ordered_json()},
                         {"limit", x.declared ? number(x.limit) : nlohmann::ordered_json()},
                         {"holds", x.holds()},
                         {"samples_at_limit", x.samples_at_limit}});
    }
  }
  j["signals"] = signals;
  if (f.check) {
    j["firmware_range"] = {{"range_exceeded_steps", f.check->range_exceeded_steps},
                           {"estimate_range_steps", f.check->estimate_range_steps},
                           {"innovation_range_steps", f.check->innovation_range_steps},
                           {"command_range_steps", f.check->command_range_steps},
                           {"command_limited", f.check->command_limited},
                           {"holds", f.check->firmware_holds()}};
  } else {
    j["firmware_range"] = nullptr;
  }
  j["ranges_hold"] = f.check ? nlohmann::ordered_json(f.check->ranges_hold()) : nlohmann::ordered_json();
  return j;
}

// The truth model (scenario.hpp): the integration, and with [forces] the epoch and each model's parameters.
nlohmann::ordered_json truth_json(const Scenario& s) {
  nlohmann::ordered_json t;
  t["model"] = s.truth == TruthModel::encke ? "encke" : "linear";
  const mission::Mission& m = *s.mission;
  if (m.mission.epoch_utc) t["epoch"] = *m.mission.epoch_utc;
  nlohmann::ordered_json forces = nlohmann::ordered_json::array();
  if (s.forces) {
    for (const astro::ForceDescription& d : s.forces->describe()) {
      nlohmann::ordered_json f;
      f["name"] = d.name;
      for (const astro::ForceParameter& p : d.parameters) {
        if (!p.text.empty())
          f[p.key] = p.text;
        else if (p.integer)
          f[p.key] = static_cast<long>(p.number);
        else
          f[p.key] = p.number;
      }
      forces.push_back(f);
    }
    t["central_gm_difference_m3_s2"] = s.central_gm_difference_m3_s2;
  } else if (s.physical && s.srp.kind != astro::SrpKind::none) {
    forces.push_back({{"name", "srp"}, {"sun", "fixed direction"}});
  }
  t["forces"] = forces;
  if (m.guidance) t["guidance_reference"] = std::string(mission::to_string(m.guidance->reference));
  if (s.guidance.checked) {
    t["guidance"] = {{"lambert_open_loop_miss_m", s.guidance.open_loop_miss_m},
                     {"reference_miss_m", s.guidance.reference_miss_m},
                     {"correction_m_s", s.guidance.correction_m_s},
                     {"iterations", s.guidance.iterations}};
  }
  return t;
}

}  // namespace

std::string metrics_json(const Scenario& s, const std::vector<MethodResult>& results,
                         const std::vector<Unavailable>& unavailable,
                         const std::vector<std::optional<FixedPointReport>>& fixed_point) {
  nlohmann::ordered_json j;
  for (std::size_t i = 0; i < results.size(); ++i) {
    const MethodResult& r = results[i];
    const Metrics& m = r.metrics;
    nlohmann::ordered_json e;
    for (const detail::RunMetric& metric : detail::kRunMetrics) {
      const std::optional<double> v = metric.of(m);
      e[metric.name] = v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
    }
    e["arithmetic"] = std::string(mission::to_string(r.arithmetic));
    e["gains"] = r.gains_source;
    e["samples"] = r.samples;
    // The exact step integrates nothing (scenario.hpp): its step counts are 0.
    e["integrator"] = {{"method", s.exact_step ? "exact zero-order hold" : "dormand-prince 5(4)"},
                       {"accepted_steps", r.integrator.accepted},
                       {"rejected_steps", r.integrator.rejected},
                       {"evaluations", r.integrator.evaluations}};
    if (r.landing_miss_m) e["landing_miss_m"] = *r.landing_miss_m;
    e["firmware"] = {
        {"measurements_used", r.measurements_used}, {"rejected", r.rejected}, {"saturated_steps", r.saturated_steps}};
    // guidance.retarget_at: whether the firmware's own Lambert solve replaced the arc (fw::guided_step).
    if (s.mission->guidance && s.mission->guidance->retarget_at_s && r.method != Method::open_loop) {
      e["firmware"]["retargets"] = r.firmware_counters.retargets;
      e["firmware"]["retarget_failures"] = r.firmware_counters.retarget_failures;
    }
    if (i < fixed_point.size() && fixed_point[i]) e["fixed_point"] = fixed_point_json(s, r.trace, *fixed_point[i]);
    j[to_string(r.method)] = e;
  }
  j["truth"] = truth_json(s);
  if (!unavailable.empty()) {
    nlohmann::ordered_json u;
    for (const Unavailable& x : unavailable) u[to_string(x.method)] = x.reason;
    j["unavailable"] = u;
  }
  return j.dump(2) + "\n";
}

std::string summary_table(const Scenario& s, const std::vector<MethodResult>& results,
                          const std::vector<Unavailable>& unavailable) {
  const char* unit = s.physical ? "m" : "u";
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-17s %14s %14s %14s %12s %14s\n", "method", "terminal", "rms", "energy",
                "settling", "steady state");
  out += line;
  std::snprintf(line, sizeof line, "%-17s %14s %14s %14s %12s %14s\n", "", unit, unit, s.physical ? "m^2/s^3" : "u^2 s",
                "s", unit);
  out += line;
  for (const MethodResult& r : results) {
    const Metrics& m = r.metrics;
    char settle[32];
    if (m.settling_time_s) {
      std::snprintf(settle, sizeof settle, "%.1f", *m.settling_time_s);
    } else {
      std::snprintf(settle, sizeof settle, "never");
    }
    std::snprintf(line, sizeof line, "%-17s %14.6g %14.6g %14.6g %12s %14.6g\n", to_string(r.method),
                  m.terminal_error_m, m.rms_error_m, m.control_energy, settle, m.steady_state_error_m);
    out += line;
  }
  for (const Unavailable& u : unavailable)
    out += std::string(to_string(u.method)) + ": not available: " + u.reason + "\n";
  return out;
}

}  // namespace srpctl::hostsim
