// What `gaingen design` writes: the generated header and the report. Both are pure functions of the
// mission bytes and the design, so the same input gives byte-identical output (no timestamps).
//
// gains.hpp: one constexpr srpctl::fw::Gains aggregate per requested arithmetic, every literal printed
// so that it round-trips exactly (hex-float for double and float, raw int32 for Q), a DO-NOT-EDIT
// banner with generator version and the mission file's SHA-256, and static_asserts on the dimensions
// and on the closed-loop spectral radius. Of Phi - I, Gamma and C it emits the parts the tables store
// (table_layout.hpp); a design whose dropped parts are not zero is an internal error
// (std::invalid_argument), never silently dropped.
// design.json: the contract keys of docs/design.md 2.3 and the rest of the analysis.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "srpctl/gaingen/design.hpp"
#include "srpctl/gaingen/quantize.hpp"
#include "srpctl/version.hpp"

namespace srpctl::gaingen {

inline constexpr const char* kGeneratorVersion = SRPCTL_VERSION_STRING;

struct EmitInput {
  const mission::Mission& mission;
  const Design& design;
  const std::optional<QuantizedDesign>& quantized;  // present iff q31 is requested
  std::string mission_file_name;                    // as given on the command line, for the banner
  std::string mission_sha256;                       // of the file's bytes
  std::string identifier = "";                      // the namespace and C prefix; empty: identifier(mission.name)
  std::string stem = "gains";                       // file names: <stem>.hpp, <stem>.h (C entry point), <stem>.cpp
  std::vector<std::string> mission_overrides = {};  // --set KEY=VALUE in order (design.json mission.overrides)
};

std::string emit_header(const EmitInput& in);

/// SHA-256 (hex) of the tables section of emit_header's output: the emitted fw::Gains aggregates and their
/// checks, nothing that names the mission or its file. Firmware is identified by it (HIL, hostsim).
std::string tables_sha256(const EmitInput& in);

/// The C entry point of the mission's firmware (<stem>.h, C99) and its implementation (<stem>.cpp, C++17
/// over the step of <stem>.hpp): create, step in stored and SI units, reset, counters and estimate per
/// emitted arithmetic, prefix srpctl_<identifier>_<arithmetic>_ (emit_c_entry.cpp states the API).
std::string emit_c_header(const EmitInput& in);
std::string emit_c_source(const EmitInput& in);

/// A C/C++ string literal of `text` (quotes, backslashes and bytes outside printable ASCII escaped).
std::string c_string(const std::string& text);
std::string emit_json(const EmitInput& in);

/// What `gaingen design` writes: the three sources rendered, design.json as a producer that writes it to
/// a sink as it is made (written straight into its file, it is never held whole: 0.2 to 2 MB of heap
/// that a short process would fault in page by page). The tables section and its SHA-256 are computed
/// once for all four.
struct GeneratedFiles {
  std::string header;                                                      // <stem>.hpp
  std::string c_header;                                                    // <stem>.h
  std::string c_source;                                                    // <stem>.cpp
  std::function<void(const std::function<void(std::string_view)>&)> json;  // design.json, to the sink given
};
GeneratedFiles emit_all(const EmitInput& in);

/// The C++ identifier for a mission name: [A-Za-z0-9_], not starting with a digit.
std::string identifier(const std::string& name);

}  // namespace srpctl::gaingen
