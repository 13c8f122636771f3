// The evidence runs, the signal maxima and the proposed ranges (range_proposal.hpp).
#include "srpctl/hostsim/range_proposal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "srpctl/control/errors.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/hostsim/dispersion.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "worker_pool.hpp"

namespace srpctl::hostsim {

namespace {

void fold(std::vector<SignalMaximum>& into, const std::vector<SignalMaximum>& other) {
  if (into.size() < other.size()) into.resize(other.size());
  for (std::size_t i = 0; i < other.size(); ++i)
    if (other[i].value > into[i].value) into[i] = other[i];
}

// The mission the evidence runs fly: the measurement range check lifted (range_proposal.hpp), IEEE only.
mission::Mission evidence_mission(const mission::Mission& m) {
  mission::Mission e = m;
  e.firmware.output_error_range.reset();
  e.firmware.arithmetics = {mission::Arithmetic::float64, mission::Arithmetic::float32};
  return e;
}

SignalMaxima fly_watched(const Scenario& s, const PreparedMethod& prepared, long run) {
  MaximaWatch watch(s.n, run, s.sample_time_s);
  (void)fly_method(s, prepared, mission::Arithmetic::float64, {},
                   [&watch](const StepSignals& signals) { watch(signals); });
  return watch.maxima();
}

std::optional<double> entry(const std::optional<Eigen::VectorXd>& v, Eigen::Index i) {
  if (!v || i >= v->size()) return std::nullopt;
  return (*v)(i);
}

}  // namespace

void MaximaWatch::operator()(const StepSignals& s) {
  if (!sized_) {
    maxima_.estimate.resize(static_cast<std::size_t>(nx_));
    maxima_.disturbance.resize(static_cast<std::size_t>(s.nz - nx_));
    maxima_.measurement.resize(static_cast<std::size_t>(s.ny));
    maxima_.command.resize(static_cast<std::size_t>(s.nu));
    sized_ = true;
  }
  const double t = static_cast<double>(s.k) * T_;  // as the trace's t (fly.hpp)
  for (Eigen::Index i = 0; i < s.nz; ++i) {
    SignalMaximum& m = i < nx_ ? maxima_.estimate[static_cast<std::size_t>(i)]
                               : maxima_.disturbance[static_cast<std::size_t>(i - nx_)];
    update(m, s.estimate[i], t);
  }
  if (s.valid)
    for (Eigen::Index i = 0; i < s.ny; ++i) update(maxima_.measurement[static_cast<std::size_t>(i)], s.deviation[i], t);
  for (Eigen::Index j = 0; j < s.nu; ++j) update(maxima_.command[static_cast<std::size_t>(j)], s.command[j], t);
}

void MaximaWatch::update(SignalMaximum& m, double v, double t) {
  const double a = std::fabs(v);
  if (!std::isfinite(a)) {
    maxima_.finite = false;
    return;
  }
  if (a > m.value) m = SignalMaximum{a, run_, t};
}

const char* to_string(FirmwareSignal signal) {
  switch (signal) {
    case FirmwareSignal::estimate:
      return "estimate";
    case FirmwareSignal::disturbance:
      return "disturbance estimate";
    case FirmwareSignal::measurement:
      return "measurement";
    case FirmwareSignal::command:
      return "command";
  }
  return "?";
}

int q31_frac_bits(FirmwareSignal signal) {
  switch (signal) {
    case FirmwareSignal::estimate:
    case FirmwareSignal::disturbance:
      return gaingen::kStateFracBits;
    case FirmwareSignal::measurement:
      return gaingen::kMeasurementFracBits;
    case FirmwareSignal::command:
      return gaingen::kCommandFracBits;
  }
  return gaingen::kStateFracBits;
}

const std::vector<SignalMaximum>& components(const SignalMaxima& m, FirmwareSignal signal) {
  switch (signal) {
    case FirmwareSignal::estimate:
      return m.estimate;
    case FirmwareSignal::disturbance:
      return m.disturbance;
    case FirmwareSignal::measurement:
      return m.measurement;
    case FirmwareSignal::command:
      return m.command;
  }
  return m.estimate;
}

std::vector<RangeBinding> range_bindings(const Scenario& s, const mission::FirmwareSection& fw, std::size_t nd_size,
                                         std::size_t ny_size, std::size_t nu_size) {
  const char* xyz[] = {"x", "y", "z"};
  const auto axis_name = [&](Eigen::Index i) {
    return s.physical && i < 3 ? std::string(xyz[i]) : std::to_string(i + 1);
  };
  std::vector<RangeBinding> plans;
  const auto source = [](FirmwareSignal signal, std::size_t i) { return RangeSource{signal, i}; };
  // An axis bounding these sources, declared d.
  const auto axis = [](RangeBinding& b, std::string name, std::vector<RangeSource> sources, std::optional<double> d) {
    RangeAxis ax;
    ax.name = std::move(name);
    for (const RangeSource& src : sources) ax.signals.emplace_back(to_string(src.signal));
    ax.declared = d;
    b.key.axes.push_back(std::move(ax));
    b.sources.push_back(std::move(sources));
  };
  const auto nu = static_cast<Eigen::Index>(nu_size);
  const auto nd = static_cast<Eigen::Index>(nd_size);
  const auto ny = static_cast<Eigen::Index>(ny_size);
  const std::string q29 = "Q" + std::to_string(gaingen::kStateFracBits);
  const std::string q30y = "Q" + std::to_string(gaingen::kMeasurementFracBits);
  const std::string q30u = "Q" + std::to_string(gaingen::kCommandFracBits);
  if (s.physical) {
    const int d = s.dimension;
    RangeBinding pos{{"position_error_range",
                      "m",
                      "the position estimate (" + q29 + " of the range) and the measurement (" + q30y +
                          "; beyond the range the firmware rejects it)",
                      {}},
                     {}};
    RangeBinding vel{{"velocity_error_range", "m/s", "the velocity estimate (" + q29 + " of the range)", {}}, {}};
    for (int i = 0; i < d; ++i) {
      const auto u = static_cast<std::size_t>(i);
      axis(pos, axis_name(i), {source(FirmwareSignal::estimate, u), source(FirmwareSignal::measurement, u)},
           entry(fw.state_error_range, i));
      axis(vel, "v" + axis_name(i), {source(FirmwareSignal::estimate, static_cast<std::size_t>(d + i))},
           entry(fw.state_error_range, d + i));
    }
    plans.push_back(std::move(pos));
    plans.push_back(std::move(vel));
  } else {
    RangeBinding st{{"state_error_range", "model units", "the state estimate (" + q29 + " of the range)", {}}, {}};
    RangeBinding out{{"output_error_range",
                      "model units",
                      "the measurement (" + q30y + " of the range; beyond it the firmware rejects it)",
                      {}},
                     {}};
    for (Eigen::Index i = 0; i < s.n; ++i)
      axis(st, axis_name(i), {source(FirmwareSignal::estimate, static_cast<std::size_t>(i))},
           entry(fw.state_error_range, i));
    for (Eigen::Index i = 0; i < ny; ++i)
      axis(out, axis_name(i), {source(FirmwareSignal::measurement, static_cast<std::size_t>(i))},
           entry(fw.output_error_range, i));
    plans.push_back(std::move(st));
    plans.push_back(std::move(out));
  }
  {
    RangeBinding cmd{
        {"command_range",
         "m/s^2",
         "the command after the firmware's limits (" + q30u + " of the range; the limits are stored in it)",
         {}},
        {}};
    for (Eigen::Index j = 0; j < nu; ++j)
      axis(cmd, axis_name(j), {source(FirmwareSignal::command, static_cast<std::size_t>(j))},
           entry(fw.command_range, j));
    plans.push_back(std::move(cmd));
  }
  if (nd > 0) {
    RangeBinding dist{{"disturbance_range", "m/s^2", "the disturbance estimate (" + q29 + " of the range)", {}}, {}};
    for (Eigen::Index j = 0; j < nd; ++j)
      axis(dist, axis_name(j), {source(FirmwareSignal::disturbance, static_cast<std::size_t>(j))},
           entry(fw.disturbance_range, j));
    plans.push_back(std::move(dist));
  }
  return plans;
}

void fold_maxima(SignalMaxima& into, const SignalMaxima& other) {
  fold(into.estimate, other.estimate);
  fold(into.disturbance, other.disturbance);
  fold(into.measurement, other.measurement);
  fold(into.command, other.command);
  into.finite = into.finite && other.finite;
}

std::string round_up_2_significant(double v) {
  if (!(v > 0.0) || !std::isfinite(v)) throw std::invalid_argument("round_up_2_significant: expected a finite v > 0");
  // The text of digits * 10^e, digits in 10 .. 99: fixed notation for 1e-3 <= value < 1e6, else d.de±X.
  const auto text = [](int digits, int e) {
    const std::string d = std::to_string(digits);
    const int lead = e + 1;  // value = d[0].d[1] * 10^lead
    if (lead < -3 || lead > 5) return d.substr(0, 1) + "." + d.substr(1) + "e" + std::to_string(lead);
    if (e >= 0) return d + std::string(static_cast<std::size_t>(e), '0') + ".0";
    if (e == -1) return d.substr(0, 1) + "." + d.substr(1);
    return "0." + std::string(static_cast<std::size_t>(-e - 2), '0') + d;
  };
  const auto value = [&](int digits, int e) { return std::strtod(text(digits, e).c_str(), nullptr); };
  int e = static_cast<int>(std::floor(std::log10(v))) - 1;
  int digits = static_cast<int>(std::ceil(v / std::pow(10.0, e)));
  // log10 and the quotient may be off by one ulp: bring digits into 10 .. 99, then make the text exact.
  while (digits >= 100) {
    digits = (digits + 9) / 10;
    ++e;
  }
  while (digits < 10) {
    digits *= 10;
    --e;
  }
  while (value(digits, e) < v) {
    if (++digits == 100) {
      digits = 10;
      ++e;
    }
  }
  for (;;) {  // the smallest such text
    const int below = digits == 10 ? 99 : digits - 1;
    const int e_below = digits == 10 ? e - 1 : e;
    if (value(below, e_below) < v) break;
    digits = below;
    e = e_below;
  }
  return text(digits, e);
}

void check_range_options(const mission::Mission& m, const RangeOptions& o) {
  if (!(o.margin > 1.0) || !std::isfinite(o.margin))
    throw std::invalid_argument("--margin: " + std::to_string(o.margin) +
                                ": expected a finite factor > 1 (default 2: one bit of headroom)");
  if (o.runs < 0 || o.runs > 10000000)
    throw std::invalid_argument("--runs: " + std::to_string(o.runs) + ": expected a number of runs from 0 to 10^7");
  if (o.runs > 0 && !m.montecarlo.declared)
    throw std::invalid_argument("--runs: " + std::to_string(o.runs) +
                                ": the mission has no [montecarlo] section to disperse the runs; expected "
                                "--runs 0 or a mission with [montecarlo] (docs/mission-format.md)");
  if (o.jobs < 1) throw std::invalid_argument("--jobs: " + std::to_string(o.jobs) + ": expected >= 1");
}

RangeProposal propose_ranges(const mission::Mission& m, const RangeOptions& o) {
  check_range_options(m, o);
  RangeProposal p;
  p.method = own_method(m);
  p.margin = o.margin;
  p.runs = o.runs;
  p.seed = o.seed;
  const mission::Mission ev = evidence_mission(m);
  const PreparedMethod prepared = prepare_method(ev, p.method, o.module);
  Scenario nominal = build_scenario(ev);
  nominal.record_trace = false;
  p.samples = nominal.samples + 1;
  p.sample_time_s = nominal.sample_time_s;
  p.nominal = fly_watched(nominal, prepared, -1);
  if (!p.nominal.finite)
    throw std::runtime_error(
        "the nominal run's signals are not finite (the loop diverges in double): no range holds them");
  p.all = p.nominal;
  if (o.runs > 0) {
    const int dimension = ev.plant.model == mission::PlantModel::explicit_matrices ? 0 : ev.plant.dimension;
    const auto run = [&](std::size_t i) -> std::optional<SignalMaxima> {
      const Dispersion d = draw_dispersion(ev.montecarlo, dimension, o.seed, static_cast<std::uint64_t>(i));
      try {
        const mission::Mission dm = dispersed_mission(ev, d);
        Scenario sc = dispersed_scenario(dm, d, nominal);
        SignalMaxima r = fly_watched(sc, prepared, static_cast<long>(i));
        if (r.finite) return r;
      } catch (const std::exception&) {
        // a dispersion outside the physical range, or a run that fails: counted, left out (header)
      }
      return std::nullopt;
    };
    for (const std::optional<SignalMaxima>& r : detail::run_indexed(static_cast<std::size_t>(o.runs), o.jobs, run)) {
      if (r) {
        fold_maxima(p.all, *r);
      } else {
        ++p.failed_runs;
      }
    }
  }

  // The keys and what each axis bounds (range_bindings).
  const Scenario& s = nominal;
  const mission::FirmwareSection& fw = m.firmware;
  const std::size_t nd = p.nominal.disturbance.size();
  std::vector<RangeBinding> plans = range_bindings(s, fw, nd, p.nominal.measurement.size(), p.nominal.command.size());

  // Evidence and proposal per axis.
  for (std::size_t k = 0; k < plans.size(); ++k) {
    RangeKey key = std::move(plans[k].key);
    double largest_proposal = 0.0;
    std::vector<std::size_t> zero_axes;
    for (std::size_t a = 0; a < key.axes.size(); ++a) {
      RangeAxis& ax = key.axes[a];
      for (const RangeSource& sp : plans[k].sources[a]) {
        const SignalMaximum& all = components(p.all, sp.signal)[sp.index];
        const SignalMaximum& nom = components(p.nominal, sp.signal)[sp.index];
        if (ax.seen_signal.empty() || all.value > ax.seen.value) {
          ax.seen = all;
          ax.seen_signal = to_string(sp.signal);
        }
        if (ax.nominal_signal.empty() || nom.value > ax.nominal.value) {
          ax.nominal = nom;
          ax.nominal_signal = to_string(sp.signal);
        }
      }
      if (ax.seen.value > 0.0) {
        ax.proposed_text = round_up_2_significant(ax.seen.value * o.margin);
        ax.proposed = std::strtod(ax.proposed_text.c_str(), nullptr);
        largest_proposal = std::max(largest_proposal, ax.proposed);
      } else {
        zero_axes.push_back(a);
      }
    }
    for (const std::size_t a : zero_axes) {  // a signal that stayed 0 (header)
      RangeAxis& ax = key.axes[a];
      const double v = ax.declared ? *ax.declared : largest_proposal > 0.0 ? largest_proposal : 1.0;
      ax.proposed_text = round_up_2_significant(v);
      ax.proposed = std::strtod(ax.proposed_text.c_str(), nullptr);
    }
    p.keys.push_back(std::move(key));
  }

  // gaingen's tables with the proposed ranges, and with the declared ones.
  const auto vector_of = [&](const char* name) {
    for (const RangeKey& key : p.keys) {
      if (key.key != name) continue;
      Eigen::VectorXd v(static_cast<Eigen::Index>(key.axes.size()));
      for (std::size_t a = 0; a < key.axes.size(); ++a) v(static_cast<Eigen::Index>(a)) = key.axes[a].proposed;
      return v;
    }
    return Eigen::VectorXd();
  };
  mission::Mission pm = m;
  if (s.physical) {
    const Eigen::VectorXd pos = vector_of("position_error_range"), vel = vector_of("velocity_error_range");
    pm.firmware.state_error_range = Eigen::VectorXd(pos.size() + vel.size());
    *pm.firmware.state_error_range << pos, vel;
    pm.firmware.output_error_range = pos;
  } else {
    pm.firmware.state_error_range = vector_of("state_error_range");
    pm.firmware.output_error_range = vector_of("output_error_range");
  }
  pm.firmware.command_range = vector_of("command_range");
  if (nd > 0) pm.firmware.disturbance_range = vector_of("disturbance_range");
  const gaingen::Design design = gaingen::design(pm);
  try {
    p.proposed_tables = gaingen::quantize(design, pm);
  } catch (const control::InfeasibleError& e) {
    p.proposed_tables_error = e.what();
  }
  if (fw.state_error_range && fw.output_error_range && fw.command_range && (nd == 0 || fw.disturbance_range)) {
    try {
      p.declared_tables = gaingen::quantize(design, m);
    } catch (const control::InfeasibleError&) {
      // reported as absent: the declared ranges are refused by gaingen as they stand
    }
  }
  return p;
}

std::vector<std::string> exceeded_ranges(const RangeProposal& p) {
  std::vector<std::string> out;
  for (const RangeKey& key : p.keys) {
    for (const RangeAxis& ax : key.axes) {
      if (!ax.declared || !(ax.nominal.value > *ax.declared)) continue;
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "firmware.%s: declared %.6g %s (axis %s), the nominal run reaches %.6g (%s at t = %.6g s); "
                    "proposed %s",
                    key.key.c_str(), *ax.declared, key.unit.c_str(), ax.name.c_str(), ax.nominal.value,
                    ax.nominal_signal.c_str(), ax.nominal.t_s, ax.proposed_text.c_str());
      out.emplace_back(buf);
    }
  }
  return out;
}

}  // namespace srpctl::hostsim
