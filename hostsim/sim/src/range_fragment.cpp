// The [firmware] fragment of a range proposal, as TOML with its evidence in comments (range_proposal.hpp).
#include <charconv>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "srpctl/hostsim/range_proposal.hpp"
#include "srpctl/mission/names.hpp"

namespace srpctl::hostsim {

namespace {

__attribute__((format(printf, 1, 2))) std::string format(const char* fmt, ...) {
  char buf[1024];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buf, sizeof buf, fmt, args);
  va_end(args);
  return buf;
}

// The shortest text that reads back as v (exact evidence in the comments), a TOML float: with a '.' or an
// exponent.
std::string toml_float(double v) {
  char buf[32];
  std::string s(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);  // shortest round trip (as the CSVs)
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string where(const SignalMaximum& m) {
  return (m.run < 0 ? std::string("nominal run") : "Monte Carlo run " + std::to_string(m.run)) +
         ", t = " + toml_float(m.t_s) + " s";
}

std::string table_formats(const gaingen::QuantizedDesign& q) {
  std::string out;
  for (const gaingen::QuantizedMatrix* m : {&q.phi_minus_i, &q.gamma, &q.c, &q.l, &q.k, &q.init})
    out += (out.empty() ? "" : ", ") + m->name + " Q" + std::to_string(m->frac_bits);
  return out;
}

}  // namespace

std::string range_fragment(const RangeProposal& p, const mission::Mission& m, const std::string& title) {
  std::string out;
  out += "# [firmware] for mission \"" + m.mission.name + "\" (" + title + "), proposed by hostsim ranges from\n";
  out += format("# double-precision runs of method %s (the mission's own design, firmware in the loop), %ld samples",
                to_string(p.method), p.samples);
  out += format(" of %.6g s:\n#   the nominal run", p.sample_time_s);
  if (p.runs > 0) {
    out += format(" and %ld Monte Carlo runs (seed %llu, [montecarlo]'s dispersions", p.runs,
                  static_cast<unsigned long long>(p.seed));
    out += p.failed_runs > 0 ? format("; %ld failed and left out)", p.failed_runs) : std::string(")");
  }
  out += ".\n";
  out += format(
      "# Each range is the largest magnitude seen x margin %.6g, rounded up to 2 significant digits: the margin\n"
      "# is headroom against a run not seen (2 = one bit; gaingen picks the tables' Q formats by powers of two).\n"
      "# Replace the mission's [firmware] section with this one (docs/hostsim.md, \"Proposing fixed-point ranges\").\n",
      p.margin);
  out += "[firmware]\n";
  out += "arithmetics = [";
  for (std::size_t i = 0; i < m.firmware.arithmetics.size(); ++i)
    out += (i ? ", \"" : "\"") + std::string(mission::to_string(m.firmware.arithmetics[i])) + "\"";
  out += "]\n";
  for (const RangeKey& key : p.keys) {
    out += "# " + key.key + " [" + key.unit + "]: " + key.meaning + "\n";
    for (const RangeAxis& ax : key.axes) {
      std::string line = "#   " + ax.name + ": ";
      if (ax.seen.value > 0.0) {
        line += "seen " + toml_float(ax.seen.value) + " (" + ax.seen_signal + ", " + where(ax.seen) + ")";
        if (ax.seen.run >= 0) line += ", nominal run " + toml_float(ax.nominal.value);
        line += format(" x %.6g -> %s", p.margin, ax.proposed_text.c_str());
      } else {
        line += "0 in every run -> " + ax.proposed_text + (ax.declared ? " (the declared value)" : "");
      }
      if (ax.declared) {
        line += "; declared " + toml_float(*ax.declared) + ": ";
        if (ax.nominal.value > *ax.declared) {
          line += "too small, the nominal run exceeds it";
        } else if (ax.seen.value > *ax.declared) {
          line += "too small, a Monte Carlo run exceeds it";
        } else {
          line += ax.seen.value > 0.0 ? format("holds (%.3g x the largest seen)", *ax.declared / ax.seen.value)
                                      : std::string("holds");
        }
      } else {
        line += "; not declared";
      }
      out += line + "\n";
    }
    out += key.key + " = ";
    if (key.axes.size() == 1) {
      out += key.axes[0].proposed_text;
    } else {
      out += "[";
      for (std::size_t a = 0; a < key.axes.size(); ++a) out += (a ? ", " : "") + key.axes[a].proposed_text;
      out += "]";
    }
    out += "\n";
  }
  if (m.firmware.innovation_gate_m) {
    out += "innovation_gate = " + toml_float(*m.firmware.innovation_gate_m) + "\n";
    out += "max_consecutive_rejections = " + std::to_string(m.firmware.max_consecutive_rejections) + "\n";
  }
  if (p.proposed_tables) {
    const gaingen::QuantizedDesign& q = *p.proposed_tables;
    out += "# gaingen's q31 tables with these ranges: " + table_formats(q) + ";\n";
    out += format("#   quantized loop spectral radius %.6g, rounding bound on the command %.3g m/s^2 (largest axis)\n",
                  q.loop_spectral_radius, q.rounding_bound_command.size() ? q.rounding_bound_command.maxCoeff() : 0.0);
  } else {
    out += "# gaingen refuses these ranges for q31: " + p.proposed_tables_error + "\n";
  }
  if (p.declared_tables) {
    const gaingen::QuantizedDesign& q = *p.declared_tables;
    out += "#   with the declared ranges: " + table_formats(q) + ";\n";
    out += format("#   spectral radius %.6g, rounding bound on the command %.3g m/s^2\n", q.loop_spectral_radius,
                  q.rounding_bound_command.size() ? q.rounding_bound_command.maxCoeff() : 0.0);
  }
  return out;
}

}  // namespace srpctl::hostsim
