// `hostsim hil MISSION.toml --target T --out DIR ...` (hil_command.hpp, docs/hostsim.md).
#include "hil_command.hpp"

#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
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

struct Target {
  const char* name;
  const char* preset;                 // build/<preset>/bin holds its images
  const char* suffix;                 // of the image file
  std::vector<std::string> emulator;  // argv before the image
};

// qemu-system-arm on an MPS2 board: UART0 is the link (a raw stdio character device: no multiplexer, so
// no escape character and no signals); semihosting is enabled for the start-up code; no display, no monitor.
std::vector<std::string> mps2(const char* machine) {
  return {"qemu-system-arm",
          "-M",
          machine,
          "-display",
          "none",
          "-monitor",
          "none",
          "-semihosting-config",
          "enable=on,target=native",
          "-chardev",
          "stdio,id=link,mux=off,signal=off",
          "-serial",
          "chardev:link",
          "-kernel"};
}

// qemu-system-sparc on leon3_generic: its one APBUART is the link, connected as on the MPS2 boards; the image
// carries its own start-up (firmware/boards/leon3), no semihosting.
std::vector<std::string> leon3() {
  return {"qemu-system-sparc", "-M",      "leon3_generic", "-display",     "none",
          "-monitor",          "none",    "-chardev",      "stdio,id=link,mux=off,signal=off",
          "-serial",           "chardev:link", "-kernel"};
}

const std::vector<Target>& targets() {
  static const std::vector<Target> t = {
      {"host", "host", "", {}},
      {"aarch64", "aarch64-linux", "", {"qemu-aarch64", "-L", "/usr/aarch64-linux-gnu"}},
      {"riscv64", "riscv64-linux", "", {"qemu-riscv64", "-L", "/usr/riscv64-linux-gnu"}},
      {"powerpc", "powerpc-linux", "", {"qemu-ppc", "-cpu", "750", "-L", "/usr/powerpc-linux-gnu"}},
      {"cortex-m4f", "cortex-m4f", ".elf", mps2("mps2-an386")},
      {"cortex-m7", "cortex-m7", ".elf", mps2("mps2-an500")},
      {"leon3", "leon3", ".elf", leon3()},
  };
  return t;
}

}  // namespace

void add_link_options(CLI::App& cmd, HilLinkCli& link, const std::string& target_option) {
  cmd.add_option(target_option, link.target,
                 "peer: host" + std::string(target_option == "--target" ? " (default)" : "") +
                     ", aarch64, riscv64, powerpc, cortex-m4f, cortex-m7 or leon3");
  cmd.add_option("--image", link.image, "peer image (default: build/<preset>/bin/hil_<mission>[.elf])");
  cmd.add_option("--timeout-ms", link.timeout_ms, "wait per attempt for a reply [ms] (default 1000)")
      ->check(CLI::Range(1, 600000));
  cmd.add_option("--hello-timeout-ms", link.hello_timeout_ms,
                 "wait per HELLO attempt [ms] (default 10000: an emulator boots first)")
      ->check(CLI::Range(1, 600000));
  cmd.add_option("--attempts", link.attempts, "attempts per sample and for HELLO (default 4)")
      ->check(CLI::Range(1, 100));
  cmd.add_option("--max-lost", link.max_lost, "lost samples in a row that end the run (default 10)")
      ->check(CLI::Range(1L, 1000000000L));
  cmd.add_option("--link-faults", link.faults, "faults to inject on the link (docs/hostsim.md)");
}

hs::HilOptions hil_options(const HilLinkCli& link, const std::string& target_option, const std::string& mission_file) {
  const std::string name = link.target.empty() ? "host" : link.target;
  const Target* target = nullptr;
  for (const Target& t : targets())
    if (name == t.name) target = &t;
  if (target == nullptr)
    throw std::invalid_argument(target_option + ": unknown target \"" + link.target +
                                "\"; expected host, aarch64, riscv64, powerpc, cortex-m4f, cortex-m7 or leon3");
  hs::HilOptions options;
  options.faults = hs::parse_link_faults(link.faults);
  options.timeout_ms = link.timeout_ms;
  options.hello_timeout_ms = link.hello_timeout_ms;
  options.attempts = link.attempts;
  options.max_lost = link.max_lost;
  std::string image = link.image;
  if (image.empty()) {
    std::string stem = std::filesystem::path(mission_file).stem().string();
    for (char& c : stem)
      if (c == '-') c = '_';
    // The preset build directories are siblings of the one this hostsim was built in (build/<preset>).
    image = (srpctl::mission::executable_dir().parent_path().parent_path() / target->preset / "bin" /
             ("hil_" + stem + target->suffix))
                .string();
  }
  if (!std::filesystem::exists(image))
    throw std::invalid_argument("--image: no peer image " + image + " (build it: cmake --build --preset " +
                                target->preset + " --target hil_<mission>, or give --image)");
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
    hs::HilRun hil = hs::fly_hil(scenario, mission, method, *arith, hs::own_tables_sha256(mission), options);
    const hs::MethodResult sil = hs::fly_method(scenario, prepared, *arith);
    const std::string difference = hs::first_difference(scenario, hil.result.trace, sil.trace);
    nlohmann::ordered_json metrics = nlohmann::ordered_json::parse(hs::metrics_json(scenario, {hil.result}, {}));
    metrics["link"] = nlohmann::ordered_json::parse(hs::link_json(hil.link));
    metrics["sil"] = difference.empty() ? nlohmann::ordered_json("identical") : nlohmann::ordered_json(difference);
    ms::OutputFiles files;
    files.emplace_back(std::string(hs::to_string(method)) + ".csv", hs::trace_csv(scenario, hil.result));
    files.emplace_back("metrics.json", metrics.dump(2) + "\n");
    ms::write_files_atomically(o.out_dir, files);
    const hs::HostLinkCounters& c = hil.link.host;
    std::cout << "hostsim hil: " << mission.mission.name << ", " << hs::to_string(method) << ", " << o.arith
              << ", peer " << (o.link.target.empty() ? "host" : o.link.target) << " (" << options.peer_command.back()
              << "): " << c.sent << " messages sent, " << c.received << " received, " << c.timeouts << " timeouts, "
              << c.retries << " retries, " << c.lost_samples << " samples lost, " << c.frame.errors()
              << " bad frames\n";
    if (difference.empty()) {
      std::cout << "identical over " << hil.result.trace.rows << " steps\n";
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
