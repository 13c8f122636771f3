// The firmware step hostsim flies: a mission's generated C entry point (gaingen: <stem>.h, <stem>.cpp over
// the constexpr tables of <stem>.hpp) compiled into a shared object and loaded with dlopen. So the code
// under test for any mission, any dimensions the firmware allows and every arithmetic is the firmware's own
// step compiled from that design's generated tables, not a second implementation, with no list of
// missions or dimensions compiled into hostsim.
//
// compile_module: the sources are emitted for the design (identifier "sil"), and compiled by the host C++
// compiler srpctl was built with (SRPCTL_CXX overrides it) against the firmware headers installed next to
// hostsim (<bin>/../include), with the firmware's flags (-std=c++17 -O2 -ffp-contract=off -fno-exceptions
// -fno-rtti). The result is cached by content, as code-generating tools (acados, CasADi) cache theirs:
//   key   = SHA-256 of the generated sources, the firmware headers, the compiler and its flags
//   entry = <cache>/sil/<key>/{module.so, module.so.sha256, sources, compile.log}
//   cache = $SRPCTL_CACHE_DIR, else $XDG_CACHE_HOME/srpctl, else $HOME/.cache/srpctl
// An entry is made in a private directory and renamed into place (atomic: concurrent hostsim processes
// never see half an entry), and used only when its module's SHA-256 matches the one recorded with it; a
// corrupt entry is rebuilt. load_module: a module a user built in their own project (srpctl_add_mission
// gives srpctl_<name>_sil), identified by its srpctl_<identifier>_info().
//
// Errors: CacheError (exit 1) for a cache that cannot be written or a compiler that fails; Unsupported
// (exit 2) for a module that lacks what is asked of it or flies other tables than the design's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>

#include "srpctl/firmware/c_api.h"
#include "srpctl/gaingen/emit.hpp"
#include "srpctl/mission/mission.hpp"

namespace srpctl::hostsim {

class CacheError : public std::runtime_error {
 public:
  explicit CacheError(const std::string& what) : std::runtime_error(what) {}
};

/// One arithmetic's entry points (gaingen/design/src/emit_c_entry.cpp), on opaque storage.
struct ModuleLane {
  int (*create)(void*) = nullptr;
  std::uint32_t (*step_si)(void*, const double*, int, double*) = nullptr;
  std::uint32_t (*step_guided)(void*, std::uint32_t, const double*, int, double*) = nullptr;
  void (*reset)(void*) = nullptr;
  void (*counters)(const void*, srpctl_step_counters*) = nullptr;
  void (*estimate_si)(const void*, double*) = nullptr;
  bool present() const { return create != nullptr; }
};

class FirmwareModule {
 public:
  ~FirmwareModule();
  FirmwareModule(const FirmwareModule&) = delete;
  FirmwareModule& operator=(const FirmwareModule&) = delete;

  const srpctl_mission_info& info() const { return *info_; }
  /// The lane of `a`; Unsupported when the module has none.
  const ModuleLane& lane(mission::Arithmetic a) const;
  /// Bytes of a controller's storage (the generated struct's, the same for every lane).
  std::size_t storage_bytes() const { return storage_bytes_; }
  /// Where it came from, for the outputs ("compiled ... cache entry X" or the user's file).
  const std::string& source() const { return source_; }

  /// dlopens `file` and resolves srpctl_<identifier>_*; Unsupported if it is not such a module.
  static std::shared_ptr<const FirmwareModule> load(const std::filesystem::path& file, const std::string& identifier,
                                                    const std::string& source_description);

 private:
  FirmwareModule() = default;
  void* handle_ = nullptr;
  const srpctl_mission_info* info_ = nullptr;
  ModuleLane lanes_[3];
  std::size_t storage_bytes_ = 0;
  std::string source_;
};

struct ModuleOptions {
  /// A module to fly instead of compiling one (hostsim --firmware), and its identifier.
  std::filesystem::path firmware;
  std::string firmware_identifier;
  /// Notes for the user (compiling, where the cache is); empty: silent.
  std::function<void(const std::string&)> note;
};

/// The cache directory (see the header comment); CacheError when none can be named.
std::filesystem::path cache_dir();

/// The module of `in` (its tables; the identifier is set to "sil"), compiled or from the cache.
std::shared_ptr<const FirmwareModule> compile_module(const gaingen::EmitInput& in, const ModuleOptions& options);

/// Throws Unsupported unless `module` flies tables with SHA-256 `tables_sha256` and these dimensions.
void require_tables(const FirmwareModule& module, const std::string& tables_sha256, const gaingen::EmitInput& in);

}  // namespace srpctl::hostsim
