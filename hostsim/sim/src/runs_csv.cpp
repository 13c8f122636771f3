// runs.csv (runs_csv.hpp).
#include "runs_csv.hpp"

#include <array>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "run_metrics.hpp"
#include "srpctl/hostsim/output.hpp"

namespace srpctl::hostsim::detail {
namespace {

// A dispersion column: its name and which number of the Dispersion it holds.
struct DispersionColumn {
  constexpr DispersionColumn(const char* n, std::array<double, 3> Dispersion::*v, std::size_t a)
      : name(n), vector(v), axis(a) {}
  constexpr DispersionColumn(const char* n, double Dispersion::*s) : name(n), scalar(s) {}

  // D: const Dispersion when writing, Dispersion when parsing (one accessor for both).
  template <typename D>
  auto& of(D& d) const {
    return vector ? (d.*vector)[axis] : d.*scalar;
  }

  const char* name;
  std::array<double, 3> Dispersion::*vector = nullptr;
  std::size_t axis = 0;
  double Dispersion::*scalar = nullptr;
};

// The columns: run, method, status, reason, these, sensor_seed, kRunMetrics, saturated_steps, ranges_hold.
constexpr DispersionColumn kDispersionColumns[] = {
    {"dr_x_m", &Dispersion::dr_m, 0},
    {"dr_y_m", &Dispersion::dr_m, 1},
    {"dr_z_m", &Dispersion::dr_m, 2},
    {"dv_x_m_s", &Dispersion::dv_m_s, 0},
    {"dv_y_m_s", &Dispersion::dv_m_s, 1},
    {"dv_z_m_s", &Dispersion::dv_m_s, 2},
    {"srp_area_factor", &Dispersion::area_factor},
    {"srp_mass_factor", &Dispersion::mass_factor},
    {"srp_reflectivity_factor", &Dispersion::reflectivity_factor},
    {"srp_incidence_offset_rad", &Dispersion::incidence_rad},
    {"sensor_noise_factor", &Dispersion::noise_factor},
    {"sensor_bias_x_m", &Dispersion::bias_m, 0},
    {"sensor_bias_y_m", &Dispersion::bias_m, 1},
    {"sensor_bias_z_m", &Dispersion::bias_m, 2},
    {"thrust_scale", &Dispersion::thrust_scale},
    {"thrust_misalignment_rad", &Dispersion::thrust_misalignment_rad},
    {"drag_coefficient_factor", &Dispersion::drag_coefficient_factor},
    {"drag_area_factor", &Dispersion::drag_area_factor},
};
constexpr std::size_t kFields = 4 + std::size(kDispersionColumns) + 1 + std::size(kRunMetrics) + 2;

const std::string& header() {
  static const std::string text = [] {
    std::string h = "run,method,status,reason";
    for (const DispersionColumn& c : kDispersionColumns) h += std::string(",") + c.name;
    h += ",sensor_seed";
    for (const RunMetric& m : kRunMetrics) h += std::string(",") + m.name;
    return h + ",saturated_steps,ranges_hold\n";
  }();
  return text;
}

template <typename Int>
void put_int(std::string& out, Int v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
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
  if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw std::invalid_argument(where + ": not a number: \"" + s + "\"");
  return v;
}

template <typename Int>
Int parse_int(const std::string& s, const std::string& where) {
  Int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size())
    throw std::invalid_argument(where + ": not an integer: \"" + s + "\"");
  return v;
}

std::optional<RunStatus> parse_status(const std::string& s) {
  for (const RunStatusName& st : kRunStatusNames)
    if (s == st.name) return st.status;
  return std::nullopt;
}

}  // namespace

std::string csv_reason(std::string reason) {
  for (char& c : reason)
    if (c == ',' || c == '\n' || c == '\r' || c == '"') c = ';';
  return reason;
}

std::string runs_csv(const std::vector<RunRow>& rows) {
  std::string out = header();
  for (const RunRow& r : rows) {
    put_int(out, r.run);
    out += ',';
    out += to_string(r.method);
    out += ',';
    out += to_string(r.status);
    out += ',';
    out += csv_reason(r.reason);
    for (const DispersionColumn& c : kDispersionColumns) {
      out += ',';
      append_number(out, c.of(r.dispersion));
    }
    out += ',';
    put_int(out, r.dispersion.sensor_seed);
    for (const RunMetric& m : kRunMetrics) {
      out += ',';
      // Empty: failed run, or never settles.
      if (r.metrics)
        if (const auto v = m.of(*r.metrics)) append_number(out, *v);
    }
    out += ',';
    put_int(out, r.saturated_steps);
    out += ',';
    if (r.ranges_hold) out += *r.ranges_hold ? '1' : '0';  // empty: not checked (not q31, failed, over the link)
    out += '\n';
  }
  return out;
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
      if (line + "\n" != header()) throw std::invalid_argument(where + ": not a hostsim montecarlo runs.csv header");
      continue;
    }
    const std::vector<std::string> f = split(line);
    if (f.size() != kFields)
      throw std::invalid_argument(where + ": expected " + std::to_string(kFields) + " fields, got " +
                                  std::to_string(f.size()));
    std::size_t at = 0;  // the columns in runs_csv's order
    const auto next = [&]() -> const std::string& { return f[at++]; };
    RunRow r;
    r.run = parse_int<long>(next(), where);
    const std::string& method = next();
    const auto m = parse_method(method);
    if (!m) throw std::invalid_argument(where + ": unknown method \"" + method + "\"");
    r.method = *m;
    const std::string& status = next();
    const auto st = parse_status(status);
    if (!st) throw std::invalid_argument(where + ": unknown status \"" + status + "\"");
    r.status = *st;
    r.reason = next();
    for (const DispersionColumn& c : kDispersionColumns) c.of(r.dispersion) = parse_double(next(), where);
    r.dispersion.sensor_seed = parse_int<std::uint64_t>(next(), where);
    if (r.status != RunStatus::failed && r.status != RunStatus::link_lost) {  // those rows have no metrics
      Metrics mt;
      for (const RunMetric& c : kRunMetrics) {
        const std::string& v = next();
        if (!(c.optional() && v.empty())) c.set(mt, parse_double(v, where));
      }
      r.metrics = mt;
    } else {
      at += std::size(kRunMetrics);
    }
    r.saturated_steps = parse_int<std::uint32_t>(next(), where);
    const std::string& hold = next();
    if (hold == "1" || hold == "0") {
      r.ranges_hold = hold == "1";
    } else if (!hold.empty()) {
      throw std::invalid_argument(where + ": ranges_hold: expected 1, 0 or empty, got \"" + hold + "\"");
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace srpctl::hostsim::detail
