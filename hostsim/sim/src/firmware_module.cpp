// Compiling, caching and loading the firmware step (firmware_module.hpp).
#include "srpctl/hostsim/firmware_module.hpp"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <system_error>
#include <vector>

#include "srpctl/gaingen/sha256.hpp"
#include "srpctl/hostsim/scenario.hpp"

extern char** environ;

namespace srpctl::hostsim {

namespace fs = std::filesystem;

namespace {

// The firmware's flags (cmake/SrpctlTargets.cmake, srpctl_firmware_options, and the toolchains'
// -ffp-contract=off), as a shared object. Hidden visibility: every module names its tables and step
// instances alike (namespace srpctl::gains::sil), and exported C++ inline variables are unified across the
// whole process (STB_GNU_UNIQUE, even under RTLD_LOCAL), so only the C entry points (SRPCTL_API) may be
// exported, or a second module would fly the first one's tables.
const std::vector<std::string> kFlags = {"-std=c++17",
                                         "-O3",
                                         "-fPIC",
                                         "-shared",
                                         "-ffp-contract=off",
                                         "-fno-exceptions",
                                         "-fno-rtti",
                                         "-fvisibility=hidden",
                                         "-fvisibility-inlines-hidden",
                                         "-Wall",
                                         "-Wextra",
                                         "-Werror"};
constexpr const char* kStem = "sil";
constexpr const char* kIdentifier = "sil";

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << bytes;
  out.close();
  if (!out) throw CacheError("cannot write " + p.string());
}

fs::path executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw CacheError("cannot find hostsim's own directory (/proc/self/exe): " + ec.message());
  return exe.parent_path();
}

// The firmware headers next to hostsim: <bin>/../include (the install prefix, or the build tree, which
// stages the same layout).
fs::path firmware_include_dir() {
  const fs::path dir = (executable_dir() / ".." / "include").lexically_normal();
  if (!fs::exists(dir / "srpctl" / "firmware" / "controller.hpp"))
    throw CacheError("the firmware headers are not next to hostsim: no " +
                     (dir / "srpctl" / "firmware" / "controller.hpp").string() +
                     " (hostsim compiles the firmware step from them; install srpctl whole)");
  return dir;
}

std::string compiler() {
  const char* env = std::getenv("SRPCTL_CXX");
  return env != nullptr && *env != '\0' ? env : SRPCTL_HOST_CXX;
}

// SHA-256 over every file of the firmware headers, in path order: a changed header is another key.
std::string headers_digest(const fs::path& include) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(include / "srpctl"))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::string all;
  for (const fs::path& f : files)
    // Lexically: the iterator's paths are under `include`, and fs::relative would canonicalize both for each
    // header (system calls; the same names unless a header is a symbolic link).
    all += f.lexically_relative(include).generic_string() + "\n" + gaingen::sha256_hex(read_file(f)) + "\n";
  return gaingen::sha256_hex(all);
}

// The firmware headers and their digest. They do not change under a running hostsim, so they are read
// once per process, not once per method (or per Monte Carlo worker).
struct FirmwareHeaders {
  fs::path include;
  std::string digest;
};

const FirmwareHeaders& firmware_headers() {
  static const FirmwareHeaders headers = [] {
    const fs::path include = firmware_include_dir();
    return FirmwareHeaders{include, headers_digest(include)};
  }();
  return headers;
}

// Runs argv, its output into `log`; the exit status (or -1 if it could not start).
int run(const std::vector<std::string>& argv, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int started = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// The entry is whole and unchanged: its module's SHA-256 is the one recorded when it was made.
bool entry_intact(const fs::path& entry) {
  std::error_code ec;
  if (!fs::exists(entry / "module.so", ec) || !fs::exists(entry / "module.so.sha256", ec)) return false;
  std::string recorded = read_file(entry / "module.so.sha256");
  while (!recorded.empty() && (recorded.back() == '\n' || recorded.back() == ' ')) recorded.pop_back();
  return recorded == gaingen::sha256_hex(read_file(entry / "module.so"));
}

std::string first_lines(const std::string& text, int n) {
  std::string out;
  std::istringstream s(text);
  std::string line;
  for (int i = 0; i < n && std::getline(s, line); ++i) out += "\n  " + line;
  return out;
}

// The C entry point's lane of an arithmetic: its bit in srpctl_mission_info::arithmetic_mask, its index in
// lanes_ (mission::Arithmetic's value, numbered as the lanes: names.hpp).
std::size_t lane_index(mission::Arithmetic a) { return static_cast<std::size_t>(a); }

}  // namespace

FirmwareModule::~FirmwareModule() {
  if (handle_ != nullptr) dlclose(handle_);
}

const ModuleLane& FirmwareModule::lane(mission::Arithmetic a) const {
  const std::size_t i = lane_index(a);
  if (!lanes_[i].present())
    throw Unsupported("the firmware " + source_ + " has no " + std::string(mission::to_string(a)) +
                      " step (its mission's firmware.arithmetics lacks it)");
  return lanes_[i];
}

std::shared_ptr<const FirmwareModule> FirmwareModule::load(const fs::path& file, const std::string& identifier,
                                                           const std::string& source_description) {
  std::shared_ptr<FirmwareModule> m(new FirmwareModule());
  m->source_ = source_description;
  m->handle_ = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (m->handle_ == nullptr) {
    const char* why = dlerror();
    throw Unsupported("cannot load the firmware " + file.string() + ": " + (why != nullptr ? why : "dlopen failed"));
  }
  const std::string prefix = "srpctl_" + identifier + "_";
  const auto symbol = [&](const std::string& name) { return dlsym(m->handle_, (prefix + name).c_str()); };
  using Info = const srpctl_mission_info* (*)();
  const auto info = reinterpret_cast<Info>(symbol("info"));
  if (info == nullptr)
    throw Unsupported("the firmware " + file.string() + " has no " + prefix +
                      "info(): not the C entry point of a mission " + "named " + identifier +
                      " (srpctl_add_mission NAME, or gaingen design --identifier)");
  m->info_ = info();
  for (const auto& [name, arithmetic] : mission::Keywords<mission::Arithmetic>::kAll) {
    const std::size_t i = lane_index(arithmetic);
    if ((m->info_->arithmetic_mask & (1u << i)) == 0) continue;
    const std::string lane = std::string(name) + "_";
    ModuleLane& l = m->lanes_[i];
    l.create = reinterpret_cast<int (*)(void*)>(symbol(lane + "create"));
    l.step_si = reinterpret_cast<std::uint32_t (*)(void*, const double*, int, double*)>(symbol(lane + "step_si"));
    l.step_guided = reinterpret_cast<std::uint32_t (*)(void*, std::uint32_t, const double*, int, double*)>(
        symbol(lane + "step_guided"));
    l.reset = reinterpret_cast<void (*)(void*)>(symbol(lane + "reset"));
    l.counters = reinterpret_cast<void (*)(const void*, srpctl_step_counters*)>(symbol(lane + "counters"));
    l.estimate_si = reinterpret_cast<void (*)(const void*, double*)>(symbol(lane + "estimate_si"));
    if (l.create == nullptr || l.step_si == nullptr || l.step_guided == nullptr || l.reset == nullptr ||
        l.counters == nullptr || l.estimate_si == nullptr)
      throw Unsupported("the firmware " + file.string() + " lacks entry points of its " + std::string(name) +
                        " lane (" + prefix + lane + "...): generated by another gaingen version?");
  }
  m->storage_bytes_ = m->info_->storage_bytes;
  return m;
}

fs::path cache_dir() {
  if (const char* d = std::getenv("SRPCTL_CACHE_DIR"); d != nullptr && *d != '\0') return fs::path(d);
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d != nullptr && *d != '\0') return fs::path(d) / "srpctl";
  if (const char* d = std::getenv("HOME"); d != nullptr && *d != '\0') return fs::path(d) / ".cache" / "srpctl";
  throw CacheError("no cache directory for the compiled firmware: set SRPCTL_CACHE_DIR (or XDG_CACHE_HOME or HOME)");
}

std::shared_ptr<const FirmwareModule> compile_module(const gaingen::EmitInput& design_in,
                                                     const ModuleOptions& options) {
  gaingen::EmitInput in = design_in;
  in.identifier = kIdentifier;
  in.stem = kStem;
  in.mission_file_name = "(hostsim)";  // the banner only: the tables do not depend on it
  in.mission_sha256 = "-";
  const std::string hpp = gaingen::emit_header(in);
  const std::string h = gaingen::emit_c_header(in);
  const std::string cpp = gaingen::emit_c_source(in);
  const FirmwareHeaders& headers = firmware_headers();
  const fs::path& include = headers.include;
  const std::string cxx = compiler();
  std::string flags;
  for (const std::string& f : kFlags) flags += f + " ";
  const std::string key = gaingen::sha256_hex("srpctl sil module 1\n" + cxx + "\n" + SRPCTL_HOST_CXX_ID + "\n" + flags +
                                              "\n" + headers.digest + "\n" + gaingen::sha256_hex(hpp) + "\n" +
                                              gaingen::sha256_hex(h) + "\n" + gaingen::sha256_hex(cpp));
  const fs::path root = cache_dir() / "sil";
  const fs::path entry = root / key;
  const std::string description = "compiled from the generated tables (cache " + entry.string() + ")";
  std::error_code ec;
  if (fs::exists(entry, ec)) {
    if (entry_intact(entry)) return FirmwareModule::load(entry / "module.so", kIdentifier, description);
    if (options.note)
      options.note("the cache entry " + entry.string() + " is corrupt (its module's SHA-256 differs); rebuilding it");
    fs::remove_all(entry, ec);
  }
  fs::create_directories(root, ec);
  if (ec)
    throw CacheError("cannot create the firmware cache " + root.string() + ": " + ec.message() +
                     " (set SRPCTL_CACHE_DIR)");
  std::random_device rd;
  const fs::path work = root / (key + ".tmp-" + std::to_string(getpid()) + "-" + std::to_string(rd()));
  fs::create_directory(work, ec);
  if (ec)
    throw CacheError("cannot write the firmware cache " + root.string() + ": " + ec.message() +
                     " (set SRPCTL_CACHE_DIR)");
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(dir, e);
    }
  } cleanup{work};
  write_file(work / (std::string(kStem) + ".hpp"), hpp);
  write_file(work / (std::string(kStem) + ".h"), h);
  write_file(work / (std::string(kStem) + ".cpp"), cpp);
  if (options.note)
    options.note("compiling the firmware step of " + in.mission.mission.name + " (" + cxx + "): " + entry.string());
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> argv{cxx};
  argv.insert(argv.end(), kFlags.begin(), kFlags.end());
  argv.insert(argv.end(), {"-I", work.string(), "-I", include.string(), "-o", (work / "module.so").string(),
                           (work / (std::string(kStem) + ".cpp")).string()});
  const int status = run(argv, work / "compile.log");
  if (status != 0)
    throw CacheError("compiling the firmware step failed (" + cxx +
                     (status < 0 ? ": cannot run it" : ", exit status " + std::to_string(status)) +
                     "; SRPCTL_CXX names another compiler):" + first_lines(read_file(work / "compile.log"), 12));
  write_file(work / "module.so.sha256", gaingen::sha256_hex(read_file(work / "module.so")) + "\n");
  fs::rename(work, entry, ec);
  if (ec && !entry_intact(entry))  // another process may have placed the same entry first: then use it
    throw CacheError("cannot place the cache entry " + entry.string() + ": " + ec.message());
  if (options.note) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::ostringstream t;
    t.precision(2);
    t << std::fixed << s;
    options.note("compiled in " + t.str() + " s");
  }
  return FirmwareModule::load(entry / "module.so", kIdentifier, description);
}

void require_tables(const FirmwareModule& module, const std::string& tables_sha256, const gaingen::EmitInput& in) {
  const srpctl_mission_info& i = module.info();
  const Eigen::Index n = in.design.plant.A.rows();
  const auto nz = static_cast<std::uint32_t>(in.design.observer.A.rows());
  const auto dims = [](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    return "(" + std::to_string(a) + " plant states, " + std::to_string(b) + " disturbance states, " +
           std::to_string(c) + " inputs, " + std::to_string(d) + " outputs)";
  };
  const std::string want =
      dims(static_cast<std::uint32_t>(n), nz - static_cast<std::uint32_t>(n),
           static_cast<std::uint32_t>(in.design.plant.B.cols()), static_cast<std::uint32_t>(in.design.plant.C.rows()));
  const std::string have = dims(i.plant_states, i.disturbance_states, i.inputs, i.outputs);
  if (tables_sha256 != i.tables_sha256)
    throw Unsupported(
        "the firmware " + module.source() + " flies other tables than this mission's design: its tables of mission \"" +
        i.name + "\" " + have + ", " + i.generator + ", sha256 " + i.tables_sha256 + "; this design " + want +
        ", gaingen " + gaingen::kGeneratorVersion + ", sha256 " + tables_sha256 +
        (have != want ? " (the dimensions differ)" : " (same dimensions: the gains, limits or formats differ)") +
        "; rebuild it from this mission file");
}

}  // namespace srpctl::hostsim
