// The metrics kept of each run and method: their names and where each one lives in Metrics, in the order
// of `hostsim run`'s metrics.json, and of a Monte Carlo campaign's runs.csv metric columns and
// statistics.json "metrics" (one list, so the three files cannot disagree). Private to hostsim/sim.
#pragma once

#include <optional>

#include "srpctl/hostsim/simulate.hpp"

namespace srpctl::hostsim::detail {

struct RunMetric {
  constexpr RunMetric(const char* n, double Metrics::*v) : name(n), value(v) {}
  constexpr RunMetric(const char* n, std::optional<double> Metrics::*v) : name(n), maybe(v) {}

  /// Absent: the run never settles (settling_time_s).
  std::optional<double> of(const Metrics& m) const { return value ? std::optional<double>(m.*value) : m.*maybe; }
  void set(Metrics& m, double v) const {
    if (value) {
      m.*value = v;
    } else {
      m.*maybe = v;
    }
  }
  /// The metric may be absent (runs.csv: an empty field).
  bool optional() const { return maybe != nullptr; }

  const char* name;
  double Metrics::*value = nullptr;
  std::optional<double> Metrics::*maybe = nullptr;
};

inline constexpr RunMetric kRunMetrics[] = {{"terminal_error_m", &Metrics::terminal_error_m},
                                            {"rms_error_m", &Metrics::rms_error_m},
                                            {"control_energy", &Metrics::control_energy},
                                            {"settling_time_s", &Metrics::settling_time_s},
                                            {"steady_state_error_m", &Metrics::steady_state_error_m},
                                            {"peak_error_m", &Metrics::peak_error_m}};

}  // namespace srpctl::hostsim::detail
