// The renderers behind emit.hpp's functions, each given what the tables section already computed: the
// four files of one `gaingen design` share one tables section and one SHA-256 (emit_all).
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "srpctl/gaingen/emit.hpp"

namespace srpctl::gaingen {

// The tables section of gains.hpp: every emitted fw::Gains aggregate with its compile-time checks, and
// nothing that names the mission or its file, so that its SHA-256 identifies what the firmware flies.
struct TablesSection {
  std::string text;
  std::vector<std::string> lanes;  // the emitted tables' names, in Lanes order (double, float, q31)
  std::string sha256;              // of text, hex
};
TablesSection tables_section(const EmitInput& in);

std::string emit_header(const EmitInput& in, const TablesSection& tables);
std::string emit_c_header(const EmitInput& in, const std::string& tables_sha);
std::string emit_c_source(const EmitInput& in, const std::string& tables_sha);
void emit_json(const EmitInput& in, const std::string& tables_sha, const std::function<void(std::string_view)>& sink);

}  // namespace srpctl::gaingen
