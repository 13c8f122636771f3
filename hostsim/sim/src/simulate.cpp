// The methods, their gain designs and the dispatch onto compiled dimensions (simulate.hpp).
#include "srpctl/hostsim/simulate.hpp"

#include <algorithm>
#include <cmath>

#include "fly.hpp"
#include "q31_tables.hpp"
#include "srpctl/control/errors.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/loop_report.hpp"
#include "srpctl/hostsim/gains_from_design.hpp"

namespace srpctl::hostsim {

const char* to_string(Method method) {
  switch (method) {
    case Method::open_loop: return "open-loop";
    case Method::lqr: return "lqr";
    case Method::observer: return "observer";
    case Method::observer_lqr: return "observer-lqr";
    case Method::observer_lqr_dob: return "observer-lqr-dob";
    case Method::hinf: return "hinf";
  }
  return "?";
}

std::optional<Method> parse_method(const std::string& name) {
  for (const Method m : kAllMethods)
    if (name == to_string(m)) return m;
  return std::nullopt;
}

namespace detail {

void prepare_trace(Trace& tr, const Scenario& s, Eigen::Index nz, Eigen::Index nd, Eigen::Index ny) {
  tr = Trace{};
  tr.n = s.n;
  tr.nz = nz;
  tr.nd = nd;
  tr.nu = s.nu;
  tr.ny = ny;
  if (!s.record_trace) return;
  const auto rows = static_cast<std::size_t>(s.samples + 1);
  tr.t.reserve(rows);
  tr.e.reserve(rows * static_cast<std::size_t>(s.ny));
  tr.u.reserve(rows * static_cast<std::size_t>(s.nu));
  tr.x.reserve(rows * static_cast<std::size_t>(s.n));
  tr.z.reserve(rows * static_cast<std::size_t>(nz));
  tr.command.reserve(rows * static_cast<std::size_t>(s.nu));
  tr.y.reserve(rows * static_cast<std::size_t>(ny));
}

}  // namespace detail

// The gains a method flies: a design on a mission copy, reshaped for the method.
struct MethodDesign {
  mission::Mission mission;
  gaingen::Design design;
  bool full_state = false;
};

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
  MethodDesign md{with_controller(m, method), {}, false};
  switch (method) {
    case Method::open_loop: break;
    case Method::lqr: {
      md.mission = gaingen::without_disturbance_states(md.mission);
      md.design = gaingen::design(md.mission);
      // Full-state tables: the estimate is the measured state (current form with C = L = Init = I).
      gaingen::Design& d = md.design;
      const Eigen::Index n = d.plant.A.rows();
      d.observer.A = d.Ad;
      d.observer.C = Eigen::MatrixXd::Identity(n, n);
      d.observer.L = Eigen::MatrixXd::Identity(n, n);
      d.init = Eigen::MatrixXd::Identity(n, n);
      d.K_augmented = d.K;
      // Measurement limits for all states: the declared state ranges; no innovation gate (exact state).
      md.mission.firmware.output_error_range = md.mission.firmware.state_error_range;
      md.mission.firmware.innovation_gate_m.reset();
      md.full_state = true;
      break;
    }
    case Method::observer:
    case Method::observer_lqr:
      md.mission = gaingen::without_disturbance_states(md.mission);
      md.design = gaingen::design(md.mission);
      if (method == Method::observer) {
        md.design.K_augmented.setZero();
        // B is an estimation experiment on a trajectory that leaves every declared range (the paper's
        // passes the 10 km position range after 1.3 s): its measurements are not range-checked.
        md.mission.firmware.output_error_range.reset();
      }
      break;
    case Method::observer_lqr_dob:
      if (!m.observer.disturbance)
        throw Unsupported("observer-lqr-dob needs disturbance states: the mission has observer.disturbance = false "
                          "(set it to true, with the disturbance states' poles or [kalman] disturbance_noise)");
      md.design = gaingen::design(md.mission);
      break;
    case Method::hinf:
      md.design = gaingen::design(md.mission);
      break;
  }
  return md;
}

template <typename Formats, std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
void fly_runtime(const Scenario& s, const MethodDesign& md, MethodResult& out, const Progress& progress) {
  using GainsT = fw::Gains<Formats, NX, ND, NU, NY>;
  const GainsT gains = gains_from_design<Formats, NX, ND, NU, NY>(md.design, md.mission);
  using Ctl = fw::ObserverController<Formats, NX, ND, NU, NY>;
  detail::FirmwareStep<Ctl, NY, NU, NX + ND> step{Ctl(gains), {}};
  step.estimate_unit.fill(1.0);  // IEEE tables are in SI
  detail::fly(s, md.full_state, static_cast<Eigen::Index>(NX + ND), static_cast<Eigen::Index>(ND), step, out, progress);
  out.gains_source = "run time (gaingen::design)";
}

template <std::size_t NX, std::size_t ND, std::size_t NU, std::size_t NY>
void fly_ieee(const Scenario& s, const MethodDesign& md, mission::Arithmetic a, MethodResult& out, const Progress& p) {
  if (a == mission::Arithmetic::float64) {
    fly_runtime<fw::IeeeFormats<double>, NX, ND, NU, NY>(s, md, out, p);
  } else {
    fly_runtime<fw::IeeeFormats<float>, NX, ND, NU, NY>(s, md, out, p);
  }
}

// The dimension tuples (NX, ND, NU, NY) compiled in: the shipped missions' physical plants in 2D and 3D
// and explicit-example's oscillator, each with and without disturbance states and full-state (lqr).
void dispatch(const Scenario& s, const MethodDesign& md, mission::Arithmetic a, MethodResult& out, const Progress& p) {
  const Eigen::Index nx = md.design.plant.A.rows();
  const Eigen::Index nd = md.design.observer.A.rows() - nx;
  const Eigen::Index nu = md.design.plant.B.cols();
  const Eigen::Index ny = md.design.observer.C.rows();
#define SRPCTL_HOSTSIM_DIMS(NX, ND, NU, NY)                     \
  if (nx == NX && nd == ND && nu == NU && ny == NY) {          \
    fly_ieee<NX, ND, NU, NY>(s, md, a, out, p);                \
    return;                                                    \
  }
  SRPCTL_HOSTSIM_DIMS(4, 2, 2, 2)
  SRPCTL_HOSTSIM_DIMS(4, 0, 2, 2)
  SRPCTL_HOSTSIM_DIMS(4, 0, 2, 4)
  SRPCTL_HOSTSIM_DIMS(6, 3, 3, 3)
  SRPCTL_HOSTSIM_DIMS(6, 0, 3, 3)
  SRPCTL_HOSTSIM_DIMS(6, 0, 3, 6)
  SRPCTL_HOSTSIM_DIMS(2, 1, 1, 1)
  SRPCTL_HOSTSIM_DIMS(2, 0, 1, 1)
  SRPCTL_HOSTSIM_DIMS(2, 0, 1, 2)
#undef SRPCTL_HOSTSIM_DIMS
  throw Unsupported("the tables of method " + std::string(to_string(out.method)) + " have " + std::to_string(nx) +
                    " plant states, " + std::to_string(nd) + " disturbance states, " + std::to_string(nu) + " inputs and " +
                    std::to_string(ny) + " outputs; hostsim is compiled for the physical plants in 2D (4, 2|0, 2, 2|4) and "
                    "3D (6, 3|0, 3, 3|6) and the explicit (2, 1|0, 1, 1|2) of missions/explicit-example.toml "
                    "(add the tuple in hostsim/sim/src/simulate.cpp)");
}

}  // namespace

PreparedMethod prepare_method(const mission::Mission& m, Method method) {
  PreparedMethod p;
  p.method = method;
  if (method != Method::open_loop) p.design = std::make_shared<const MethodDesign>(design_for(m, method));
  return p;
}

MethodResult fly_method(const Scenario& s, const PreparedMethod& prepared, mission::Arithmetic a,
                        const std::string& mission_sha256, const Progress& progress) {
  MethodResult out;
  out.method = prepared.method;
  out.arithmetic = a;
  if (prepared.method == Method::open_loop) {
    const auto none = [&s](const detail::MeasurementVector&, bool) {
      detail::StepOutput o;
      o.command = detail::CommandVector::Zero(s.nu);
      return o;
    };
    detail::fly(s, false, 0, 0, none, out, progress);
    out.gains_source = "none";
  } else {
    const MethodDesign& md = *prepared.design;
    if (a == mission::Arithmetic::q31) {
      detail::fly_q31(s, md.design, md.full_state, prepared.method, mission_sha256, out, progress);
    } else {
      dispatch(s, md, a, out, progress);
    }
  }
  return out;
}

MethodResult run_method(const Scenario& s, const mission::Mission& m, Method method, mission::Arithmetic a,
                        const std::string& mission_sha256, const Progress& progress) {
  return fly_method(s, prepare_method(m, method), a, mission_sha256, progress);
}

void require_q31_tables(const std::string& mission_sha256) { (void)detail::compiled_q31_tables(mission_sha256); }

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
