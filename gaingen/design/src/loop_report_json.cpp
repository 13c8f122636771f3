#include "loop_report_json.hpp"

#include <utility>

#include "json_matrix.hpp"

namespace srpctl::gaingen {
namespace {

using nlohmann::json;
using namespace json_matrix;

json modes(const std::vector<analysis::Mode>& ms) {
  json out = json::array();
  for (const auto& m : ms) {
    out.push_back({{"eigenvalue", pair(m.eigenvalue)},
                   {"s", pair(m.s)},
                   {"natural_frequency_rad_s", m.natural_frequency_rad_s},
                   {"damping", m.damping},
                   {"time_constant_s", m.time_constant_s},
                   {"deadbeat", m.deadbeat}});
  }
  return out;
}

json disk(const analysis::DiskMargin& d) {
  return {{"sigma", d.sigma},
          {"alpha", d.alpha},
          {"gain_lower_db", decibels(d.gain_lower)},
          {"gain_upper_db", decibels(d.gain_upper)},
          {"phase_deg", d.phase_deg},
          {"peak_frequency_rad_s", d.peak_frequency_rad_s}};
}

json channels(const std::vector<analysis::ChannelMargins>& cs) {
  json out = json::array();
  for (const auto& c : cs) {
    out.push_back({{"channel", c.channel},
                   {"gain_margin_upper_db", c.gain_margin_upper ? decibels(*c.gain_margin_upper) : json()},
                   {"gain_margin_lower_db", c.gain_margin_lower ? decibels(*c.gain_margin_lower) : json()},
                   {"phase_margin_deg", optional_number(c.phase_margin_deg)},
                   {"gain_crossover_rad_s", optional_number(c.gain_crossover_rad_s)},
                   {"phase_crossover_rad_s", optional_number(c.phase_crossover_rad_s)}});
  }
  return out;
}

json curves(const std::vector<Eigen::VectorXd>& vs) {
  json out = json::array();
  for (const auto& v : vs) out.push_back(vec(v));
  return out;
}

}  // namespace

json loop_reports_json(const std::vector<LoopReport>& loops) {
  json out = json::array();
  for (const LoopReport& r : loops) {
    json nyquist = json::array();
    for (const auto& curve : r.nyquist) nyquist.push_back(pairs(curve));
    json j = {{"method", r.method},
              {"domain", r.discrete ? "discrete" : "continuous"},
              {"modes", modes(r.modes)},
              {"margins",
               {{"channels", channels(r.channels)},
                {"disk_balanced", disk(r.balanced)},
                {"disk_return_difference", disk(r.return_difference)}}},
              {"frequency_rad_s", r.w_rad_s},
              {"nyquist", std::move(nyquist)},
              {"sigma_sensitivity", curves(r.sigma.sensitivity)},
              {"sigma_complementary", curves(r.sigma.complementary_sensitivity)}};
    if (r.discrete) {
      j["sample_time_s"] = r.sample_time_s;
      json t = json::array(), y = json::array();
      for (std::size_t k = 0; k < r.disturbance_step.size(); ++k) {
        t.push_back(static_cast<double>(k) * r.sample_time_s);
        y.push_back(rows(r.disturbance_step[k]));
      }
      j["disturbance_step"] = {
          {"t_s", std::move(t)}, {"y_m_per_m_s2", std::move(y)}, {"dc_gain", r.dc_gain ? rows(*r.dc_gain) : json()}};
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace srpctl::gaingen
