// hostsim: the double-precision truth model and every way to run the firmware against it.
//   hostsim run MISSION.toml --out DIR [--method NAME|all] [--arith double|float|q31]
// flies the methods (srpctl/hostsim/simulate.hpp) and writes DIR/<method>.csv and DIR/metrics.json
// (design.md 2.4, docs/hostsim.md), a summary table on stdout, progress on stderr when it is a terminal.
// Exit status: 0; 2 bad input (mission errors as FILE:LINE:COL: error: KEY: ..., unknown method or
// arithmetic, dimensions or q31 tables not compiled in); 3 the method's design is infeasible (with
// --method all such a method is listed under "unavailable" instead); 1 anything else. Nothing is written
// unless every requested output was computed.
//   hostsim lambert --mu MU --r1 X,Y[,Z] --r2 X,Y[,Z] --tof T [--revs M] [--retrograde]
// prints {"solutions": [{"revs": N, "branch": "low"|"high"|null, "v1": [...], "v2": [...]}, ...]} for
// every N = 0..M (N = 0 first, then the low and high branch of each N), in the units of MU (km^3/s^2
// with km and s, m^3/s^2 with m and s, or canonical units). 2D input (z = 0) gives 2D velocities.
// Exit status (design.md 2.4): 0; 2 bad input (tof <= 0, |r| = 0, 0 or 180 degree transfer, non-finite
// or malformed numbers); 3 more revolutions than the time of flight allows; 1 anything else.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "srpctl/astro/lambert.hpp"
#include "srpctl/control/errors.hpp"
#include "srpctl/gaingen/sha256.hpp"
#include "srpctl/hostsim/output.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/mission/atomic_file.hpp"
#include "srpctl/mission/input_error.hpp"
#include "srpctl/mission/mission.hpp"
#include "srpctl/placement/place.hpp"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitOther = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitInfeasible = 3;

struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

Eigen::Vector3d position(const std::vector<double>& v, const char* name) {
  if (v.size() != 2 && v.size() != 3) {
    throw BadInput(std::string(name) + ": expected 2 or 3 comma-separated components, got " + std::to_string(v.size()));
  }
  for (const double x : v) {
    if (!std::isfinite(x)) throw BadInput(std::string(name) + ": components must be finite numbers");
  }
  return Eigen::Vector3d(v[0], v[1], v.size() == 3 ? v[2] : 0.0);
}

nlohmann::json components(const Eigen::Vector3d& v, std::size_t dimension) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < dimension; ++i) out.push_back(v(static_cast<Eigen::Index>(i)));
  return out;
}

int lambert(double mu, const std::vector<double>& r1_in, const std::vector<double>& r2_in, double tof, int revs,
            bool retrograde) {
  try {
    if (r1_in.size() != r2_in.size()) throw BadInput("--r1 and --r2 must have the same number of components");
    if (revs < 0) throw BadInput("--revs: expected a revolution count >= 0");
    if (!std::isfinite(mu) || mu <= 0.0) throw BadInput("--mu: expected a finite gravitational parameter > 0");
    if (!std::isfinite(tof) || tof <= 0.0) throw BadInput("--tof: expected a finite time of flight > 0");
    const Eigen::Vector3d r1 = position(r1_in, "--r1");
    const Eigen::Vector3d r2 = position(r2_in, "--r2");
    const int feasible = srpctl::astro::lambert_max_revolutions(mu, r1, r2, tof, retrograde);
    if (revs > feasible) {
      std::cerr << "hostsim lambert: error: --revs " << revs << " is infeasible: a time of flight of " << tof
                << " allows at most " << feasible << " revolution(s)\n";
      return kExitInfeasible;
    }
    const auto solutions = srpctl::astro::solve_lambert(mu, r1, r2, tof, revs, retrograde);
    nlohmann::json out;
    out["solutions"] = nlohmann::json::array();
    for (const auto& s : solutions) {
      nlohmann::json j;
      j["revs"] = s.revs;
      j["branch"] = s.branch == srpctl::astro::LambertBranch::none ? nlohmann::json(nullptr)
                                                                   : nlohmann::json(srpctl::astro::to_string(s.branch));
      j["v1"] = components(s.v1, r1_in.size());
      j["v2"] = components(s.v2, r1_in.size());
      out["solutions"].push_back(j);
    }
    std::cout << out.dump(2) << "\n";
    return kExitOk;
  } catch (const BadInput& e) {
    std::cerr << "hostsim lambert: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const srpctl::astro::LambertError& e) {
    std::cerr << "hostsim lambert: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "hostsim lambert: error: " << e.what() << "\n";
    return kExitOther;
  }
}

struct RunOptions {
  std::string mission_file;
  std::string out_dir;
  std::string method = "all";
  std::string arith = "double";
};

int run(const RunOptions& o) {
  namespace hs = srpctl::hostsim;
  namespace ms = srpctl::mission;
  const auto fail = [&](const std::string& what, int status) {
    std::cerr << o.mission_file << ": error: " << what << "\n";
    return status;
  };
  std::vector<hs::Method> methods;
  if (o.method == "all") {
    methods.assign(std::begin(hs::kAllMethods), std::end(hs::kAllMethods));
  } else if (const auto m = hs::parse_method(o.method)) {
    methods.push_back(*m);
  } else {
    std::cerr << "hostsim run: error: --method: unknown method \"" << o.method
              << "\"; expected all, open-loop, lqr, observer, observer-lqr, observer-lqr-dob or hinf\n";
    return kExitBadInput;
  }
  ms::Arithmetic arith = ms::Arithmetic::float64;
  if (o.arith == "float") {
    arith = ms::Arithmetic::float32;
  } else if (o.arith == "q31") {
    arith = ms::Arithmetic::q31;
  } else if (o.arith != "double") {
    std::cerr << "hostsim run: error: --arith: unknown arithmetic \"" << o.arith
              << "\"; expected double, float or q31\n";
    return kExitBadInput;
  }
  const bool progress_shown = isatty(STDERR_FILENO) == 1;
  try {
    const std::string bytes = ms::read_mission_file(o.mission_file);
    const ms::Mission mission = ms::parse_mission(bytes, o.mission_file);
    const std::string sha = srpctl::gaingen::sha256_hex(bytes);
    if (arith == ms::Arithmetic::q31) hs::require_q31_tables(sha);
    const hs::Scenario scenario = hs::build_scenario(mission);
    std::vector<hs::MethodResult> results;
    std::vector<hs::Unavailable> unavailable;
    const bool all = o.method == "all";
    for (const hs::Method m : methods) {
      hs::Progress progress;
      if (progress_shown) {
        progress = [m](double f) {
          std::fprintf(stderr, "\rhostsim run: %-17s %3d%%", hs::to_string(m), static_cast<int>(100.0 * f));
        };
      }
      try {
        results.push_back(hs::run_method(scenario, mission, m, arith, sha, progress));
      } catch (const srpctl::control::InfeasibleError& e) {
        if (!all)
          return fail(std::string("method ") + hs::to_string(m) + ": design infeasible: " + e.what(), kExitInfeasible);
        unavailable.push_back({m, std::string("design infeasible: ") + e.what()});
      } catch (const srpctl::placement::PlacementError& e) {
        if (!all)
          return fail(std::string("method ") + hs::to_string(m) + ": design infeasible: " + e.what(), kExitInfeasible);
        unavailable.push_back({m, std::string("design infeasible: ") + e.what()});
      } catch (const hs::Unsupported& e) {
        if (!all) return fail(std::string("method ") + hs::to_string(m) + ": " + e.what(), kExitBadInput);
        unavailable.push_back({m, e.what()});
      }
      if (progress_shown) std::fprintf(stderr, "\n");
    }
    if (results.empty()) return fail("no method could be run", kExitInfeasible);
    // Everything is computed before the first byte is written.
    std::vector<std::pair<std::string, std::string>> files;
    for (const hs::MethodResult& r : results)
      files.emplace_back(std::string(hs::to_string(r.method)) + ".csv", hs::trace_csv(scenario, r));
    files.emplace_back("metrics.json", hs::metrics_json(scenario, results, unavailable));
    const std::string table = hs::summary_table(scenario, results, unavailable);
    // Each file is staged whole (write_file_atomically) under a hidden name, and only when every one is
    // staged are they renamed into place: a failure while writing (disk full) leaves none of them.
    std::filesystem::create_directories(o.out_dir);
    const std::filesystem::path dir(o.out_dir);
    std::vector<std::filesystem::path> staged;
    try {
      for (const auto& [name, text] : files) {
        staged.push_back(dir / ("." + name + ".hostsim-staged"));
        ms::write_file_atomically(staged.back(), text);
      }
    } catch (...) {
      std::error_code ignored;
      for (const auto& path : staged) std::filesystem::remove(path, ignored);
      throw;
    }
    for (std::size_t i = 0; i < files.size(); ++i) std::filesystem::rename(staged[i], dir / files[i].first);
    std::cout << "mission " << mission.mission.name << " (" << ms::to_string(mission.plant.model) << " plant, "
              << scenario.samples << " samples of " << scenario.sample_time_s << " s, arithmetic " << o.arith << ")\n"
              << table;
    return kExitOk;
  } catch (const ms::InputError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const srpctl::astro::LambertError& e) {
    // The arc depends on several keys together (positions, time of flight, revolutions): no one position.
    std::cerr << o.mission_file << ":0:0: error: guidance: no reference arc: " << e.what()
              << "; expected a target, time of flight and revolution count that a Lambert arc can meet\n";
    return kExitBadInput;
  } catch (const hs::Unsupported& e) {
    return fail(e.what(), kExitBadInput);
  } catch (const srpctl::control::InfeasibleError& e) {
    return fail(std::string("design infeasible: ") + e.what(), kExitInfeasible);
  } catch (const std::exception& e) {
    return fail(e.what(), kExitOther);
  }
}

// `hostsim report DIR`: the figures are matplotlib's, so the page is drawn by Debian's Python
// (hostsim/report/make_report.py); this process becomes that one and its exit status is the report's.
int report(const std::string& dir, const std::string& design, const std::string& drift) {
  std::vector<std::string> args{SRPCTL_PYTHON, SRPCTL_REPORT_SCRIPT, dir};
  for (const auto& [flag, value] : {std::pair{"--design", design}, std::pair{"--drift", drift}}) {
    if (value.empty()) continue;
    args.push_back(flag);
    args.push_back(value);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(SRPCTL_PYTHON, argv.data());
  std::fprintf(stderr, "hostsim report: error: cannot run %s: %s\n", SRPCTL_PYTHON, std::strerror(errno));
  return kExitOther;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hostsim: the truth model (orbit, SRP, Lambert guidance) and the firmware in the loop"};
  app.require_subcommand(1);
  double mu = 0.0;
  double tof = 0.0;
  int revs = 0;
  bool retrograde = false;
  std::vector<double> r1, r2;
  CLI::App* cmd = app.add_subcommand("lambert", "solve Lambert's problem; prints JSON");
  cmd->add_option("--mu", mu, "gravitational parameter (its units set all others)")->required();
  cmd->add_option("--r1", r1, "initial position X,Y[,Z]")->required()->delimiter(',');
  cmd->add_option("--r2", r2, "final position X,Y[,Z]")->required()->delimiter(',');
  cmd->add_option("--tof", tof, "time of flight")->required();
  cmd->add_option("--revs", revs, "largest number of full revolutions (default 0)");
  cmd->add_flag("--retrograde", retrograde, "retrograde transfer (angular momentum along -z)");
  RunOptions run_options;
  CLI::App* run_cmd = app.add_subcommand(
      "run", "fly the methods against the truth model; writes DIR/<method>.csv and DIR/metrics.json");
  run_cmd->add_option("mission", run_options.mission_file, "mission file (TOML)")->required();
  run_cmd->add_option("--out", run_options.out_dir, "output directory (created if missing)")->required();
  run_cmd->add_option("--method", run_options.method,
                      "open-loop, lqr, observer, observer-lqr, observer-lqr-dob, hinf or all (default)");
  run_cmd->add_option("--arith", run_options.arith, "firmware arithmetic: double (default), float or q31");
  std::string report_dir, report_design, report_drift;
  CLI::App* report_cmd =
      app.add_subcommand("report", "write DIR/report.html and DIR/figures/ from a run's outputs and design.json");
  report_cmd->add_option("dir", report_dir, "a `hostsim run` output directory (with design.json or gains/design.json)")
      ->required();
  report_cmd->add_option("--design", report_design,
                         "design.json to use (default: DIR/design.json, then DIR/gains/design.json)");
  report_cmd->add_option("--drift", report_drift,
                         "an open-loop run of missions/srp-drift-24h.toml (the paper's figure 1)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? kExitOk : kExitBadInput;
  }
  if (*run_cmd) return run(run_options);
  if (*report_cmd) return report(report_dir, report_design, report_drift);
  return lambert(mu, r1, r2, tof, revs, retrograde);
}
