#include "loop_report_json.hpp"

#include "json_matrix.hpp"

namespace srpctl::gaingen {
namespace {

using namespace json_matrix;

void modes(JsonWriter& w, const std::vector<analysis::Mode>& ms) {
  w.begin_array();
  for (const auto& m : ms) {
    w.begin_object();
    mode_members(w, m, "eigenvalue");
    number(w, "time_constant_s", m.time_constant_s);
    boolean(w, "deadbeat", m.deadbeat);
    w.end_object();
  }
  w.end_array();
}

void disk(JsonWriter& w, const char* key, const analysis::DiskMargin& d) {
  w.key(key);
  w.begin_object();
  number(w, "sigma", d.sigma);
  number(w, "alpha", d.alpha);
  decibels(w, "gain_lower_db", d.gain_lower);
  decibels(w, "gain_upper_db", d.gain_upper);
  number(w, "phase_deg", d.phase_deg);
  number(w, "peak_frequency_rad_s", d.peak_frequency_rad_s);
  w.end_object();
}

void channels(JsonWriter& w, const std::vector<analysis::ChannelMargins>& cs) {
  w.begin_array();
  for (const auto& c : cs) {
    w.begin_object();
    integer(w, "channel", c.channel);
    decibels(w, "gain_margin_upper_db", c.gain_margin_upper);
    decibels(w, "gain_margin_lower_db", c.gain_margin_lower);
    optional_number(w, "phase_margin_deg", c.phase_margin_deg);
    optional_number(w, "gain_crossover_rad_s", c.gain_crossover_rad_s);
    optional_number(w, "phase_crossover_rad_s", c.phase_crossover_rad_s);
    w.end_object();
  }
  w.end_array();
}

void curves(JsonWriter& w, const char* key, const std::vector<Eigen::VectorXd>& vs) {
  w.key(key);
  w.begin_array();
  for (const auto& v : vs) vec(w, v);
  w.end_array();
}

void numbers(JsonWriter& w, const char* key, const std::vector<double>& xs) {
  w.key(key);
  w.begin_array();
  for (const double x : xs) w.number(x);
  w.end_array();
}

void disturbance_step(JsonWriter& w, const LoopReport& r) {
  w.key("disturbance_step");
  w.begin_object();
  w.key("t_s");
  w.begin_array();
  for (std::size_t k = 0; k < r.disturbance_step.size(); ++k) w.number(static_cast<double>(k) * r.sample_time_s);
  w.end_array();
  w.key("y_m_per_m_s2");
  w.begin_array();
  for (const auto& y : r.disturbance_step) rows(w, y);
  w.end_array();
  if (r.dc_gain) {
    matrix(w, "dc_gain", *r.dc_gain);
  } else {
    w.key("dc_gain");
    w.null();
  }
  w.end_object();
}

}  // namespace

void write_loop_reports(JsonWriter& w, const std::vector<LoopReport>& loops) {
  w.begin_array();
  for (const LoopReport& r : loops) {
    // In key order, as design.json has them: the curves never move (json_writer.hpp).
    w.begin_object();
    if (r.discrete) disturbance_step(w, r);
    text(w, "domain", r.discrete ? "discrete" : "continuous");
    numbers(w, "frequency_rad_s", r.w_rad_s);
    w.key("margins");
    w.begin_object();
    w.key("channels");
    channels(w, r.channels);
    disk(w, "disk_balanced", r.balanced);
    disk(w, "disk_return_difference", r.return_difference);
    w.end_object();
    text(w, "method", r.method);
    w.key("modes");
    modes(w, r.modes);
    w.key("nyquist");
    w.begin_array();
    for (const auto& curve : r.nyquist) pairs(w, curve);
    w.end_array();
    if (r.discrete) number(w, "sample_time_s", r.sample_time_s);
    curves(w, "sigma_complementary", r.sigma.complementary_sensitivity);
    curves(w, "sigma_sensitivity", r.sigma.sensitivity);
    w.end_object();
  }
  w.end_array();
}

}  // namespace srpctl::gaingen
