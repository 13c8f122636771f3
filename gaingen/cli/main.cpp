// gaingen: mission file -> verified gains, generated constexpr tables and a design report.
//   gaingen design MISSION.toml --out DIR [--stem S] [--quiet]   writes DIR/S.hpp, S.h, S.cpp (S = gains) and
//                                                   DIR/design.json
//   gaingen check MISSION.toml              validates and prints the analysis, writes nothing; with it the
//                                           design model's nominal run against the [firmware] ranges
//                                           (design_model_run.hpp), a warning on stderr per range exceeded
//   (design and check: --set KEY=VALUE, repeatable, overrides a key of the mission; docs/mission-format.md)
//   gaingen init [--template T] [--force] FILE   writes a commented mission file to start from (init.hpp)
//   gaingen --version                       prints "gaingen X.Y.Z" (srpctl/version.hpp)
// Exit status (srpctl/mission/exit_status.hpp): 0 success, 2 bad input, 3 infeasible design, 1 anything else.
// Nothing is written unless everything succeeded; each file is written to a temporary and renamed.
#include <CLI/CLI.hpp>
#include <Eigen/Dense>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#endif

#include "init.hpp"
#include "srpctl/control/errors.hpp"
#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/design_model_run.hpp"
#include "srpctl/gaingen/emit.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/gaingen/sha256.hpp"
#include "srpctl/mission/atomic_file.hpp"
#include "srpctl/mission/exit_status.hpp"
#include "srpctl/mission/guidance_arc.hpp"
#include "srpctl/mission/mission.hpp"
#include "srpctl/mission/shipped_data.hpp"
#include "srpctl/version.hpp"

namespace {

namespace gg = srpctl::gaingen;
namespace ms = srpctl::mission;

struct Result {
  ms::Mission mission;
  gg::Design design;
  std::optional<gg::QuantizedDesign> quantized;
  std::string sha256;
};

// An infeasible design of a valid mission, as FILE:LINE:COL: error: KEY: design infeasible: REASON, pointing
// at the key whose request failed (design.hpp's InfeasibleDesign).
class LocatedInfeasible : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Result run_design(const std::string& file, const std::vector<std::string>& overrides) {
  const std::string bytes = ms::read_mission_file(file);
  Result r{ms::parse_mission_with_shipped_data(bytes, file, overrides), {}, std::nullopt, gg::sha256_hex(bytes)};
  try {
    r.design = gg::design(r.mission);
    for (const ms::Arithmetic a : r.mission.firmware.arithmetics) {
      if (a == ms::Arithmetic::q31) {
        r.quantized = gg::attributed("firmware.arithmetics", [&] { return gg::quantize(r.design, r.mission); });
      }
    }
  } catch (const gg::InfeasibleDesign& e) {
    const ms::SourcePosition at = ms::locate_key(bytes, e.key());
    throw LocatedInfeasible(file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                            ": error: " + e.key() + ": design infeasible: " + e.what());
  }
  return r;
}

std::string eigen_line(const gg::ComplexList& zs, double sample_time_s) {
  std::ostringstream out;
  out.precision(6);
  for (const auto& z : zs) {
    const std::complex<double> s = std::log(z) / sample_time_s;
    out << "\n      z = " << z.real() << (z.imag() < 0 ? " - " : " + ") << std::abs(z.imag()) << "i   s = " << s.real()
        << (s.imag() < 0 ? " - " : " + ") << std::abs(s.imag()) << "i [1/s]";
  }
  return out.str();
}

void print_summary(const Result& r, const std::vector<std::string>& overrides, std::ostream& out) {
  const gg::Design& d = r.design;
  const Eigen::IOFormat fmt(Eigen::StreamPrecision, 0, ", ", "\n      ", "[", "]");
  out.precision(10);
  out << "mission " << r.mission.mission.name << " (sha256 " << r.sha256 << ")\n";
  for (const std::string& o : overrides) out << "  --set " << o << "\n";
  out << "  plant " << ms::to_string(r.mission.plant.model) << ": " << d.plant.A.rows() << " states, "
      << d.plant.B.cols() << " inputs, " << d.plant.C.rows() << " outputs, sample time " << d.sample_time_s << " s\n"
      << "  rank: controllability " << d.rank.controllability << "/" << d.rank.states << ", observability "
      << d.rank.observability << "/" << d.rank.states << ", with disturbance states " << d.rank.augmented_observability
      << "/" << d.rank.augmented_states << "\n"
      << "  LQR continuous: residual " << d.lqr_continuous.residual << "\n      K = " << d.lqr_continuous.K.format(fmt)
      << "\n  LQR discrete: residual " << d.lqr_discrete.residual << "\n      K = " << d.lqr_discrete.K.format(fmt)
      << "\n  controller (" << d.controller_design
      << ") closed-loop eigenvalues:" << eigen_line(d.controller_eigenvalues, d.sample_time_s) << "\n  observer ("
      << ms::to_string(r.mission.observer.design) << (d.observer.disturbance ? ", disturbance states" : "")
      << ", current form) error eigenvalues:" << eigen_line(d.observer.eigenvalues, d.sample_time_s)
      << "\n      L = " << d.observer.L.format(fmt)
      << "\n  disturbance cancellation K_d = " << d.K_disturbance.format(fmt) << " (unmatched part "
      << d.unmatched_disturbance << ")\n"
      << "  closed-loop spectral radius " << d.loop_spectral_radius << "\n";
  if (d.hinf) {
    const gg::HinfReport& h = *d.hinf;
    out << "  H-infinity continuous: gamma_min " << h.gamma_min << " (" << h.bisection_steps
        << " bisection steps), design gamma " << h.gamma << ", residual " << h.residual
        << "\n      K = " << h.K.format(fmt) << "\n  H-infinity discrete (flown): gamma_min " << h.gamma_min_discrete
        << ", gamma " << h.gamma_discrete << " (" << h.gamma_discrete_source << "), residual " << h.residual_discrete
        << ", worst-case margin " << h.worst_case_margin_discrete << "\n      K = " << h.K_discrete.format(fmt) << "\n";
    if (!h.gamma_discrete_note.empty()) out << "      note: " << h.gamma_discrete_note << "\n";
  }
  if (r.quantized) {
    const gg::QuantizedDesign& q = *r.quantized;
    out << "  q31: estimate Q" << gg::kStateFracBits << ", measurements Q" << gg::kMeasurementFracBits << ", commands Q"
        << gg::kCommandFracBits << "; formats phi-I Q" << q.phi_minus_i.frac_bits << ", gamma Q" << q.gamma.frac_bits
        << ", C Q" << q.c.frac_bits << ", L Q" << q.l.frac_bits << ", K Q" << q.k.frac_bits << ", init Q"
        << q.init.frac_bits << "\n      quantized loop spectral radius " << q.loop_spectral_radius
        << " (eigenvalues moved by at most " << q.max_loop_eigenvalue_shift << ")\n      rounding bound: state "
        << q.rounding_bound_state.transpose().format(fmt) << " [m, m/s], command "
        << q.rounding_bound_command.transpose().format(fmt) << " [m/s^2]"
        << (q.rounding_bound_converged ? "" : " (sum not converged: a lower bound)") << "\n";
  }
}

// The design model's nominal run against the declared [firmware] ranges (design_model_run.hpp): one line
// per range axis on `out`, and a warning on `err` for each declared range the run exceeds.
void print_range_check(const Result& r, const std::string& file, std::ostream& out, std::ostream& err) {
  const gg::DesignModelRun run = gg::design_model_run(r.design, r.mission);
  char buf[4096];
  std::snprintf(buf, sizeof buf,
                "  design model's nominal run (no noise; %ld samples of %.6g s; disturbance: %s):\n"
                "      initial deviation: %s\n",
                run.loop.samples + 1, run.loop.sample_time_s, run.disturbance_source.c_str(),
                r.mission.plant.model == ms::PlantModel::explicit_matrices
                    ? "scenario.initial_state"
                    : (run.meco_velocity_omitted
                           ? "the injection errors only: the MECO-vs-arc velocity difference of scenario.meco_velocity "
                             "is left out (gaingen has no Lambert solver; hostsim ranges flies it)"
                           : "the injection errors (MECO on the arc)"));
  out << buf;
  if (!run.peaks.finite) out << "      the run's signals are not finite\n";
  for (const gg::RangeCheck& c : gg::check_ranges(run, r.mission)) {
    const std::string unit = c.unit.empty() ? "" : " " + c.unit;
    std::string declared = "not declared";
    if (c.declared) {
      char v[64];
      std::snprintf(v, sizeof v, "%.6g", *c.declared);
      declared = v + unit;
    }
    std::snprintf(buf, sizeof buf, "      firmware.%s (axis %s): declared %s, reached %.3e%s (%s at t = %.6g s)%s\n",
                  c.key.c_str(), c.axis.c_str(), declared.c_str(), c.reached.value, unit.c_str(), c.signal.c_str(),
                  c.reached.t_s, c.declared ? (c.holds() ? ": holds" : ": EXCEEDED") : "");
    out << buf;
    if (c.declared && !c.holds()) {
      std::snprintf(buf, sizeof buf,
                    "gaingen check: warning: firmware.%s (axis %s): declared %.6g%s, the design model's nominal run "
                    "reaches %.3e%s at t = %.6g s; hostsim ranges %s proposes ranges from the truth\n",
                    c.key.c_str(), c.axis.c_str(), *c.declared, unit.c_str(), c.reached.value, unit.c_str(),
                    c.reached.t_s, file.c_str());
      err << buf;
    }
  }
}

// Runs the command; what ends it is reported as docs/design.md 2.4 says (srpctl/mission/exit_status.hpp).
template <typename Action>
int guarded(const std::string& file, Action&& action) {
  try {
    action();
    return ms::exit_code(ms::ExitStatus::ok);
  } catch (...) {
    return ms::report_exception(
        file, std::cerr,
        {{ms::is_a<LocatedInfeasible>, ms::ExitStatus::infeasible, ""},  // already FILE:LINE:COL: error: KEY:
         gg::design_bad_input(file),
         gg::design_infeasible(file),
         // The guidance arc the tables carry (kGuidance): solved, and corrected under [forces], here too.
         ms::no_reference_arc_error(file + ":0:0"),
         ms::forces_error(file),
         ms::reentry_error(file)});
  }
}

#if defined(__GLIBC__)
// Fresh heap for a design, its pages populated in one call and handed back to glibc, which keeps them (the
// trim threshold in main): on a virtual machine a page fault costs about 10 us and a populated page about
// 1 us, and a paper design faulted in some 270 pages of heap one at a time (3 ms of its 25). A hint only:
// a kernel without MADV_POPULATE_WRITE (before Linux 5.14) refuses it, and the pages fault in as before.
void populate_heap(std::size_t bytes) {
  void* block = std::malloc(bytes);
  if (block == nullptr) return;
#if defined(MADV_POPULATE_WRITE)
  const auto page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const auto start = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t first = (start + page - 1) / page * page, last = (start + bytes) / page * page;
  if (last > first) (void)::madvise(reinterpret_cast<void*>(first), last - first, MADV_POPULATE_WRITE);
#endif
  std::free(block);
}
#endif

}  // namespace

int main(int argc, char** argv) {
#if defined(__GLIBC__)
  // A design allocates and frees buffers above glibc's 128 KiB mmap threshold again and again (the loops'
  // samples, design.json's text): from the heap, their pages are reused instead of mapped and faulted in
  // afresh each time (a sixth of the page faults of a paper design).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
  CLI::App app{"gaingen: observer and controller gains from a srpctl mission file"};
  app.set_version_flag("--version", std::string("gaingen ") + SRPCTL_VERSION_STRING);
  app.require_subcommand(1);
  std::string mission_file;
  std::string out_dir;
  std::string stem = "gains";
  std::string id;
  bool quiet = false;
  std::vector<std::string> overrides;
  const std::string set_help =
      "override one key of the mission: KEY a dotted path (controller.sample_time), VALUE a TOML value; "
      "repeatable, applied in order (docs/mission-format.md, \"Overriding keys\")";

  CLI::App* design = app.add_subcommand(
      "design",
      "design the gains and write DIR/STEM.hpp (tables), DIR/STEM.h and DIR/STEM.cpp (C entry point), DIR/design.json");
  design->add_option("mission", mission_file, "mission file (TOML)")->required();
  design->add_option("--out", out_dir, "output directory (created if missing)")->required();
  design->add_option("--stem", stem, "file name of the generated sources, without extension (default gains)")
      ->check([](const std::string& v) {
        const bool ok =
            !v.empty() && v.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") ==
                              std::string::npos;
        return ok ? std::string() : "expected letters, digits, '_' or '-'";
      });
  design
      ->add_option(
          "--identifier", id,
          "C++ namespace srpctl::gains::ID and C prefix srpctl_ID_ (default: the mission name, other characters "
          "than letters, digits and '_' as '_')")
      ->check([](const std::string& v) {
        const bool ok =
            !v.empty() && !(v[0] >= '0' && v[0] <= '9') &&
            v.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_") == std::string::npos;
        return ok ? std::string() : "expected a C identifier: letters, digits and '_', not starting with a digit";
      });
  design->add_flag("--quiet", quiet, "print nothing but errors");
  design->add_option("--set", overrides, set_help)->type_name("KEY=VALUE")->take_all()->allow_extra_args(false);
  CLI::App* check = app.add_subcommand("check", "validate the mission and print the analysis; writes nothing");
  check->add_option("mission", mission_file, "mission file (TOML)")->required();
  check->add_option("--set", overrides, set_help)->type_name("KEY=VALUE")->take_all()->allow_extra_args(false);
  std::string init_template(gg::cli::kDefaultTemplate);
  bool force = false;
  CLI::App* init = app.add_subcommand(
      "init", "write a commented, valid mission file to start from (docs/mission-format.md, \"Starting a mission\")");
  init->add_option("file", mission_file, "the mission file to write (TOML); its stem becomes [mission] name")
      ->required();
  init->add_option("--template", init_template,
                   "the mission to start from: paper (the paper's scenario), leo (a CubeSat in low Earth orbit), "
                   "geo (a geostationary satellite keeping its slot), explicit (a plant given as matrices)")
      ->check(CLI::IsMember(gg::cli::template_names()))
      ->capture_default_str();
  init->add_flag("--force", force, "replace the file if it exists");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return ms::exit_code(status == 0 ? ms::ExitStatus::ok : ms::ExitStatus::bad_input);
  }

  if (*init) return gg::cli::init_command(init_template, mission_file, force, std::cout, std::cerr);
#if defined(__GLIBC__)
  populate_heap(std::size_t{1} << 20);  // a paper H-infinity design peaks at 0.65 MB of heap (valgrind massif)
#endif
  if (*check) {
    return guarded(mission_file, [&] {
      const Result r = run_design(mission_file, overrides);
      print_summary(r, overrides, std::cout);
      print_range_check(r, mission_file, std::cout, std::cerr);
    });
  }
  return guarded(mission_file, [&] {
    const Result r = run_design(mission_file, overrides);
    gg::EmitInput in{r.mission, r.design, r.quantized, mission_file, r.sha256};
    in.mission_overrides = overrides;
    in.stem = stem;
    in.identifier = id;
    gg::GeneratedFiles generated = gg::emit_all(in);
    // The four files appear together: all staged before any is renamed into place, design.json written
    // into its temporary as it is made; a failure on the way leaves the directory as it was.
    ms::OutputFiles files;
    files.emplace_back(stem + ".hpp", std::move(generated.header));
    files.emplace_back(stem + ".h", std::move(generated.c_header));
    files.emplace_back(stem + ".cpp", std::move(generated.c_source));
    files.emplace_back("design.json", ms::OutputFile::Produce(std::move(generated.json)));
    ms::write_files_atomically(out_dir, files);
    if (!quiet) print_summary(r, overrides, std::cout);
  });
}
