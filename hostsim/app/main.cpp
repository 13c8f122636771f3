// hostsim: the double-precision truth model and every way to run the firmware against it.
//   hostsim run MISSION.toml --out DIR [--method NAME|own|all] [--arith double|float|q31] [--steps N]
//               [--sensor-faults SPEC] [--every N] [--golden]
// flies the methods (srpctl/hostsim/simulate.hpp) and writes DIR/<method>.csv and DIR/metrics.json
// (docs/design.md 2.4, docs/hostsim.md), a summary table on stdout, progress on stderr when it is a terminal.
// --steps flies only the first N samples; --sensor-faults injects faults into the delivered measurement;
// --every N writes only samples 0, N, 2N, ... and the last to the CSVs (the metrics use every sample);
// --golden also writes DIR/<method>-<arith>.trace and .expected (docs/trace-format.md).
// Exit status (srpctl/mission/exit_status.hpp): 0; 2 bad input (mission errors as FILE:LINE:COL: error:
// KEY: ..., unknown method or arithmetic, dimensions or q31 tables not compiled in); 3 the method's design
// is infeasible (with --method all such a method is listed under "unavailable" instead); 1 anything else.
// Nothing is written unless every requested output was computed.
//   hostsim montecarlo MISSION.toml --runs N --seed S [--jobs J] [--shard K/M] [--method NAME|all]
//                      [--arith A] [--diverged-above M] --out DIR
//   hostsim merge DIR1 DIR2 ... --out DIR
// a dispersed campaign and the merge of its shards (docs/montecarlo.md); exit 2 for bad input (runs <= 0,
// bad shard spec, shards of different campaigns, --out holding another campaign or a killed writer's
// temporaries), 3 infeasible design, 1 other (a full disk), 128+N stopped by signal N (SIGTERM, SIGINT);
// nothing written on failure.
//   hostsim lambert --mu MU --r1 X,Y[,Z] --r2 X,Y[,Z] --tof T [--revs M] [--retrograde]
// prints {"solutions": [{"revs": N, "branch": "low"|"high"|null, "v1": [...], "v2": [...]}, ...]} for
// every N = 0..M (N = 0 first, then the low and high branch of each N), in the units of MU (km^3/s^2
// with km and s, m^3/s^2 with m and s, or canonical units). 2D input (z = 0) gives 2D velocities.
// Exit status (docs/design.md 2.4): 0; 2 bad input (tof <= 0, |r| = 0, 0 or 180 degree transfer, non-finite
// or malformed numbers); 3 more revolutions than the time of flight allows; 1 anything else.
//   hostsim ranges MISSION.toml [--margin M] [--runs N] [--seed S] [--jobs J] [--out FILE] [--set KEY=VALUE]
// proposes the [firmware] q31 ranges from double runs of the mission's own design (range_proposal.hpp,
// docs/hostsim.md "Proposing fixed-point ranges"): the fragment on stdout (and in FILE, written atomically), a
// warning on stderr for each declared range the nominal run exceeds; exit 0, 2 bad input (mission errors as
// FILE:LINE:COL: error: KEY: ..., a bad option as `hostsim ranges: error: ...`), 3 infeasible design, 1 other.
//   hostsim ephemeris sun|moon --epoch EPOCH
// prints the body's geocentric position in N as JSON (ephemeris_command.hpp, docs/time-and-ephemerides.md); exit 2
// for a bad epoch.
//   hostsim atmosphere --model harris-priester|exponential --r X,Y,Z [--sun X,Y,Z | --epoch EPOCH] [--n N]
//   hostsim shadow --r X,Y,Z --sun X,Y,Z [--model conical|cylindrical]
// print one density or shadow as JSON (atmosphere_command.hpp, shadow_command.hpp, docs/atmosphere-and-shadow.md).
//   hostsim propagate --r X,Y,Z --v X,Y,Z --epoch EPOCH --duration S [--forces LIST] [...]
// propagates one orbit under the force models and prints the final state as JSON (propagate_command.hpp,
// docs/force-models.md); exit 2 bad input, 1 a re-entry during the run.
//   hostsim --version   prints "hostsim X.Y.Z" (srpctl/version.hpp)
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "atmosphere_command.hpp"
#include "ephemeris_command.hpp"
#include "hil_command.hpp"
#include "propagate_command.hpp"
#include "runtime_paths.hpp"
#include "shadow_command.hpp"
#include "srpctl/astro/lambert.hpp"
#include "srpctl/control/errors.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/sha256.hpp"
#include "srpctl/hostsim/fixed_point.hpp"
#include "srpctl/hostsim/golden.hpp"
#include "srpctl/hostsim/merge_shards.hpp"
#include "srpctl/hostsim/montecarlo.hpp"
#include "srpctl/hostsim/output.hpp"
#include "srpctl/hostsim/range_proposal.hpp"
#include "srpctl/hostsim/sample_span.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/hostsim/simulate.hpp"
#include "srpctl/mission/atomic_file.hpp"
#include "srpctl/mission/exit_status.hpp"
#include "srpctl/mission/mission.hpp"
#include "srpctl/placement/place.hpp"
#include "srpctl/version.hpp"

namespace {

namespace ms = srpctl::mission;
using ms::exit_code;
using ms::ExitStatus;

// A bad option or argument, reported as `hostsim COMMAND: error: WHAT` with exit status 2.
struct BadInput : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// How the commands that fly many runs of a mission (montecarlo, ranges) report a failure: a bad option, no
// reference arc, a mission hostsim cannot fly, and a design that gaingen refuses (exit 2) or cannot meet (3).
std::vector<ms::ErrorKind> campaign_errors(const std::string& command, const std::string& mission_file) {
  return {
      {ms::is_a<BadInput>, ExitStatus::bad_input, ms::error_prefix(command)},
      {ms::is_a<srpctl::hostsim::OutputDirectoryRefused>, ExitStatus::bad_input, ms::error_prefix(command, "--out ")},
      srpctl::hostsim::no_reference_arc_error(mission_file + ":0:0"),
      srpctl::hostsim::unsupported_error(mission_file),
      srpctl::hostsim::forces_error(mission_file),
      srpctl::hostsim::reentry_error(mission_file),
      srpctl::gaingen::design_bad_input(mission_file),
      srpctl::gaingen::design_infeasible(mission_file)};
}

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
      return exit_code(ExitStatus::infeasible);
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
    return exit_code(ExitStatus::ok);
  } catch (...) {
    const std::string command = "hostsim lambert";
    return ms::report_exception(
        command, std::cerr,
        {{ms::is_a<BadInput>, ExitStatus::bad_input, ms::error_prefix(command)},
         {ms::is_a<srpctl::astro::LambertError>, ExitStatus::bad_input, ms::error_prefix(command)}});
  }
}

struct RunOptions {
  std::string mission_file;
  std::string out_dir;
  std::string method = "all";
  std::string arith{ms::to_string(ms::Arithmetic::float64)};
  long steps = srpctl::hostsim::kWholeHorizon;      // --steps N
  long max_steps = srpctl::hostsim::kWholeHorizon;  // --max-steps N (kWholeHorizon: not given)
  std::string sensor_faults;                        // --sensor-faults (empty: none)
  std::string every = "1";                          // --every N (parsed here: "" and "x" are bad input too)
  bool golden = false;
  std::string firmware;                // --firmware: a module built in the user's project (srpctl_<name>_sil)
  std::string firmware_name;           // --firmware-name: its srpctl_add_mission NAME
  std::vector<std::string> overrides;  // --set KEY=VALUE, in order (ms::parse_mission)
};

constexpr const char* kSetHelp =
    "override one key of the mission: KEY a dotted path (controller.sample_time), VALUE a TOML value; "
    "repeatable, applied in order (docs/mission-format.md, \"Overriding keys\")";

// The mission's SHA-256 as recorded: of the file's bytes, or with --set, of those bytes followed by one line
// "# --set KEY=VALUE" per override, so that an overridden mission is never labelled as the file's.
std::string mission_sha256(const std::string& bytes, const std::vector<std::string>& overrides) {
  std::string text = bytes;
  for (const std::string& o : overrides) text += "\n# --set " + o;
  return srpctl::gaingen::sha256_hex(text);
}

// Compiling the firmware step is worth saying (it takes a second or two, once per design): where, and how long.
srpctl::hostsim::ModuleOptions module_options(const std::string& firmware, const std::string& firmware_name) {
  srpctl::hostsim::ModuleOptions m;
  m.firmware = firmware;
  m.firmware_identifier = firmware_name;
  m.note = [](const std::string& text) { std::cerr << "hostsim: " << text << "\n"; };
  return m;
}

int run(const RunOptions& o) {
  namespace hs = srpctl::hostsim;
  const auto fail = [&](const std::string& what, ExitStatus status) {
    std::cerr << ms::error_prefix(o.mission_file) << what << "\n";
    return exit_code(status);
  };
  std::vector<hs::Method> methods;
  const bool own = o.method == "own";  // the mission's own design, known once the mission is read
  if (o.method == "all") {
    methods.assign(std::begin(hs::kAllMethods), std::end(hs::kAllMethods));
  } else if (const auto m = hs::parse_method(o.method)) {
    methods.push_back(*m);
  } else if (!own) {
    std::cerr << "hostsim run: error: --method: unknown method \"" << o.method
              << "\"; expected all, own, open-loop, lqr, observer, observer-lqr, observer-lqr-dob or hinf\n";
    return exit_code(ExitStatus::bad_input);
  }
  const auto bad_option = [](const std::string& what) {
    std::cerr << ms::error_prefix("hostsim run") << what << "\n";
    return exit_code(ExitStatus::bad_input);
  };
  const std::optional<ms::Arithmetic> parsed_arith = ms::from_string<ms::Arithmetic>(o.arith);
  if (!parsed_arith) return bad_option("--arith: " + ms::unknown_keyword<ms::Arithmetic>(o.arith));
  const ms::Arithmetic arith = *parsed_arith;
  std::vector<hs::SensorFault> faults;
  if (!o.sensor_faults.empty()) {
    try {
      faults = hs::parse_sensor_faults(o.sensor_faults);
    } catch (const std::invalid_argument& e) {
      return bad_option(std::string("--sensor-faults: ") + e.what());
    }
  }
  const std::optional<long> every = hs::parse_index(o.every);
  if (!every || *every < 1)
    return bad_option("--every: \"" + o.every +
                      "\": expected an integer N >= 1 (the CSVs hold samples 0, N, 2N, ... and the last)");
  if (o.golden && methods.size() == 1 && methods[0] == hs::Method::open_loop)
    return bad_option(
        "--golden: method open-loop runs no firmware, so it has no golden trace; expected a controlled "
        "method or all");
  const bool progress_shown = isatty(STDERR_FILENO) == 1;
  try {
    const std::string bytes = ms::read_mission_file(o.mission_file);
    const ms::Mission mission = parse_mission_with_shipped_data(bytes, o.mission_file, o.overrides);
    const std::string sha = mission_sha256(bytes, o.overrides);
    if (own) methods = {hs::own_method(mission)};
    if (arith == ms::Arithmetic::q31 &&
        std::find(mission.firmware.arithmetics.begin(), mission.firmware.arithmetics.end(), ms::Arithmetic::q31) ==
            mission.firmware.arithmetics.end())
      return bad_option("--arith q31: the mission emits no q31 tables (firmware.arithmetics lacks \"q31\")");
    const hs::ModuleOptions module = module_options(o.firmware, o.firmware_name);
    hs::Scenario scenario = hs::build_scenario(mission);
    try {
      hs::limit_samples(scenario, o.steps);
    } catch (const std::invalid_argument& e) {
      return bad_option(std::string("--steps: ") + e.what());
    }
    if (o.max_steps != hs::kWholeHorizon) {
      if (o.steps != hs::kWholeHorizon) return bad_option("--max-steps: expected --steps or --max-steps, not both");
      if (o.max_steps < 1) return bad_option("--max-steps: " + std::to_string(o.max_steps) + ": expected at least 1");
      hs::limit_samples(scenario, std::min(o.max_steps, scenario.samples + 1));
    }
    try {
      hs::check_sensor_faults(faults, scenario);
    } catch (const std::invalid_argument& e) {
      return bad_option(std::string("--sensor-faults: ") + e.what());
    }
    scenario.sensor_faults = faults;
    scenario.record_firmware_io = o.golden;
    scenario.trace_every = *every;
    if (o.golden) {
      for (const char c : mission.mission.name)
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
          return bad_option("--golden: mission.name \"" + mission.mission.name +
                            "\" names the golden files; expected letters, digits, '-', '_' and '.' only");
    }
    std::vector<hs::MethodResult> results;
    std::vector<std::optional<hs::FixedPointReport>> fixed_point;  // per result (docs/hostsim.md)
    std::vector<hs::Unavailable> unavailable;
    const bool all = o.method == "all";
    // float and q31 runs are compared with the double run of the same method, flown alongside (no CSV of
    // its own); both are traced at every sample for that, and the run's trace is thinned to --every after.
    const bool compare = arith != ms::Arithmetic::float64;
    for (const hs::Method m : methods) {
      hs::Progress progress;
      if (progress_shown) {
        progress = [m](double f) {
          std::fprintf(stderr, "\rhostsim run: %-17s %3d%%", hs::to_string(m), static_cast<int>(100.0 * f));
        };
      }
      try {
        if (!compare || m == hs::Method::open_loop) {
          results.push_back(hs::run_method(scenario, mission, m, arith, progress, module));
          fixed_point.emplace_back();
        } else {
          const hs::PreparedMethod prepared = hs::prepare_method(mission, m, module);
          hs::Scenario every_sample = scenario;
          every_sample.trace_every = 1;
          std::optional<hs::FixedPointWatch> watch;
          hs::StepObserver observer;
          if (arith == ms::Arithmetic::q31) {
            watch.emplace(every_sample, mission.firmware);
            observer = [&watch](const hs::StepSignals& signals) { (*watch)(signals); };
          }
          hs::MethodResult r = hs::fly_method(every_sample, prepared, arith, progress, observer);
          hs::Scenario reference = every_sample;
          reference.record_firmware_io = false;
          // The double run's measurements also go to a second lane of the run's arithmetic: its error alone.
          hs::SameInputComparison same_input(prepared, arith, mission);
          const hs::MethodResult d =
              hs::fly_method(reference, prepared, ms::Arithmetic::float64, {},
                             [&same_input](const hs::StepSignals& signals) { same_input(signals); });
          hs::FixedPointReport report;
          report.difference = hs::reference_difference(r.trace, d.trace, mission);
          report.same_input = same_input.result();
          if (watch) report.check = watch->result(r.firmware_counters);
          hs::thin_trace(r.trace, *every);
          results.push_back(std::move(r));
          fixed_point.emplace_back(std::move(report));
        }
      } catch (const srpctl::control::InfeasibleError& e) {
        if (!all)
          return fail(std::string("method ") + hs::to_string(m) + ": design infeasible: " + e.what(),
                      ExitStatus::infeasible);
        unavailable.push_back({m, std::string("design infeasible: ") + e.what()});
      } catch (const srpctl::placement::PlacementError& e) {
        if (!all)
          return fail(std::string("method ") + hs::to_string(m) + ": design infeasible: " + e.what(),
                      ExitStatus::infeasible);
        unavailable.push_back({m, std::string("design infeasible: ") + e.what()});
      } catch (const hs::Unsupported& e) {
        if (!all) return fail(std::string("method ") + hs::to_string(m) + ": " + e.what(), ExitStatus::bad_input);
        unavailable.push_back({m, e.what()});
      }
      if (progress_shown) std::fprintf(stderr, "\n");
    }
    if (results.empty()) return fail("no method could be run", ExitStatus::infeasible);
    // Everything is computed before the first byte is written: the CSVs are formatted from the traces as they
    // are staged (write_files_atomically).
    ms::OutputFiles files;
    const hs::MethodResult& longest = *std::max_element(
        results.begin(), results.end(), [](const auto& a, const auto& b) { return a.trace.rows < b.trace.rows; });
    const hs::ReferenceTrack track = hs::reference_track(scenario, longest.trace.t);
    for (const hs::MethodResult& r : results)
      files.emplace_back(
          std::string(hs::to_string(r.method)) + ".csv",
          [&scenario, &r, &track](const ms::ByteSink& sink) { hs::write_trace_csv(scenario, r, sink, &track); });
    if (o.golden) {
      std::string sample_time;
      hs::append_number(sample_time, scenario.sample_time_s);
      for (const hs::MethodResult& r : results) {
        if (r.method == hs::Method::open_loop) continue;  // no firmware
        // Named by what the directory does not say: the method and the arithmetic (the files' comments name the
        // mission).
        const std::string stem = std::string(hs::to_string(r.method)) + "-" + std::string(ms::to_string(arith));
        std::string command = "hostsim run " + std::filesystem::path(o.mission_file).filename().string() +
                              " --method " + hs::to_string(r.method) + " --arith " + std::string(ms::to_string(arith));
        if (o.steps != hs::kWholeHorizon) command += " --steps " + std::to_string(o.steps);
        if (!o.sensor_faults.empty()) command += " --sensor-faults " + o.sensor_faults;
        for (const std::string& set : o.overrides) command += " --set '" + set + "'";
        hs::GoldenTrace g = hs::golden_trace(
            r, {"golden trace: " + command,
                "mission " + mission.mission.name + (o.overrides.empty() ? ", file sha256 " : ", overridden sha256 ") +
                    sha + ", " + std::to_string(scenario.samples + 1) + " steps of " + sample_time + " s, tables " +
                    r.gains_source,
                "replayed by: replay_<mission> TRACE " + std::string(ms::to_string(arith)) + " (prints " + stem +
                    ".expected)"});
        files.emplace_back(stem + ".trace", std::move(g.trace));
        files.emplace_back(stem + ".expected", std::move(g.expected));
      }
    }
    files.emplace_back("metrics.json", hs::metrics_json(scenario, results, unavailable, fixed_point));
    const std::string table = hs::summary_table(scenario, results, unavailable);
    // Each file is staged whole under a hidden name, and only when every one is staged are they renamed
    // into place: a failure while writing (disk full) leaves none of them.
    ms::write_files_atomically(o.out_dir, files);
    for (std::size_t i = 0; i < results.size(); ++i)
      if (fixed_point[i] && fixed_point[i]->check)
        for (const std::string& w : hs::exceeded_range_warnings(*fixed_point[i]->check, o.mission_file))
          std::cerr << "hostsim run: warning: " << hs::to_string(results[i].method) << " " << ms::to_string(arith)
                    << ": " << w << "\n";
    std::cout << "mission " << mission.mission.name << " (" << ms::to_string(mission.plant.model) << " plant, "
              << scenario.samples << " samples of " << scenario.sample_time_s << " s, arithmetic " << o.arith << ")\n"
              << table;
    return exit_code(ExitStatus::ok);
  } catch (...) {
    return ms::report_exception(
        o.mission_file, std::cerr,
        {hs::no_reference_arc_error(
             o.mission_file + ":0:0",
             "; expected a target, time of flight and revolution count that a Lambert arc can meet"),
         hs::unsupported_error(o.mission_file), hs::forces_error(o.mission_file), hs::reentry_error(o.mission_file),
         srpctl::gaingen::design_bad_input(o.mission_file), srpctl::gaingen::design_infeasible(o.mission_file)});
  }
}

struct MonteCarloOptions {
  std::string mission_file;
  std::string out_dir;
  long runs = 0;
  std::string seed;  // decimal 0 .. 2^64-1 (parsed here: CLI11 would wrap "-1")
  int jobs = 0;      // 0: all cores
  std::string shard;
  std::string method;  // empty: the mission's controlled methods
  std::string arith{ms::to_string(ms::Arithmetic::float64)};
  std::optional<double> diverged_above_m;
  HilLinkCli link;  // --hil TARGET and the link's options; target empty: the firmware linked in (SIL)
  std::string firmware, firmware_name;  // as RunOptions
  std::vector<std::string> overrides;   // as RunOptions
};

// The signal that asked a campaign to stop (0: none), stored by on_stop_signal; lock-free, so safe in a handler.
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

// Stores the signal and restores the default action (signal(2) is async-signal-safe): a second one ends the process.
extern "C" void on_stop_signal(int signal_number) {
  g_stop_signal.store(signal_number);
  ::signal(signal_number, SIG_DFL);
}

// How montecarlo and merge meet the limits of the machine (docs/montecarlo.md, "Killed, interrupted, out of
// space"): SIGXFSZ ignored, so that a file over RLIMIT_FSIZE fails its write with EFBIG, reported as such and
// leaving no temporary, instead of killing the process; with `stop`, SIGTERM and SIGINT store their number in
// g_stop_signal, once (on_stop_signal).
void prepare_for_limits(bool stop) {
  ::signal(SIGXFSZ, SIG_IGN);
  if (!stop) return;
  for (const int signal_number : {SIGTERM, SIGINT}) ::signal(signal_number, on_stop_signal);
}

// Writes a campaign's files into dir (write_files_atomically); a failure (a full disk, RLIMIT_FSIZE, ...) says
// that nothing was written, the errno's text included.
void write_campaign(const std::string& dir, const ms::OutputFiles& files) {
  try {
    ms::write_files_atomically(dir, files);
  } catch (const std::system_error& e) {
    throw std::runtime_error(std::string(e.what()) + "; nothing written to " + dir + " (no output, no temporary)");
  }
}

// "K/M" with 0 <= K < M; throws BadInput.
srpctl::hostsim::Shard parse_shard(const std::string& text, const char* what) {
  const auto slash = text.find('/');
  long k = -1, m = -1;
  std::size_t used_k = 0, used_m = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("");
    const std::string a = text.substr(0, slash), b = text.substr(slash + 1);
    k = std::stol(a, &used_k);
    m = std::stol(b, &used_m);
    if (used_k != a.size() || used_m != b.size()) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw BadInput(std::string(what) + ": \"" + text + "\" is not K/M (two integers)");
  }
  if (m < 1 || k < 0 || k >= m) throw BadInput(std::string(what) + ": \"" + text + "\": expected 0 <= K < M");
  return {k, m};
}

int montecarlo(const MonteCarloOptions& o) {
  namespace hs = srpctl::hostsim;
  prepare_for_limits(true);
  try {
    if (o.runs <= 0 || o.runs > 10000000)
      throw BadInput("--runs: " + std::to_string(o.runs) + ": expected a number of runs from 1 to 10^7");
    std::uint64_t seed = 0;
    const auto parsed = std::from_chars(o.seed.data(), o.seed.data() + o.seed.size(), seed);
    if (o.seed.empty() || o.seed[0] == '-' || parsed.ec != std::errc() || parsed.ptr != o.seed.data() + o.seed.size())
      throw BadInput("--seed: \"" + o.seed + "\": expected a decimal integer from 0 to 2^64-1");
    if (o.jobs < 0) throw BadInput("--jobs: " + std::to_string(o.jobs) + ": expected >= 1 (0 or absent: all cores)");
    if (o.diverged_above_m && !(*o.diverged_above_m > 0.0))
      throw BadInput("--diverged-above: expected a terminal error > 0 [m]");
    hs::Shard shard;
    if (!o.shard.empty()) {
      shard = parse_shard(o.shard, "--shard");
    } else if (const char* id = std::getenv("SLURM_ARRAY_TASK_ID")) {
      const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
      if (count == nullptr) throw BadInput("SLURM_ARRAY_TASK_ID is set without SLURM_ARRAY_TASK_COUNT");
      shard = parse_shard(std::string(id) + "/" + count, "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT");
    }
    const std::optional<ms::Arithmetic> parsed_arith = ms::from_string<ms::Arithmetic>(o.arith);
    if (!parsed_arith) throw BadInput("--arith: " + ms::unknown_keyword<ms::Arithmetic>(o.arith));
    const ms::Arithmetic arith = *parsed_arith;
    const std::string bytes = ms::read_mission_file(o.mission_file);
    const ms::Mission mission = parse_mission_with_shipped_data(bytes, o.mission_file, o.overrides);
    hs::CampaignOptions co;
    co.campaign.mission_sha256 = mission_sha256(bytes, o.overrides);
    co.campaign.seed = seed;
    co.campaign.runs = o.runs;
    co.campaign.arithmetic = arith;
    co.campaign.diverged_above_m = o.diverged_above_m;
    if (o.method.empty()) {
      // The mission's controlled methods: A, C, C with disturbance states if it has them, H-infinity if designed.
      co.campaign.methods = {hs::Method::lqr, hs::Method::observer_lqr};
      if (mission.observer.disturbance) co.campaign.methods.push_back(hs::Method::observer_lqr_dob);
      if (mission.controller.design == ms::ControllerDesign::hinf) co.campaign.methods.push_back(hs::Method::hinf);
    } else if (o.method == "all") {
      co.campaign.methods.assign(std::begin(hs::kAllMethods), std::end(hs::kAllMethods));
    } else if (o.method == "own") {
      co.campaign.methods = {hs::own_method(mission)};  // the design its tables implement, as hostsim run
    } else if (const auto m = hs::parse_method(o.method)) {
      co.campaign.methods.push_back(*m);
    } else {
      throw BadInput("--method: unknown method \"" + o.method +
                     "\"; expected all, own, open-loop, lqr, observer, observer-lqr, observer-lqr-dob or hinf");
    }
    if (arith == ms::Arithmetic::q31 &&
        std::find(mission.firmware.arithmetics.begin(), mission.firmware.arithmetics.end(), ms::Arithmetic::q31) ==
            mission.firmware.arithmetics.end())
      throw BadInput("--arith q31: the mission emits no q31 tables (firmware.arithmetics lacks \"q31\")");
    co.module = module_options(o.firmware, o.firmware_name);
    hs::Scenario nominal = hs::build_scenario(mission);  // it must exist (reference arc, dimensions)
    if (!o.link.target.empty()) {
      // Over the HIL link: the mission's own design only, each run with a peer of its own (docs/montecarlo.md).
      try {
        co.hil = hil_options(o.link, "--hil", o.mission_file);
      } catch (const std::invalid_argument& e) {
        throw BadInput(e.what());
      }
      const hs::Method own = hs::hil_method(mission);
      if (!o.method.empty() && co.campaign.methods != std::vector<hs::Method>{own})
        throw BadInput("--method " + o.method +
                       ": over the link (--hil) a campaign flies the peer's tables, the "
                       "mission's own design " +
                       hs::to_string(own));
      co.campaign.methods = {own};
      ::signal(SIGPIPE, SIG_IGN);  // a peer that exits turns writes into EPIPE, reported as such
      co.campaign.firmware = "hil " + o.link.target + (o.link.faults.empty() ? "" : " link-faults " + o.link.faults) +
                             (o.link.realtime ? " realtime" : "") + (o.link.board_clock ? " board-clock" : "");
      // The peer, its tables and the arithmetic checked once before the campaign: one sample of the nominal run
      // (Unsupported for another mission file's image or a missing arithmetic: bad input).
      hs::limit_samples(nominal, 1);
      (void)hs::fly_hil(nominal, mission, own, arith, hs::own_tables_sha256(mission), *co.hil);
    } else {
      const HilLinkCli defaults;
      if (!o.link.image.empty() || !o.link.faults.empty() || o.link.timeout_ms != defaults.timeout_ms ||
          o.link.hello_timeout_ms != defaults.hello_timeout_ms || o.link.attempts != defaults.attempts ||
          o.link.max_lost != defaults.max_lost || o.link.realtime || o.link.board_clock)
        throw BadInput(
            "--image, --link-faults, --timeout-ms, --hello-timeout-ms, --attempts, --max-lost, --realtime and "
            "--board-clock need --hil TARGET or --hil ADDRESS");
    }
    co.shard = shard;
    co.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    if (co.hil && co.hil->peer.kind != hs::PeerAddress::Kind::exec)
      co.jobs = 1;  // one board or server: one run at a time
    co.progress = isatty(STDERR_FILENO) == 1;
    co.stop = &g_stop_signal;
    hs::check_output_directory(o.out_dir, hs::campaign_json(co.campaign, shard));  // before hours of runs
    std::vector<hs::RunRow> rows;
    try {
      rows = hs::run_campaign(mission, co);
    } catch (const hs::CampaignInterrupted& e) {
      std::cerr << "hostsim montecarlo: interrupted by " << (e.signal_number == SIGINT ? "SIGINT" : "SIGTERM")
                << " after " << e.runs_done << " of " << e.runs_in_shard << " runs; nothing written to " << o.out_dir
                << "\n";
      return 128 + e.signal_number;
    }
    write_campaign(o.out_dir, hs::campaign_files(co.campaign, shard, rows));
    long bad = 0, not_held = 0;
    for (const auto& r : rows) {
      bad += r.status == hs::RunStatus::failed || r.status == hs::RunStatus::diverged ||
             r.status == hs::RunStatus::link_lost;
      not_held += r.ranges_hold && !*r.ranges_hold;
    }
    std::cout << "hostsim montecarlo: " << rows.size() / co.campaign.methods.size() << " runs (shard " << shard.index
              << "/" << shard.count << ") x " << co.campaign.methods.size() << " methods, " << bad
              << " failed, diverged or link-lost rows";
    if (arith == ms::Arithmetic::q31 && o.link.target.empty())
      std::cout << ", " << not_held << " rows whose q31 signals left a declared [firmware] range";
    std::cout << "; " << o.out_dir << "/runs.csv, statistics.json, campaign.json\n";
    if (not_held > 0)
      std::cerr << "hostsim montecarlo: warning: " << not_held
                << " rows whose q31 signals left a declared [firmware] range (runs.csv ranges_hold = 0; run hostsim "
                   "ranges "
                << o.mission_file << " for a proposal)\n";
    return exit_code(ExitStatus::ok);
  } catch (...) {
    const std::string command = "hostsim montecarlo";
    return ms::report_exception(command, std::cerr, campaign_errors(command, o.mission_file));
  }
}

int merge(const std::vector<std::string>& dirs, const std::string& out_dir) {
  namespace hs = srpctl::hostsim;
  ms::OutputFiles files;
  const std::string command = "hostsim merge";
  prepare_for_limits(false);
  try {
    std::vector<std::filesystem::path> paths(dirs.begin(), dirs.end());
    files = hs::merge_shards(paths);
    const auto campaign = std::find_if(files.begin(), files.end(),
                                       [](const ms::OutputFile& f) { return f.name == hs::kCampaignFileNames[2]; });
    hs::check_output_directory(out_dir, campaign->bytes);
  } catch (...) {
    // merge_shards says what is wrong with the shards as std::invalid_argument.
    return ms::report_exception(
        command, std::cerr,
        {{ms::is_a<hs::OutputDirectoryRefused>, ExitStatus::bad_input, ms::error_prefix(command, "--out ")},
         {ms::is_a<std::invalid_argument>, ExitStatus::bad_input, ms::error_prefix(command)}});
  }
  try {
    write_campaign(out_dir, files);
  } catch (...) {
    return ms::report_exception(command, std::cerr);
  }
  return exit_code(ExitStatus::ok);
}

struct RangesOptions {
  std::string mission_file;
  std::string out_file;                // --out (empty: stdout only)
  std::string margin = "2";            // parsed here: "x", "1" and "nan" are bad input with our message
  std::string runs;                    // empty: [montecarlo]'s runs if the mission has it, else 0
  std::string seed;                    // empty: [montecarlo]'s seed
  int jobs = 0;                        // 0: all cores
  std::vector<std::string> overrides;  // as RunOptions
};

int ranges(const RangesOptions& o) {
  namespace hs = srpctl::hostsim;
  const std::string command = "hostsim ranges";
  try {
    hs::RangeOptions ro;
    {
      char* end = nullptr;
      ro.margin = std::strtod(o.margin.c_str(), &end);
      if (o.margin.empty() || *end != '\0')
        throw BadInput("--margin: \"" + o.margin + "\": expected a finite factor > 1 (default 2: one bit of headroom)");
    }
    std::optional<long> runs;
    if (!o.runs.empty()) {
      long n = 0;
      const auto parsed = std::from_chars(o.runs.data(), o.runs.data() + o.runs.size(), n);
      if (parsed.ec != std::errc() || parsed.ptr != o.runs.data() + o.runs.size())
        throw BadInput("--runs: \"" + o.runs + "\": expected a number of runs from 0 to 10^7");
      runs = n;
    }
    std::optional<std::uint64_t> seed;
    if (!o.seed.empty()) {
      std::uint64_t v = 0;
      const auto parsed = std::from_chars(o.seed.data(), o.seed.data() + o.seed.size(), v);
      if (o.seed[0] == '-' || parsed.ec != std::errc() || parsed.ptr != o.seed.data() + o.seed.size())
        throw BadInput("--seed: \"" + o.seed + "\": expected a decimal integer from 0 to 2^64-1");
      seed = v;
    }
    if (o.jobs < 0) throw BadInput("--jobs: " + std::to_string(o.jobs) + ": expected >= 1 (0 or absent: all cores)");
    const std::string bytes = ms::read_mission_file(o.mission_file);
    const ms::Mission mission = parse_mission_with_shipped_data(bytes, o.mission_file, o.overrides);
    ro.runs = runs ? *runs : mission.montecarlo.declared ? mission.montecarlo.runs : 0;
    ro.seed = seed ? *seed : mission.montecarlo.seed;
    ro.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
    ro.module = module_options("", "");
    try {
      hs::check_range_options(mission, ro);
    } catch (const std::invalid_argument& e) {
      throw BadInput(e.what());
    }
    const hs::RangeProposal p = hs::propose_ranges(mission, ro);
    std::string title = std::filesystem::path(o.mission_file).filename().string();
    for (const std::string& set : o.overrides) title += " --set '" + set + "'";
    const std::string fragment = hs::range_fragment(p, mission, title);
    if (!o.out_file.empty()) ms::write_file_atomically(o.out_file, fragment);
    for (const std::string& w : hs::exceeded_ranges(p)) std::cerr << command << ": warning: " << w << "\n";
    if (!p.proposed_tables_error.empty())
      std::cerr << command << ": warning: gaingen refuses the proposed ranges for q31: " << p.proposed_tables_error
                << "\n";
    std::cout << fragment;
    return exit_code(ExitStatus::ok);
  } catch (...) {
    return ms::report_exception(command, std::cerr, campaign_errors(command, o.mission_file));
  }
}

// `hostsim report DIR`: the figures are matplotlib's, so the page is drawn by Debian's Python
// (hostsim/report/make_report.py, installed as share/srpctl/report/make_report.py); this process becomes
// that one and its exit status is the report's.
int report(const std::string& dir, const std::string& design, const std::string& drift, const std::string& campaign) {
  std::filesystem::path script;
  try {
    script = data_dir() / "report" / "make_report.py";
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "hostsim report: error: cannot locate the report script: %s\n", e.what());
    return exit_code(ExitStatus::other);
  }
  if (!std::filesystem::is_regular_file(script)) {
    std::fprintf(stderr, "hostsim report: error: no report script at %s\n", script.c_str());
    return exit_code(ExitStatus::other);
  }
  std::vector<std::string> args{SRPCTL_PYTHON, script.string(), dir};
  for (const auto& [flag, value] :
       {std::pair{"--design", design}, std::pair{"--drift", drift}, std::pair{"--montecarlo", campaign}}) {
    if (value.empty()) continue;
    args.push_back(flag);
    args.push_back(value);
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  ::execv(SRPCTL_PYTHON, argv.data());
  std::fprintf(stderr, "hostsim report: error: cannot run %s: %s\n", SRPCTL_PYTHON, std::strerror(errno));
  return exit_code(ExitStatus::other);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"hostsim: the truth model (orbit, SRP, Lambert guidance) and the firmware in the loop"};
  app.set_version_flag("--version", std::string("hostsim ") + SRPCTL_VERSION_STRING);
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
                      "open-loop, lqr, observer, observer-lqr, observer-lqr-dob, hinf, own (the mission's own design, "
                      "the one its firmware flies) or all (default)");
  run_cmd->add_option("--arith", run_options.arith, "firmware arithmetic: double (default), float or q31");
  run_cmd->add_option("--steps", run_options.steps, "fly only the first N samples (default: the mission's horizon)");
  run_cmd->add_option("--max-steps", run_options.max_steps,
                      "fly at most the first N samples: the whole horizon when it is shorter (for harnesses)");
  run_cmd->add_option("--sensor-faults", run_options.sensor_faults,
                      "faults in the delivered measurement: K[-K2]:nan|inf|-inf|drop|offset=V|set=V[@AXIS],...");
  run_cmd
      ->add_option("--every", run_options.every,
                   "write samples 0, N, 2N, ... and the last to the CSVs (default 1: all); the metrics use all")
      ->type_name("N");
  run_cmd->add_flag("--golden", run_options.golden,
                    "also write DIR/<method>-<arith>.trace and .expected (docs/trace-format.md)");
  run_cmd->add_option(
      "--firmware", run_options.firmware,
      "fly this build of the mission's firmware (srpctl_add_mission's srpctl_<name>_sil module) instead "
      "of compiling its generated tables");
  run_cmd->add_option("--firmware-name", run_options.firmware_name,
                      "the NAME the firmware was declared with (default: the mission name as an identifier)");
  run_cmd->add_option("--set", run_options.overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->take_all()
      ->allow_extra_args(false);
  HilCliOptions hil_options;
  CLI::App* hil_cmd = app.add_subcommand(
      "hil",
      "fly the mission's own design with the firmware in a separate process or emulator over the link, "
      "compare it with software in the loop; writes DIR/<method>.csv and DIR/metrics.json");
  hil_cmd->add_option("mission", hil_options.mission_file, "mission file (TOML)")->required();
  hil_cmd->add_option("--out", hil_options.out_dir, "output directory (created if missing)")->required();
  hil_cmd->add_option("--method", hil_options.method, "the method (default and only choice: the mission's own design)");
  hil_cmd->add_option("--arith", hil_options.arith, "firmware arithmetic: double (default), float or q31");
  add_link_options(*hil_cmd, hil_options.link, "--target");
  hil_cmd->add_option("--steps", hil_options.steps, "fly only the first N samples (default: the mission's horizon)");
  hil_cmd->add_option("--max-steps", hil_options.max_steps,
                      "fly at most the first N samples: the whole horizon when it is shorter (for harnesses)");
  std::string report_dir, report_design, report_drift, report_campaign;
  CLI::App* report_cmd =
      app.add_subcommand("report", "write DIR/report.html and DIR/figures/ from a run's outputs and design.json");
  report_cmd->add_option("dir", report_dir, "a `hostsim run` output directory (with design.json or gains/design.json)")
      ->required();
  report_cmd->add_option("--design", report_design,
                         "design.json to use (default: DIR/design.json, then DIR/gains/design.json)");
  report_cmd->add_option("--drift", report_drift,
                         "an open-loop run of missions/srp-drift-24h.toml (the paper's figure 1)");
  report_cmd->add_option("--montecarlo", report_campaign,
                         "a hostsim montecarlo output directory (statistics, dispersions)");
  MonteCarloOptions mc;
  double diverged_above = 0.0;
  CLI::App* mc_cmd = app.add_subcommand(
      "montecarlo", "a campaign of dispersed runs ([montecarlo]); writes DIR/runs.csv, statistics.json, campaign.json");
  mc_cmd->add_option("mission", mc.mission_file, "mission file (TOML)")->required();
  mc_cmd->add_option("--runs", mc.runs, "number of runs of the whole campaign")->required();
  mc_cmd->add_option("--seed", mc.seed, "campaign seed")->required();
  mc_cmd->add_option("--jobs", mc.jobs, "threads (default: all cores)");
  mc_cmd->add_option(
      "--shard", mc.shard,
      "K/M: only the runs with index % M == K (default: SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT if set)");
  mc_cmd->add_option("--method", mc.method,
                     "one method, own (the mission's own design) or all (default: the mission's controlled methods)");
  mc_cmd->add_option("--arith", mc.arith, "firmware arithmetic: double (default), float or q31");
  CLI::Option* div_opt = mc_cmd->add_option("--diverged-above", diverged_above,
                                            "status diverged when the terminal error exceeds this [m]");
  mc_cmd->add_option("--out", mc.out_dir, "output directory (created if missing)")->required();
  add_link_options(*mc_cmd, mc.link, "--hil");
  mc_cmd->add_option("--firmware", mc.firmware, "fly this build of the mission's firmware (as hostsim run --firmware)");
  mc_cmd->add_option("--firmware-name", mc.firmware_name, "the NAME the firmware was declared with");
  mc_cmd->add_option("--set", mc.overrides, kSetHelp)->type_name("KEY=VALUE")->take_all()->allow_extra_args(false);
  RangesOptions ranges_options;
  CLI::App* ranges_cmd = app.add_subcommand(
      "ranges",
      "propose the [firmware] q31 ranges from double runs of the mission's own design; prints a TOML fragment");
  ranges_cmd->add_option("mission", ranges_options.mission_file, "mission file (TOML)")->required();
  ranges_cmd->add_option("--margin", ranges_options.margin,
                         "factor > 1 on the largest magnitude seen (default 2: one bit of headroom)");
  ranges_cmd->add_option("--runs", ranges_options.runs,
                         "Monte Carlo runs ([montecarlo] needed; default: its runs, 0 without it)");
  ranges_cmd->add_option("--seed", ranges_options.seed, "campaign seed (default: [montecarlo]'s seed)");
  ranges_cmd->add_option("--jobs", ranges_options.jobs, "threads (default: all cores)");
  ranges_cmd->add_option("--out", ranges_options.out_file, "also write the fragment to this file (atomically)");
  ranges_cmd->add_option("--set", ranges_options.overrides, kSetHelp)
      ->type_name("KEY=VALUE")
      ->take_all()
      ->allow_extra_args(false);
  EphemerisCliOptions ephemeris_options;
  CLI::App* ephemeris_cmd = add_ephemeris_command(app, ephemeris_options);
  AtmosphereCliOptions atmosphere_options;
  CLI::App* atmosphere_cmd = add_atmosphere_command(app, atmosphere_options);
  ShadowCliOptions shadow_options;
  CLI::App* shadow_cmd = add_shadow_command(app, shadow_options);
  PropagateCliOptions propagate_options;
  CLI::App* propagate_cmd = add_propagate_command(app, propagate_options);
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  CLI::App* merge_cmd =
      app.add_subcommand("merge", "combine the shards of one campaign into what the unsharded run writes");
  merge_cmd->add_option("dirs", merge_dirs, "shard output directories")->required();
  merge_cmd->add_option("--out", merge_out, "output directory")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return exit_code(status == 0 ? ExitStatus::ok : ExitStatus::bad_input);
  }
  if (*run_cmd) return run(run_options);
  if (*hil_cmd) return hil_command(hil_options);
  if (*report_cmd) return report(report_dir, report_design, report_drift, report_campaign);
  if (*mc_cmd) {
    if (div_opt->count() > 0) mc.diverged_above_m = diverged_above;
    return montecarlo(mc);
  }
  if (*merge_cmd) return merge(merge_dirs, merge_out);
  if (*ranges_cmd) return ranges(ranges_options);
  if (*ephemeris_cmd) return ephemeris_command(ephemeris_options);
  if (*atmosphere_cmd) return atmosphere_command(atmosphere_options);
  if (*shadow_cmd) return shadow_command(shadow_options);
  if (*propagate_cmd) return propagate_command(propagate_options);
  return lambert(mu, r1, r2, tof, revs, retrograde);
}
