// The fixed-point firmware compared with its design (fixed_point.hpp).
#include "srpctl/hostsim/fixed_point.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

#include "module_step.hpp"

namespace srpctl::hostsim {

bool FixedPointCheck::firmware_holds() const {
  return estimate_range_steps == 0 && innovation_range_steps == 0 && (command_range_steps == 0 || command_limited);
}

bool FixedPointCheck::ranges_hold() const { return first_exceeded() == nullptr && firmware_holds(); }

const FixedPointSignal* FixedPointCheck::first_exceeded() const {
  for (const FixedPointSignal& s : signals)
    if (!s.holds()) return &s;
  return nullptr;
}

namespace {

// The q31 format's largest magnitude for a range r: (2^31 - 1) 2^-F r, as the firmware's conversion to SI
// gives it (to_double(raw) * r, exact raw * 2^-F then one rounding).
double format_limit(double range, int frac_bits) { return std::ldexp(2147483647.0, -frac_bits) * range; }

}  // namespace

FixedPointWatch::FixedPointWatch(const Scenario& s, const mission::FirmwareSection& fw)
    : scenario_(&s), firmware_(fw), maxima_(s.n, -1, s.sample_time_s) {}

void FixedPointWatch::operator()(const StepSignals& s) {
  maxima_(s);
  if ((s.status_word >> fw::status_bit::kRangeExceeded) & 1u) ++range_exceeded_steps_;
  const Eigen::Index nx = scenario_->n;
  if (!sized_) {
    bindings_ = range_bindings(*scenario_, firmware_, static_cast<std::size_t>(s.nz - nx),
                               static_cast<std::size_t>(s.ny), static_cast<std::size_t>(s.nu));
    for (const RangeBinding& b : bindings_) {
      std::vector<std::vector<Bound>> axes;
      for (std::size_t a = 0; a < b.sources.size(); ++a) {
        std::vector<Bound> bounds;
        for (const RangeSource& src : b.sources[a]) {
          const std::optional<double>& d = b.key.axes[a].declared;
          // Within one LSB (2^-F r) of the largest magnitude: |v| >= (2^31 - 2) 2^-F r, exact as format_limit.
          const double near =
              d ? std::ldexp(2147483646.0, -q31_frac_bits(src.signal)) * *d : std::numeric_limits<double>::infinity();
          bounds.push_back(Bound{src, near, 0});
        }
        axes.push_back(std::move(bounds));
      }
      bounds_.push_back(std::move(axes));
    }
    sized_ = true;
  }
  for (auto& axes : bounds_) {
    for (auto& bounds : axes) {
      for (Bound& b : bounds) {
        double v = 0.0;
        switch (b.source.signal) {
          case FirmwareSignal::estimate:
            v = s.estimate[static_cast<Eigen::Index>(b.source.index)];
            break;
          case FirmwareSignal::disturbance:
            v = s.estimate[nx + static_cast<Eigen::Index>(b.source.index)];
            break;
          case FirmwareSignal::measurement:
            if (!s.valid) continue;
            v = s.deviation[static_cast<Eigen::Index>(b.source.index)];
            break;
          case FirmwareSignal::command:
            v = s.command[static_cast<Eigen::Index>(b.source.index)];
            break;
        }
        if (std::fabs(v) >= b.near_limit) ++b.at_limit;
      }
    }
  }
}

FixedPointCheck FixedPointWatch::result(const fw::StepCounters& after_run) const {
  FixedPointCheck c;
  c.range_exceeded_steps = range_exceeded_steps_;
  c.estimate_range_steps = after_run.estimate_range_steps;
  c.innovation_range_steps = after_run.innovation_range_steps;
  c.command_range_steps = after_run.command_range_steps;
  c.command_limited = scenario_->mission->actuators.max_acceleration_m_s2.has_value();
  for (std::size_t k = 0; k < bindings_.size(); ++k) {
    const RangeBinding& b = bindings_[k];
    for (std::size_t a = 0; a < b.sources.size(); ++a) {
      for (std::size_t i = 0; i < b.sources[a].size(); ++i) {
        const RangeSource& src = b.sources[a][i];
        const SignalMaximum& m = components(maxima_.maxima(), src.signal)[src.index];
        FixedPointSignal f;
        f.key = b.key.key;
        f.unit = b.key.unit;
        f.axis = b.key.axes[a].name;
        f.signal = to_string(src.signal);
        f.max_abs = m.value;
        f.t_s = m.t_s;
        f.declared = b.key.axes[a].declared;
        f.limit = f.declared ? format_limit(*f.declared, q31_frac_bits(src.signal)) : 0.0;
        f.samples_at_limit = bounds_[k][a][i].at_limit;
        c.signals.push_back(std::move(f));
      }
    }
  }
  return c;
}

namespace {

// largest[i % width] = max(largest[i % width], |a_i - b_i|) over rows of `width` entries; a NaN difference stays.
void keep_largest(std::vector<double>& largest, const double* a, const double* b, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    double& o = largest[i % largest.size()];
    const double diff = std::fabs(a[i] - b[i]);
    if (diff > o || std::isnan(diff)) o = std::isnan(o) ? o : diff;
  }
}

// The per-component maxima and the command's largest, also against the thrusters' limit.
ReferenceDifference with_maxima(std::vector<double> command, std::vector<double> state, std::vector<double> estimate,
                                const mission::Mission& m) {
  ReferenceDifference d{std::move(command), std::move(state), std::move(estimate), 0.0, std::nullopt};
  for (const double v : d.command) d.max_command = std::max(d.max_command, v);
  if (m.actuators.max_acceleration_m_s2 && !d.command.empty()) {
    double of = 0.0;
    const Eigen::VectorXd& limit = *m.actuators.max_acceleration_m_s2;
    for (std::size_t j = 0; j < d.command.size() && static_cast<Eigen::Index>(j) < limit.size(); ++j)
      of = std::max(of, d.command[j] / limit(static_cast<Eigen::Index>(j)));
    d.max_command_of_limit = of;
  }
  return d;
}

}  // namespace

ReferenceDifference reference_difference(const Trace& r, const Trace& ref, const mission::Mission& m) {
  if (r.rows != ref.rows || r.n != ref.n || r.nz != ref.nz || r.nu != ref.nu)
    throw std::invalid_argument("reference_difference: the traces differ in rows or sizes");
  const auto largest = [](const std::vector<double>& a, const std::vector<double>& b, Eigen::Index width) {
    std::vector<double> out(static_cast<std::size_t>(width), 0.0);
    keep_largest(out, a.data(), b.data(), a.size());
    return out;
  };
  return with_maxima(r.nu > 0 ? largest(r.command, ref.command, r.nu) : std::vector<double>{},
                     r.n > 0 ? largest(r.x, ref.x, r.n) : std::vector<double>{},
                     r.nz > 0 ? largest(r.z, ref.z, r.nz) : std::vector<double>{}, m);
}

SameInputComparison::SameInputComparison(const PreparedMethod& prepared, mission::Arithmetic a,
                                         const mission::Mission& m)
    : lane_(std::make_unique<detail::ModuleStep>(prepared, a, true, false)), mission_(&m) {}

SameInputComparison::~SameInputComparison() = default;

void SameInputComparison::operator()(const StepSignals& s) {
  // The delivered bits, also when flagged invalid: what the double step was given.
  const detail::MeasurementVector y = Eigen::Map<const Eigen::VectorXd>(s.y, s.ny);
  const detail::StepOutput o = (*lane_)(y, s.valid);
  if (command_.size() != static_cast<std::size_t>(s.nu)) {  // the first step
    command_.assign(static_cast<std::size_t>(s.nu), 0.0);
    estimate_.assign(static_cast<std::size_t>(s.nz), 0.0);
  }
  if (s.nu > 0) keep_largest(command_, o.command.data(), s.command, static_cast<std::size_t>(s.nu));
  if (s.nz > 0) keep_largest(estimate_, o.estimate.data(), s.estimate, static_cast<std::size_t>(s.nz));
}

ReferenceDifference SameInputComparison::result() const { return with_maxima(command_, {}, estimate_, *mission_); }

void thin_trace(Trace& tr, long every) {
  if (every <= 1 || tr.rows == 0) return;
  const auto rows = static_cast<std::size_t>(tr.rows);
  std::vector<std::size_t> keep;
  for (std::size_t k = 0; k < rows; ++k)
    if (k % static_cast<std::size_t>(every) == 0 || k + 1 == rows) keep.push_back(k);
  const auto thin = [&](auto& v) {
    if (v.empty()) return;
    const std::size_t width = v.size() / rows;
    std::size_t at = 0;
    for (const std::size_t k : keep)
      for (std::size_t i = 0; i < width; ++i) v[at++] = v[k * width + i];
    v.resize(at);
  };
  thin(tr.t);
  thin(tr.x);
  thin(tr.e);
  thin(tr.z);
  thin(tr.command);
  thin(tr.u);
  thin(tr.y);
  thin(tr.valid);
  thin(tr.used);
  thin(tr.rejection);
  thin(tr.degraded);
  thin(tr.saturated);
  tr.rows = static_cast<long>(keep.size());
}

std::vector<std::string> exceeded_range_warnings(const FixedPointCheck& c, const std::string& mission_file) {
  std::vector<std::string> out;
  for (const FixedPointSignal& s : c.signals) {
    if (s.holds()) continue;
    std::string effect;
    if (s.signal == to_string(FirmwareSignal::measurement)) {
      effect = "the firmware rejects such measurements as out of range";
    } else if (s.samples_at_limit > 0) {
      effect = "the q31 " + s.signal + " saturates";
    } else {
      effect = "beyond the design's range, within the q31 format's headroom";
    }
    char buf[768];
    std::snprintf(buf, sizeof buf,
                  "firmware.%s (axis %s) declared %.6g %s, reached %.6g (%s at t = %.6g s; q31 limit %.6g, %ld "
                  "samples at it): %s (run hostsim ranges %s for a proposal)",
                  s.key.c_str(), s.axis.c_str(), *s.declared, s.unit.c_str(), s.max_abs, s.signal.c_str(), s.t_s,
                  s.limit, s.samples_at_limit, effect.c_str(), mission_file.c_str());
    out.emplace_back(buf);
  }
  if (!c.firmware_holds()) {
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "the firmware reported range_exceeded in %ld steps (a sum of the step saturated; steps by class: "
                  "estimate %u, innovation %u, command %u): widen the ranges of those signals (run hostsim ranges "
                  "%s for a proposal)",
                  c.range_exceeded_steps, static_cast<unsigned>(c.estimate_range_steps),
                  static_cast<unsigned>(c.innovation_range_steps), static_cast<unsigned>(c.command_range_steps),
                  mission_file.c_str());
    out.emplace_back(buf);
  }
  return out;
}

}  // namespace srpctl::hostsim
