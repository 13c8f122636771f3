// design.json (emit.hpp; keys of design.md section 2.3, plus the analysis behind them).
#include <nlohmann/json.hpp>

#include "json_matrix.hpp"
#include "loop_report_json.hpp"
#include "srpctl/analysis/modes.hpp"
#include "srpctl/gaingen/emit.hpp"
#include "srpctl/gaingen/loop_report.hpp"

namespace srpctl::gaingen {

namespace {

using nlohmann::json;
using namespace json_matrix;

// Natural frequency [rad/s] and damping of each discrete eigenvalue, through s = ln(z) / T (modes.hpp).
json damping(const ComplexList& zs, double sample_time_s) {
  json out = json::array();
  for (const analysis::Mode& m : analysis::discrete_modes(zs, sample_time_s)) {
    out.push_back({{"z", pair(m.eigenvalue)},
                   {"s", pair(m.s)},
                   {"natural_frequency_rad_s", m.natural_frequency_rad_s},
                   {"damping", m.damping}});
  }
  return out;
}

json lqr(const LqrReport& r) {
  return {{"K", rows(r.K)}, {"P", rows(r.P)}, {"eigenvalues", pairs(r.eigenvalues)}, {"residual", r.residual}};
}

json quantized_matrix(const QuantizedMatrix& q) {
  return {{"frac_bits", q.frac_bits}, {"max_abs", q.max_abs}, {"max_error", q.max_error}, {"scaled", rows(q.scaled)}};
}

}  // namespace

std::string emit_json(const EmitInput& in) {
  const Design& d = in.design;
  json j;
  j["schema"] = 1;
  j["generator"] = {{"name", "gaingen"}, {"version", kGeneratorVersion}};
  j["mission"] = {{"name", in.mission.mission.name}, {"file", in.mission_file_name}, {"sha256", in.mission_sha256}};
  j["tables_sha256"] = tables_sha256(in);  // what the firmware flies (emit.hpp)
  j["plant"] = {{"model", mission::to_string(in.mission.plant.model)},
                {"A", rows(d.plant.A)},
                {"B", rows(d.plant.B)},
                {"C", rows(d.plant.C)},
                {"G", rows(d.plant.G)}};
  j["rank"] = {{"controllability", d.rank.controllability},
               {"observability", d.rank.observability},
               {"states", d.rank.states},
               {"augmented_states", d.rank.augmented_states},
               {"augmented_observability", d.rank.augmented_observability},
               {"uncontrollable_modes", pairs(d.rank.uncontrollable_modes)},
               {"unobservable_modes", pairs(d.rank.unobservable_modes)}};
  j["discrete"] = {{"sample_time", d.sample_time_s}, {"A", rows(d.Ad)}, {"B", rows(d.Bd)}, {"G", rows(d.Gd)}};
  j["lqr"] = {{"continuous", lqr(d.lqr_continuous)}, {"discrete", lqr(d.lqr_discrete)}};
  json controller = {{"design", d.controller_design},
                     {"K", rows(d.K)},
                     {"eigenvalues", pairs(d.controller_eigenvalues)},
                     {"poles", damping(d.controller_eigenvalues, d.sample_time_s)},
                     {"K_disturbance", rows(d.K_disturbance)},
                     {"unmatched_disturbance", d.unmatched_disturbance},
                     {"K_augmented", rows(d.K_augmented)}};
  if (d.controller_eigenvector_condition) controller["eigenvector_condition"] = *d.controller_eigenvector_condition;
  j["controller"] = controller;
  json observer = {
      {"form", d.observer.form},
      {"design", mission::to_string(in.mission.observer.design)},
      {"disturbance", d.observer.disturbance},
      {"A", rows(d.observer.A)},
      {"C", rows(d.observer.C)},
      {"L", rows(d.observer.L)},
      {"eigenvalues", pairs(d.observer.eigenvalues)},
      {"poles", damping(d.observer.eigenvalues, d.sample_time_s)},
      {"init", rows(d.init)},
      // Time for the slowest error mode to fall to 1 % (modes.hpp).
      {"error_decay_time_1_percent_s", analysis::decay_time_s(d.observer.eigenvalues, d.sample_time_s, 100.0)}};
  if (d.observer.eigenvector_condition) observer["eigenvector_condition"] = *d.observer.eigenvector_condition;
  j["observer"] = observer;
  j["loop"] = {{"eigenvalues", pairs(d.loop_eigenvalues)}, {"spectral_radius", d.loop_spectral_radius}};
  if (d.hinf) {
    const HinfReport& h = *d.hinf;
    json discrete = {{"gamma_min", h.gamma_min_discrete},
                     {"gamma", h.gamma_discrete},
                     {"gamma_source", h.gamma_discrete_source},
                     {"K", rows(h.K_discrete)},
                     {"X", rows(h.X_discrete)},
                     {"eigenvalues", pairs(h.eigenvalues_discrete)},
                     {"residual", h.residual_discrete},
                     {"worst_case_margin", h.worst_case_margin_discrete},
                     {"bracket_steps", h.bracket_steps_discrete},
                     {"bisection_steps", h.bisection_steps_discrete}};
    if (!h.gamma_discrete_note.empty()) discrete["note"] = h.gamma_discrete_note;
    j["hinf"] = {{"gamma_min", h.gamma_min},
                 {"gamma", h.gamma},
                 {"backoff", in.mission.controller.gamma_backoff},
                 {"K", rows(h.K)},
                 {"X", rows(h.X)},
                 {"eigenvalues", pairs(h.eigenvalues)},
                 {"residual", h.residual},
                 {"bracket_steps", h.bracket_steps},
                 {"bisection_steps", h.bisection_steps},
                 {"discrete", discrete}};
  }
  if (in.quantized) {
    const QuantizedDesign& q = *in.quantized;
    j["quantization"] = {{"state_frac_bits", kStateFracBits},
                         {"measurement_frac_bits", kMeasurementFracBits},
                         {"command_frac_bits", kCommandFracBits},
                         {"state_range", vec(q.state_range)},
                         {"measurement_range", vec(q.measurement_range)},
                         {"command_range", vec(q.command_range)},
                         {"phi_minus_i", quantized_matrix(q.phi_minus_i)},
                         {"gamma", quantized_matrix(q.gamma)},
                         {"c", quantized_matrix(q.c)},
                         {"l", quantized_matrix(q.l)},
                         {"k", quantized_matrix(q.k)},
                         {"init", quantized_matrix(q.init)},
                         {"loop_eigenvalues", pairs(q.loop_eigenvalues)},
                         {"loop_spectral_radius", q.loop_spectral_radius},
                         {"max_loop_eigenvalue_shift", q.max_loop_eigenvalue_shift},
                         {"rounding_bound_converged", q.rounding_bound_converged},
                         {"rounding_bound_state", vec(q.rounding_bound_state)},
                         {"rounding_bound_command", vec(q.rounding_bound_command)}};
  }
  const std::optional<Design> without_disturbance =
      d.observer.disturbance ? std::optional<Design>(redesign_observer(d, without_disturbance_states(in.mission)))
                             : std::nullopt;
  j["analysis"] = {{"loops", loop_reports_json(loop_reports(d, without_disturbance))}};
  return j.dump(2) + "\n";
}

}  // namespace srpctl::gaingen
