// `hostsim hil MISSION.toml --target T --out DIR ...` (hil_command.hpp, docs/hostsim.md).
#include "hil_command.hpp"

#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "runtime_paths.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/hostsim/hil.hpp"
#include "srpctl/hostsim/output.hpp"
#include "srpctl/hostsim/scenario.hpp"
#include "srpctl/mission/atomic_file.hpp"
#include "srpctl/mission/exit_status.hpp"
#include "srpctl/mission/names.hpp"

namespace {

namespace hs = srpctl::hostsim;
namespace ms = srpctl::mission;

// A build's HIL peers, as its bin/hil-peer.json describes them (cmake/SrpctlTargets.cmake writes it from the
// board's board.cmake; docs/porting.md): the target's name, the image suffix, the argv before the image.
struct Target {
  std::string name;
  std::filesystem::path bin;          // the build's bin/, which holds its images
  std::string suffix;                 // of the image file
  std::vector<std::string> emulator;  // argv before the image
  int hello_timeout_ms = 10000;       // the wait per HELLO attempt: the board's boot, or its first HELLO lost
};

std::optional<Target> read_target(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(ms::read_mission_file(file.string()));
    Target t{j.at("target").get<std::string>(), file.parent_path(), j.at("suffix").get<std::string>(),
             j.at("command").get<std::vector<std::string>>()};
    if (j.contains("hello_timeout_ms")) t.hello_timeout_ms = j.at("hello_timeout_ms").get<int>();
    if (t.hello_timeout_ms < 1 || t.hello_timeout_ms > 600000) throw std::out_of_range("hello_timeout_ms: 1 .. 600000");
    return t;
  } catch (const std::exception& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
}

// The build directories to look in: this hostsim's own build first, then its siblings (build/<preset>) in name
// order, as `make` lays them out.
std::vector<Target> find_targets() {
  const std::filesystem::path own = srpctl::mission::executable_dir().parent_path();
  std::vector<std::filesystem::path> dirs{own};
  std::error_code ec;
  std::vector<std::filesystem::path> siblings;
  for (const auto& entry : std::filesystem::directory_iterator(own.parent_path(), ec))
    if (entry.path() != own) siblings.push_back(entry.path());
  std::sort(siblings.begin(), siblings.end());
  dirs.insert(dirs.end(), siblings.begin(), siblings.end());
  std::vector<Target> found;
  for (const auto& dir : dirs)
    if (auto t = read_target(dir / "bin" / "hil-peer.json")) found.push_back(std::move(*t));
  return found;
}

}  // namespace

void add_link_options(CLI::App& cmd, HilLinkCli& link, const std::string& target_option) {
  cmd.add_option(
      target_option, link.target,
      "peer: host" + std::string(target_option == "--target" ? " (default)" : "") +
          " or the target of a build (its bin/hil-peer.json: cortex-m4f, stm32f405, aarch64, ...)" +
          (target_option == "--hil" ? ", or a peer address exec:..., serial:DEVICE[,BAUD], tcp:HOST:PORT" : ""));
  cmd.add_option("--image", link.image, "peer image (default: hil_<mission>[.elf] in the target's build's bin/)");
  cmd.add_option("--timeout-ms", link.timeout_ms, "wait per attempt for a reply [ms] (default 1000)")
      ->check(CLI::Range(1, 600000));
  cmd.add_option("--hello-timeout-ms", link.hello_timeout_ms,
                 "wait per HELLO attempt [ms] (default: the target's, 10000 unless its hil-peer.json says)")
      ->check(CLI::Range(1, 600000));
  cmd.add_option("--attempts", link.attempts, "attempts per sample and for HELLO (default 4)")
      ->check(CLI::Range(1, 100));
  cmd.add_option("--max-lost", link.max_lost, "lost samples in a row that end the run (default 10)")
      ->check(CLI::Range(1L, 1000000000L));
  cmd.add_option("--link-faults", link.faults, "faults to inject on the link (docs/hostsim.md)");
  if (target_option == "--target")
    cmd.add_option("--peer", link.peer,
                   "the peer's address: exec:PROGRAM [ARGS], serial:DEVICE[,BAUD] or tcp:HOST:PORT "
                   "(instead of --target/--image; docs/hil.md)");
  cmd.add_flag("--realtime", link.realtime,
               "release each sample on the monotonic clock at the mission's sample time; a command later than "
               "the deadline is a miss (hold the last command)");
  cmd.add_flag("--board-clock", link.board_clock,
               "the board's own timer releases each sample at the period (HELLO carries it); the host answers each "
               "command with the next measurement, and a measurement later than its release is stepped without");
  cmd.add_option("--period-ms", link.period_ms,
                 "with --realtime or --board-clock: release period [ms] (default: the sample time)")
      ->check(CLI::Range(0.001, 3600000.0));
  cmd.add_option("--deadline-ms", link.deadline_ms,
                 "with --realtime: the command's deadline after the release [ms] (default: the period)")
      ->check(CLI::Range(0.001, 3600000.0));
  cmd.add_option("--grace-samples", link.grace_samples,
                 "with --realtime or --board-clock: misses or overruns in the first N samples are not overruns "
                 "(start-up; default 0)")
      ->check(CLI::Range(0L, 1000000000L));
  cmd.add_option("--max-overruns", link.max_overruns,
                 "with --realtime or --board-clock: halt (exit 1) after N overruns (default 0: never)")
      ->check(CLI::Range(0L, 1000000000L));
}

namespace {

// An address rather than a target name: a scheme of parse_peer_address (montecarlo's --hil takes both).
bool is_address(const std::string& text) {
  for (const char* scheme : {"exec:", "serial:", "tcp:"})
    if (text.rfind(scheme, 0) == 0) return true;
  return false;
}

// The options that do not depend on where the peer is.
hs::HilOptions common_options(const HilLinkCli& link) {
  hs::HilOptions options;
  options.faults = hs::parse_link_faults(link.faults);
  options.timeout_ms = link.timeout_ms;
  if (link.hello_timeout_ms != 0) options.hello_timeout_ms = link.hello_timeout_ms;  // 0: not given (10000)
  options.attempts = link.attempts;
  options.max_lost = link.max_lost;
  const HilLinkCli defaults;
  if (link.realtime && link.board_clock)
    throw std::invalid_argument("--realtime and --board-clock: expected one clock, the host's or the board's");
  if (!link.realtime && !link.board_clock &&
      (link.period_ms != defaults.period_ms || link.grace_samples != defaults.grace_samples ||
       link.max_overruns != defaults.max_overruns))
    throw std::invalid_argument("--period-ms, --grace-samples and --max-overruns need --realtime or --board-clock");
  if (!link.realtime && link.deadline_ms != defaults.deadline_ms)
    throw std::invalid_argument(
        "--deadline-ms needs --realtime (with --board-clock the deadline is the board's "
        "next release)");
  options.realtime.enabled = link.realtime;
  options.realtime.board_clock = link.board_clock;
  options.realtime.period_s = link.period_ms * 1e-3;
  options.realtime.deadline_s = link.deadline_ms * 1e-3;
  options.realtime.grace_samples = link.grace_samples;
  options.realtime.max_overruns = link.max_overruns;
  return options;
}

}  // namespace

hs::HilOptions hil_options(const HilLinkCli& link, const std::string& target_option, const std::string& mission_file) {
  // --peer ADDRESS (montecarlo: --hil ADDRESS) names the peer itself; --target/--image are the shorthand for
  // exec: of a built image under its emulator, so the two do not combine.
  const std::string address = !link.peer.empty() ? link.peer : is_address(link.target) ? link.target : "";
  if (!address.empty()) {
    if (!link.peer.empty() && (!link.target.empty() || !link.image.empty()))
      throw std::invalid_argument("--peer: give the peer either as --peer ADDRESS or as --target/--image, not both");
    if (link.peer.empty() && !link.image.empty())
      throw std::invalid_argument("--image: " + target_option + " " + address + " names the peer already");
    hs::HilOptions options = common_options(link);
    options.peer = hs::parse_peer_address(address);
    options.peer_command = options.peer.argv;
    return options;
  }
  const std::string name = link.target.empty() ? "host" : link.target;
  // The target's description: beside the image when one is given (its build's bin/), else in this hostsim's
  // build or a sibling build directory. The host needs none: no emulator, hostsim's own build.
  std::optional<Target> target;
  if (!link.image.empty()) {
    target = read_target(std::filesystem::path(link.image).parent_path() / "hil-peer.json");
    if (target && target->name != name)
      throw std::invalid_argument(target_option + ": the image " + link.image + " is a peer of target \"" +
                                  target->name + "\" (its hil-peer.json), not \"" + name + "\"");
  }
  if (!target) {
    const std::vector<Target> found = find_targets();
    for (const Target& t : found)
      if (t.name == name) {
        target = t;
        break;
      }
    if (!target && name == "host") target = Target{"host", srpctl::mission::executable_dir(), "", {}};
    if (!target) {
      std::string names = "host";
      for (const Target& t : found)
        if (t.name != "host") names += ", " + t.name;
      throw std::invalid_argument(target_option + ": unknown target \"" + name +
                                  "\"; the builds beside this hostsim's have: " + names +
                                  " (configure and build its preset, or give --image)");
    }
  }
  hs::HilOptions options = common_options(link);
  options.hello_timeout_ms = link.hello_timeout_ms != 0 ? link.hello_timeout_ms : target->hello_timeout_ms;
  std::string image = link.image;
  if (image.empty()) {
    std::string stem = std::filesystem::path(mission_file).stem().string();
    for (char& c : stem)
      if (c == '-') c = '_';
    // The preset build directories are siblings of the one this hostsim was built in (build/<preset>).
    image = (target->bin / ("hil_" + stem + target->suffix)).string();
  }
  if (!std::filesystem::exists(image))
    throw std::invalid_argument("--image: no peer image " + image + " (build it: cmake --build " +
                                target->bin.parent_path().string() + " --target hil_<mission>, or give --image)");
  options.peer_command = target->emulator;
  options.peer_command.push_back(image);
  return options;
}

int hil_command(const HilCliOptions& o) {
  using ms::ExitStatus;
  const std::string command = "hostsim hil";
  // Bad input found here: `WHERE: error: WHAT`, exit status 2.
  const auto bad_input = [](const std::string& where, const std::string& what) {
    std::cerr << ms::error_prefix(where) << what << "\n";
    return ms::exit_code(ExitStatus::bad_input);
  };
  const auto fail = [&](const std::string& what) { return bad_input(o.mission_file, what); };
  const std::optional<ms::Arithmetic> arith = ms::from_string<ms::Arithmetic>(o.arith);
  if (!arith) return bad_input(command, "--arith: " + ms::unknown_keyword<ms::Arithmetic>(o.arith));
  hs::HilOptions options;
  try {
    options = hil_options(o.link, "--target", o.mission_file);
  } catch (const std::invalid_argument& e) {
    return bad_input(command, e.what());
  }
  ::signal(SIGPIPE, SIG_IGN);  // a peer that exits turns writes into EPIPE, reported as such
  try {
    const std::string bytes = ms::read_mission_file(o.mission_file);
    const ms::Mission mission = parse_mission_with_shipped_data(bytes, o.mission_file);
    const hs::Method own = hs::hil_method(mission);
    hs::Method method = own;
    if (!o.method.empty() && o.method != "own") {
      const auto m = hs::parse_method(o.method);
      if (!m)
        return fail("--method: unknown method \"" + o.method + "\"; expected the mission's own design, " +
                    hs::to_string(own));
      method = *m;
    }
    if (method != own)
      return fail(std::string("--method ") + hs::to_string(method) +
                  ": the peer's tables implement the mission's own design, " + hs::to_string(own) +
                  "; fly other methods with hostsim run");
    hs::Scenario scenario = hs::build_scenario(mission);
    try {
      hs::limit_samples(scenario, o.steps);
    } catch (const std::invalid_argument& e) {
      return fail(std::string("--steps: ") + e.what());
    }
    if (o.max_steps != hs::kWholeHorizon) {
      if (o.steps != hs::kWholeHorizon) return fail("--max-steps: expected --steps or --max-steps, not both");
      if (o.max_steps < 1) return fail("--max-steps: " + std::to_string(o.max_steps) + ": expected at least 1");
      hs::limit_samples(scenario, std::min(o.max_steps, scenario.samples + 1));
    }
    hs::ModuleOptions module;
    module.note = [](const std::string& text) { std::cerr << "hostsim: " << text << "\n"; };
    const hs::PreparedMethod prepared = hs::prepare_method(mission, method, module);  // SIL, to compare with
    hs::HilRun hil;
    try {
      hil = hs::fly_hil(scenario, mission, method, *arith, hs::own_tables_sha256(mission), options);
    } catch (const hs::HilLinkError& e) {
      if (e.partial) {  // the samples flown until the link failed, as complete files (not compared with SIL)
        nlohmann::ordered_json metrics;
        metrics["error"] = e.what();
        metrics["samples_flown"] = e.partial->result.trace.rows;
        metrics["link"] = nlohmann::ordered_json::parse(hs::link_json(e.partial->link));
        metrics["sil"] = "not compared: the link failed";
        ms::OutputFiles files;
        files.emplace_back(std::string(hs::to_string(method)) + ".csv", hs::trace_csv(scenario, e.partial->result));
        files.emplace_back("metrics.json", metrics.dump(2) + "\n");
        ms::write_files_atomically(o.out_dir, files);
        std::cerr << "hostsim hil: wrote the " << e.partial->result.trace.rows << " samples flown to " << o.out_dir
                  << "\n";
      }
      throw;
    }
    // Board clock: the samples the board stepped without their measurement (it came after the release) are given
    // to SIL's firmware the same way (Scenario::withheld), so that the loops are the same and compared bit for bit.
    // A command lost on the way back is held by the thrusters, which SIL does not do: that flight is not compared
    // (docs/hil.md).
    const hs::HilTiming& board = hil.link.timing;
    hs::Scenario sil_scenario = scenario;
    if (board.board_clock) sil_scenario.withheld = board.board_withheld;
    const hs::MethodResult sil = hs::fly_method(sil_scenario, prepared, *arith);
    const bool comparable = !board.board_clock || hil.link.host.lost_samples == 0;
    const std::string difference =
        comparable ? hs::first_difference(scenario, hil.result.trace, sil.trace) : std::string();
    nlohmann::ordered_json metrics = nlohmann::ordered_json::parse(hs::metrics_json(scenario, {hil.result}, {}));
    metrics["link"] = nlohmann::ordered_json::parse(hs::link_json(hil.link));
    const std::string not_compared =
        comparable ? std::string()
                   : "not compared: with the board's clock, the thrusters held the last command for " +
                         std::to_string(hil.link.host.lost_samples) + " lost commands, which SIL does not do";
    metrics["sil"] = !comparable          ? nlohmann::ordered_json(not_compared)
                     : difference.empty() ? nlohmann::ordered_json("identical")
                                          : nlohmann::ordered_json(difference);
    ms::OutputFiles files;
    files.emplace_back(std::string(hs::to_string(method)) + ".csv", hs::trace_csv(scenario, hil.result));
    files.emplace_back("metrics.json", metrics.dump(2) + "\n");
    ms::write_files_atomically(o.out_dir, files);
    const hs::HostLinkCounters& c = hil.link.host;
    const std::string peer = !options.peer.text.empty() ? options.peer.text
                                                        : (o.link.target.empty() ? "host" : o.link.target) + " (" +
                                                              options.peer_command.back() + ")";
    std::cout << "hostsim hil: " << mission.mission.name << ", " << hs::to_string(method) << ", " << o.arith
              << ", peer " << peer << ": " << c.sent << " messages sent, " << c.received << " received, " << c.timeouts
              << " timeouts, " << c.retries << " retries, " << c.lost_samples << " samples lost, " << c.frame.errors()
              << " bad frames\n";
    const nlohmann::ordered_json& timing = metrics["link"]["timing"];
    if (timing["round_trip_s"].contains("median"))
      std::cout << "round trip: median " << timing["round_trip_s"]["median"].get<double>() * 1e6 << " us, p99 "
                << timing["round_trip_s"]["p99"].get<double>() * 1e6 << " us, max "
                << timing["round_trip_s"]["max"].get<double>() * 1e6 << " us; " << timing["exchange_bytes"]
                << " bytes an exchange\n";
    if (options.realtime.board_clock && timing["step_s"].contains("median"))
      std::cout << "board clock: period " << timing["period_s"].get<double>() * 1e3 << " ms; step median "
                << timing["step_s"]["median"].get<double>() * 1e6 << " us, max "
                << timing["step_s"]["max"].get<double>() * 1e6 << " us; " << timing["board_overruns"] << " overruns, "
                << timing["board_missed"] << " measurements after their release\n";
    if (options.realtime.enabled)
      std::cout << "realtime: period " << timing["period_s"].get<double>() * 1e3 << " ms, deadline "
                << timing["deadline_s"].get<double>() * 1e3 << " ms: " << timing["deadline_misses"]
                << " deadline misses (" << timing["grace_misses"] << " in the grace period), " << timing["overruns"]
                << " overruns, " << c.late << " late replies\n";
    if (!comparable) {
      std::cout << not_compared << "\n";
      return ms::exit_code(ExitStatus::ok);
    }
    if (difference.empty()) {
      std::cout << "identical over " << hil.result.trace.rows << " steps\n";
      if (board.first_missed >= 0)
        std::cout << "with the board's clock " << board.board_missed
                  << " measurements came after their release (the first at sample " << board.first_missed
                  << "): withheld from SIL's firmware as from the board's\n";
      return ms::exit_code(ExitStatus::ok);
    }
    std::cout << "differ: " << difference << "\n";
    return ms::exit_code(ExitStatus::other);  // HIL and SIL differ (docs/hostsim.md)
  } catch (...) {
    return ms::report_exception(o.mission_file, std::cerr,
                                {hs::no_reference_arc_error(o.mission_file),
                                 hs::unsupported_error(o.mission_file),
                                 hs::forces_error(o.mission_file),
                                 hs::reentry_error(o.mission_file),
                                 srpctl::gaingen::design_bad_input(o.mission_file),
                                 srpctl::gaingen::design_infeasible(o.mission_file),
                                 {ms::is_a<hs::HilLinkError>, ExitStatus::other, ms::error_prefix(command, "link: ")}});
  }
}
