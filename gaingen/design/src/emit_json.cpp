// design.json (emit.hpp; keys of docs/design.md 2.3, plus the analysis behind them).
#include "emit_parts.hpp"
#include "json_matrix.hpp"
#include "loop_report_json.hpp"
#include "srpctl/analysis/modes.hpp"
#include "srpctl/gaingen/emit.hpp"
#include "srpctl/gaingen/loop_report.hpp"

namespace srpctl::gaingen {

namespace {

using namespace json_matrix;

// Natural frequency [rad/s] and damping of each discrete eigenvalue, through s = ln(z) / T (modes.hpp).
void damping(JsonWriter& w, const ComplexList& zs, double sample_time_s) {
  w.begin_array();
  for (const analysis::Mode& m : analysis::discrete_modes(zs, sample_time_s)) {
    w.begin_object();
    mode_members(w, m, "z");
    w.end_object();
  }
  w.end_array();
}

void lqr(JsonWriter& w, const LqrReport& r) {
  w.begin_object();
  matrix(w, "K", r.K);
  matrix(w, "P", r.P);
  complex_list(w, "eigenvalues", r.eigenvalues);
  number(w, "residual", r.residual);
  w.end_object();
}

void quantized_matrix(JsonWriter& w, const char* key, const QuantizedMatrix& q) {
  w.key(key);
  w.begin_object();
  integer(w, "frac_bits", q.frac_bits);
  number(w, "max_abs", q.max_abs);
  number(w, "max_error", q.max_error);
  matrix(w, "scaled", q.scaled);
  w.end_object();
}

void plant(JsonWriter& w, const EmitInput& in) {
  const Design& d = in.design;
  w.begin_object();
  text(w, "model", mission::to_string(in.mission.plant.model));
  matrix(w, "A", d.plant.A);
  matrix(w, "B", d.plant.B);
  matrix(w, "C", d.plant.C);
  matrix(w, "G", d.plant.G);
  w.end_object();
}

void rank(JsonWriter& w, const RankReport& r) {
  w.begin_object();
  integer(w, "controllability", r.controllability);
  integer(w, "observability", r.observability);
  integer(w, "states", r.states);
  integer(w, "augmented_states", r.augmented_states);
  integer(w, "augmented_observability", r.augmented_observability);
  complex_list(w, "uncontrollable_modes", r.uncontrollable_modes);
  complex_list(w, "unobservable_modes", r.unobservable_modes);
  w.end_object();
}

void controller(JsonWriter& w, const Design& d) {
  w.begin_object();
  text(w, "design", d.controller_design);
  matrix(w, "K", d.K);
  complex_list(w, "eigenvalues", d.controller_eigenvalues);
  w.key("poles");
  damping(w, d.controller_eigenvalues, d.sample_time_s);
  matrix(w, "K_disturbance", d.K_disturbance);
  number(w, "unmatched_disturbance", d.unmatched_disturbance);
  matrix(w, "K_augmented", d.K_augmented);
  if (d.controller_eigenvector_condition) number(w, "eigenvector_condition", *d.controller_eigenvector_condition);
  w.end_object();
}

void observer(JsonWriter& w, const EmitInput& in) {
  const Design& d = in.design;
  w.begin_object();
  text(w, "form", d.observer.form);
  text(w, "design", mission::to_string(in.mission.observer.design));
  boolean(w, "disturbance", d.observer.disturbance);
  matrix(w, "A", d.observer.A);
  matrix(w, "C", d.observer.C);
  matrix(w, "L", d.observer.L);
  complex_list(w, "eigenvalues", d.observer.eigenvalues);
  w.key("poles");
  damping(w, d.observer.eigenvalues, d.sample_time_s);
  matrix(w, "init", d.init);
  // Time for the slowest error mode to fall to 1 % (modes.hpp).
  number(w, "error_decay_time_1_percent_s", analysis::decay_time_s(d.observer.eigenvalues, d.sample_time_s, 100.0));
  if (d.observer.eigenvector_condition) number(w, "eigenvector_condition", *d.observer.eigenvector_condition);
  w.end_object();
}

void hinf(JsonWriter& w, const HinfReport& h, double backoff) {
  w.begin_object();
  number(w, "gamma_min", h.gamma_min);
  number(w, "gamma", h.gamma);
  number(w, "backoff", backoff);
  matrix(w, "K", h.K);
  matrix(w, "X", h.X);
  complex_list(w, "eigenvalues", h.eigenvalues);
  number(w, "residual", h.residual);
  integer(w, "bracket_steps", h.bracket_steps);
  integer(w, "bisection_steps", h.bisection_steps);
  w.key("discrete");
  w.begin_object();
  number(w, "gamma_min", h.gamma_min_discrete);
  number(w, "gamma", h.gamma_discrete);
  text(w, "gamma_source", h.gamma_discrete_source);
  matrix(w, "K", h.K_discrete);
  matrix(w, "X", h.X_discrete);
  complex_list(w, "eigenvalues", h.eigenvalues_discrete);
  number(w, "residual", h.residual_discrete);
  number(w, "worst_case_margin", h.worst_case_margin_discrete);
  integer(w, "bracket_steps", h.bracket_steps_discrete);
  integer(w, "bisection_steps", h.bisection_steps_discrete);
  if (!h.gamma_discrete_note.empty()) text(w, "note", h.gamma_discrete_note);
  w.end_object();
  w.end_object();
}

void quantization(JsonWriter& w, const QuantizedDesign& q) {
  w.begin_object();
  integer(w, "state_frac_bits", kStateFracBits);
  integer(w, "measurement_frac_bits", kMeasurementFracBits);
  integer(w, "command_frac_bits", kCommandFracBits);
  vector(w, "state_range", q.state_range);
  vector(w, "measurement_range", q.measurement_range);
  vector(w, "command_range", q.command_range);
  quantized_matrix(w, "phi_minus_i", q.phi_minus_i);
  quantized_matrix(w, "gamma", q.gamma);
  quantized_matrix(w, "c", q.c);
  quantized_matrix(w, "l", q.l);
  quantized_matrix(w, "k", q.k);
  quantized_matrix(w, "init", q.init);
  complex_list(w, "loop_eigenvalues", q.loop_eigenvalues);
  number(w, "loop_spectral_radius", q.loop_spectral_radius);
  number(w, "max_loop_eigenvalue_shift", q.max_loop_eigenvalue_shift);
  boolean(w, "rounding_bound_converged", q.rounding_bound_converged);
  vector(w, "rounding_bound_state", q.rounding_bound_state);
  vector(w, "rounding_bound_command", q.rounding_bound_command);
  w.end_object();
}

}  // namespace

std::string emit_json(const EmitInput& in) {
  std::string text;
  text.reserve(std::size_t{1} << 20);  // design.json of the shipped missions: 0.2 to 2 MB
  emit_json(in, tables_sha256(in), [&text](std::string_view chunk) { text += chunk; });
  return text;
}

void emit_json(const EmitInput& in, const std::string& tables_sha, const std::function<void(std::string_view)>& sink) {
  const Design& d = in.design;
  JsonWriter w(sink);
  // The top level in key order (JsonWriter::Keys::in_order): nothing in it moves, so each loop's text,
  // nine tenths of the document, goes to the sink as soon as it is written.
  w.begin_object(JsonWriter::Keys::in_order);
  const std::optional<Design> without_disturbance =
      d.observer.disturbance ? std::optional<Design>(redesign_observer(d, without_disturbance_states(in.mission)))
                             : std::nullopt;
  w.key("analysis");
  w.begin_object(JsonWriter::Keys::in_order);
  w.key("loops");
  write_loop_reports(w, loop_reports(d, without_disturbance));
  w.end_object();
  w.key("controller");
  controller(w, d);
  w.key("discrete");
  w.begin_object();
  number(w, "sample_time", d.sample_time_s);
  matrix(w, "A", d.Ad);
  matrix(w, "B", d.Bd);
  matrix(w, "G", d.Gd);
  w.end_object();
  w.key("generator");
  w.begin_object();
  text(w, "name", "gaingen");
  text(w, "version", kGeneratorVersion);
  w.end_object();
  if (d.hinf) {
    w.key("hinf");
    hinf(w, *d.hinf, in.mission.controller.gamma_backoff);
  }
  w.key("loop");
  w.begin_object();
  complex_list(w, "eigenvalues", d.loop_eigenvalues);
  number(w, "spectral_radius", d.loop_spectral_radius);
  w.end_object();
  w.key("lqr");
  w.begin_object();
  w.key("continuous");
  lqr(w, d.lqr_continuous);
  w.key("discrete");
  lqr(w, d.lqr_discrete);
  w.end_object();
  w.key("mission");
  w.begin_object();
  text(w, "name", in.mission.mission.name);
  text(w, "file", in.mission_file_name);
  text(w, "sha256", in.mission_sha256);
  if (!in.mission_overrides.empty()) {
    w.key("overrides");
    w.begin_array();
    for (const std::string& o : in.mission_overrides) w.string(o);
    w.end_array();
  }
  // What the truth adds to the design's linear model ([forces]; hostsim's metrics.json `truth` has their
  // parameters): none of it is in the gains but the disturbance states' estimate.
  if (in.mission.mission.epoch_utc) text(w, "epoch", *in.mission.mission.epoch_utc);
  w.key("truth_forces");
  w.begin_array();
  if (in.mission.forces)
    for (const mission::ForceName f : in.mission.forces->models) w.string(mission::to_string(f));
  w.end_array();
  if (in.mission.guidance) text(w, "guidance_reference", mission::to_string(in.mission.guidance->reference));
  w.end_object();
  w.key("observer");
  observer(w, in);
  w.key("plant");
  plant(w, in);
  if (in.quantized) {
    w.key("quantization");
    quantization(w, *in.quantized);
  }
  w.key("rank");
  rank(w, d.rank);
  integer(w, "schema", 1);
  text(w, "tables_sha256", tables_sha);  // what the firmware flies (emit.hpp)
  w.end_object();
  (void)w.finish();  // the rest of the text, to the sink
}

}  // namespace srpctl::gaingen
