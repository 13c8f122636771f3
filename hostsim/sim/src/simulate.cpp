// The methods, their gain designs and the dispatch onto compiled dimensions (simulate.hpp).
#include "srpctl/hostsim/simulate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "fly.hpp"
#include "module_step.hpp"
#include "srpctl/control/errors.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/design_variants.hpp"
#include "srpctl/gaingen/emit.hpp"
#include "srpctl/gaingen/loop_report.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/hostsim/firmware_module.hpp"

namespace srpctl::hostsim {

namespace detail {

void prepare_trace(Trace& tr, const Scenario& s, Eigen::Index nz, Eigen::Index nd, Eigen::Index ny) {
  tr = Trace{};
  tr.n = s.n;
  tr.nz = nz;
  tr.nd = nd;
  tr.nu = s.nu;
  tr.ny = ny;
  if (!s.record_trace) return;
  if (s.trace_every < 1) throw std::invalid_argument("Scenario::trace_every must be >= 1");
  // Samples 0, every, 2 every, ... up to s.samples, and s.samples itself.
  const long every = s.trace_every;
  const auto rows = static_cast<std::size_t>(s.samples / every + 1 + (s.samples % every != 0 ? 1 : 0));
  tr.t.reserve(rows);
  tr.e.reserve(rows * static_cast<std::size_t>(s.ny));
  tr.u.reserve(rows * static_cast<std::size_t>(s.nu));
  tr.x.reserve(rows * static_cast<std::size_t>(s.n));
  tr.z.reserve(rows * static_cast<std::size_t>(nz));
  tr.command.reserve(rows * static_cast<std::size_t>(s.nu));
  tr.y.reserve(rows * static_cast<std::size_t>(ny));
  for (auto* flags : {&tr.valid, &tr.used, &tr.rejection, &tr.degraded}) flags->reserve(rows);
  tr.saturated.reserve(rows);
}

}  // namespace detail

// The gains a method flies: a design on a mission copy, reshaped for the method, and the firmware step
// compiled from its tables.
struct MethodDesign {
  mission::Mission mission;
  gaingen::Design design;
  bool full_state = false;
  std::optional<gaingen::QuantizedDesign> quantized;  // the own method of a mission that asks for q31
  std::shared_ptr<const FirmwareModule> module;
  Method own = Method::open_loop;  // the mission's own design (own_method of the mission, not of this copy)
};

Method own_method(const mission::Mission& m) {
  if (m.controller.design == mission::ControllerDesign::hinf) return Method::hinf;
  return m.observer.disturbance ? Method::observer_lqr_dob : Method::observer_lqr;
}

namespace {

mission::Mission with_controller(const mission::Mission& m, Method method) {
  mission::Mission c = m;
  if (method == Method::hinf) {
    c.controller.design = mission::ControllerDesign::hinf;
  } else if (c.controller.design == mission::ControllerDesign::hinf) {
    c.controller.design = mission::ControllerDesign::lqr;
  }
  return c;
}

MethodDesign design_for(const mission::Mission& m, Method method) {
  MethodDesign md{with_controller(m, method), {}, false, std::nullopt, nullptr, own_method(m)};
  switch (method) {
    case Method::open_loop:
      break;
    case Method::lqr: {
      gaingen::VariantDesign v = gaingen::full_state_feedback_design(md.mission);
      md.mission = std::move(v.mission);
      md.design = std::move(v.design);
      md.full_state = true;
      break;
    }
    case Method::observer: {
      gaingen::VariantDesign v = gaingen::estimation_only_design(md.mission);
      md.mission = std::move(v.mission);
      md.design = std::move(v.design);
      break;
    }
    case Method::observer_lqr:
      md.mission = gaingen::without_disturbance_states(md.mission);
      md.design = gaingen::design(md.mission);
      break;
    case Method::observer_lqr_dob:
      if (!m.observer.disturbance)
        throw Unsupported(
            "observer-lqr-dob needs disturbance states: the mission has observer.disturbance = false "
            "(set it to true, with the disturbance states' poles or [kalman] disturbance_noise)");
      md.design = gaingen::design(md.mission);
      break;
    case Method::hinf:
      md.design = gaingen::design(md.mission);
      break;
  }
  return md;
}

bool asks_q31(const mission::Mission& m) {
  return std::find(m.firmware.arithmetics.begin(), m.firmware.arithmetics.end(), mission::Arithmetic::q31) !=
         m.firmware.arithmetics.end();
}

gaingen::EmitInput emit_input(const MethodDesign& md) {
  return gaingen::EmitInput{md.mission, md.design, md.quantized, "", "", "", "gains"};
}

}  // namespace

PreparedMethod prepare_method(const mission::Mission& m, Method method, const ModuleOptions& options) {
  PreparedMethod p;
  p.method = method;
  if (method == Method::open_loop) return p;
  auto md = std::make_shared<MethodDesign>(design_for(m, method));
  const bool own = method == own_method(m);
  // The module carries both IEEE arithmetics for every method, and q31 for the mission's own design
  // when the mission asks for it (the only design gaingen quantizes, with the mission's declared ranges).
  md->mission.firmware.arithmetics = {mission::Arithmetic::float64, mission::Arithmetic::float32};
  if (own && asks_q31(m)) {
    md->mission.firmware.arithmetics.push_back(mission::Arithmetic::q31);
    md->quantized = gaingen::quantize(md->design, md->mission);
  }
  const gaingen::EmitInput in = emit_input(*md);
  if (!options.firmware.empty()) {
    if (!own)
      throw Unsupported("--firmware flies the mission's own design (method " + std::string(to_string(own_method(m))) +
                        "), not " + to_string(method));
    const std::string id =
        options.firmware_identifier.empty() ? gaingen::identifier(m.mission.name) : options.firmware_identifier;
    md->module = FirmwareModule::load(options.firmware, id, options.firmware.string());
    // The user's firmware carries the mission's own arithmetics: match on those tables.
    mission::Mission mine = md->mission;
    mine.firmware.arithmetics = m.firmware.arithmetics;
    require_tables(*md->module, gaingen::tables_sha256(gaingen::EmitInput{mine, md->design, md->quantized, "", ""}),
                   in);
  } else {
    md->module = compile_module(in, options);
    require_tables(*md->module, gaingen::tables_sha256(in), in);
  }
  p.design = md;
  return p;
}

std::string own_tables_sha256(const mission::Mission& m) {
  const MethodDesign md = design_for(m, own_method(m));
  std::optional<gaingen::QuantizedDesign> q;
  if (asks_q31(m)) q = gaingen::quantize(md.design, md.mission);
  return gaingen::tables_sha256(gaingen::EmitInput{md.mission, md.design, q, "", ""});
}

namespace detail {

ModuleStep::ModuleStep(const PreparedMethod& prepared, mission::Arithmetic a, bool estimate, bool counters) {
  const MethodDesign& md = *prepared.design;
  if (a == mission::Arithmetic::q31 && !md.quantized)
    throw Unsupported(
        prepared.method != md.own
            ? std::string("--arith q31: method ") + to_string(prepared.method) +
                  " has no q31 tables: gaingen quantizes the mission's own design only (method " + to_string(md.own) +
                  "); run it with --arith double|float"
            : std::string("--arith q31: the mission emits no q31 tables (firmware.arithmetics lacks \"q31\")"));
  module_ = md.module;
  lane_ = &module_->lane(a);
  storage_.resize(module_->storage_bytes() / sizeof(double) + 1);
  nu_ = md.design.plant.B.cols();
  nz_ = md.design.observer.A.rows();
  estimate_ = estimate;
  counters_ = counters;
  guided_ = md.mission.plant.model != mission::PlantModel::explicit_matrices;
  (void)lane_->create(storage_.data());  // refused tables report tables_rejected on every step
}

fw::StepCounters ModuleStep::counters() const {
  srpctl_step_counters c{};
  lane_->counters(storage_.data(), &c);
  return fw::convert_counters<fw::StepCounters>(c);
}

StepOutput ModuleStep::operator()(const MeasurementVector& y, bool valid) {
  // The vectors' own contiguous storage goes to the entry points: no copies on the way.
  StepOutput o;
  o.command.resize(nu_);
  const std::uint32_t word = guided_
                                 ? lane_->step_guided(storage_.data(), k_++, y.data(), valid ? 1 : 0, o.command.data())
                                 : lane_->step_si(storage_.data(), y.data(), valid ? 1 : 0, o.command.data());
  if (estimate_) {
    o.estimate.resize(nz_);
    lane_->estimate_si(storage_.data(), o.estimate.data());
  }
  const fw::StepStatus st = fw::status_from_word(word);
  o.used = st.measurement_used;
  o.rejection = static_cast<std::uint8_t>(st.rejection);
  o.degraded = st.degraded;
  o.saturated = static_cast<std::uint32_t>(st.saturated);
  o.status_word = word;
  if (counters_) o.counters = counters();
  return o;
}

}  // namespace detail

MethodResult fly_method(const Scenario& s, const PreparedMethod& prepared, mission::Arithmetic a,
                        const Progress& progress, const StepObserver& observer) {
  MethodResult out;
  out.method = prepared.method;
  out.arithmetic = a;
  if (prepared.method == Method::open_loop) {
    const auto none = [&s](const detail::MeasurementVector&, const detail::MeasurementVector&, bool) {
      detail::StepOutput o;
      o.command = detail::CommandVector::Zero(s.nu);
      return o;
    };
    detail::fly(s, false, 0, 0, none, out, progress);
    out.gains_source = "none";
    return out;
  }
  const MethodDesign& md = *prepared.design;
  const Eigen::Index nx = md.design.plant.A.rows();
  const Eigen::Index nz = md.design.observer.A.rows();
  detail::ModuleStep step(prepared, a, s.record_trace || observer, s.record_firmware_io);
  if (observer) {
    long k = 0;
    const auto watched = [&](const detail::MeasurementVector& y, const detail::MeasurementVector& deviation,
                             bool valid) {
      detail::StepOutput o = step(y, valid);
      observer(StepSignals{k++, y.data(), deviation.data(), y.size(), valid, o.command.data(), o.command.size(),
                           o.estimate.data(), o.estimate.size(), o.status_word});
      return o;
    };
    detail::fly(s, md.full_state, nz, nz - nx, watched, out, progress);
  } else {
    detail::fly(s, md.full_state, nz, nz - nx, step, out, progress);
  }
  out.firmware_counters = step.counters();
  out.gains_source = "firmware step " + md.module->source() + ", tables sha256 " + md.module->info().tables_sha256;
  return out;
}

MethodResult run_method(const Scenario& s, const mission::Mission& m, Method method, mission::Arithmetic a,
                        const Progress& progress, const ModuleOptions& options) {
  return fly_method(s, prepare_method(m, method, options), a, progress);
}

MetricsAccumulator::MetricsAccumulator(long rows, double sample_time_s)
    : rows_(rows), tail_start_(rows - std::max(1L, rows / 10)), T_(sample_time_s) {
  candidates_.reserve(64);
}

void MetricsAccumulator::add(double t_s, const double* e, std::size_t p, const double* u, std::size_t nu) {
  double s2 = 0.0;
  for (std::size_t i = 0; i < p; ++i) s2 += e[i] * e[i];
  const double err = std::sqrt(s2);
  const long k = k_++;
  if (!candidates_.empty() && candidates_.back().row == k - 1) candidates_.back().t_next_s = t_s;
  if (last_nan_ && last_nan_->row == k - 1) last_nan_->t_next_s = t_s;
  if (k == 0) {
    first_t_s_ = t_s;
    first_error_ = err;
    peak_ = err;
  } else {
    integral_ += 0.5 * T_ * (previous_error_ * previous_error_ + err * err);
    if (peak_ < err) peak_ = err;
  }
  previous_error_ = err;
  if (k + 1 < rows_) {
    double u2 = 0.0;
    for (std::size_t j = 0; j < nu; ++j) u2 += u[j] * u[j];
    energy_ += u2 * T_;
  }
  if (k == tail_start_) {
    steady_ = err;
  } else if (k > tail_start_ && steady_ < err) {
    steady_ = err;
  }
  // Settling candidates: a row at or below 2 % of the peak so far is within the final band (the peak only
  // grows); a row that a later one equals or exceeds is not the last one outside it.
  if (std::isnan(peak_)) return;  // a NaN first row: the band is NaN, nothing settles
  if (std::isnan(err)) {
    last_nan_ = Candidate{err, k, 0.0};
    return;
  }
  const double band_now = 0.02 * peak_;
  while (!candidates_.empty() && (candidates_.back().error <= err || candidates_.back().error <= band_now))
    candidates_.pop_back();
  if (!(err <= band_now)) candidates_.push_back(Candidate{err, k, 0.0});
}

Metrics MetricsAccumulator::result() const {
  Metrics mt;
  if (rows_ == 0) return mt;
  const double horizon = T_ * static_cast<double>(rows_ - 1);
  mt.terminal_error_m = previous_error_;
  mt.rms_error_m = horizon > 0.0 ? std::sqrt(integral_ / horizon) : first_error_;
  mt.control_energy = energy_;
  mt.peak_error_m = peak_;
  mt.steady_state_error_m = steady_;
  // Settling: from the row after the last one outside 2 % of the peak; only if the last row is inside.
  const double band = 0.02 * peak_;
  if (previous_error_ <= band) {
    const Candidate* last = last_nan_ ? &*last_nan_ : nullptr;
    for (auto c = candidates_.rbegin(); c != candidates_.rend(); ++c) {
      if (!(c->error <= band)) {
        if (last == nullptr || c->row > last->row) last = &*c;
        break;
      }
    }
    mt.settling_time_s = last != nullptr ? last->t_next_s : first_t_s_;
  }
  return mt;
}

Metrics compute_metrics(const Trace& tr, double T) {
  const auto rows = static_cast<std::size_t>(tr.rows);
  const std::size_t p = rows == 0 ? 0 : tr.e.size() / rows;
  const auto nu = static_cast<std::size_t>(tr.nu);
  MetricsAccumulator acc(tr.rows, T);
  for (std::size_t k = 0; k < rows; ++k) acc.add(tr.t[k], tr.e.data() + k * p, p, tr.u.data() + k * nu, nu);
  return acc.result();
}

}  // namespace srpctl::hostsim
