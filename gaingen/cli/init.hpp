// gaingen init [--template NAME] [--force] FILE: writes a commented, valid mission file to start from
// (docs/mission-format.md, "Starting a mission").
//
// The templates are srpctl's own mission files, embedded when gaingen is built (init_templates.hpp; the list
// is in gaingen/cli/CMakeLists.txt): paper, leo (the default), geo and explicit. The file written is
//   a header comment: `gaingen init --template NAME` and gaingen's version made it, it is the user's to edit,
//     the keys are documented in docs/mission-format.md; then one empty line;
//   the template's text unchanged, except the string of its [mission] name line, which becomes FILE's stem
//     when that is a name every tool takes (mission_name_from below), so that two inits give two names.
// The text is loaded (srpctl::mission::parse_mission) before anything is written: a template that does not load
// is an internal error. FILE is written atomically (srpctl/mission/atomic_file.hpp: a reader sees no file or
// the whole one). An existing FILE is refused unless `force`; a directory is refused always.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace srpctl::gaingen::cli {

// The template `gaingen init` uses without --template: the realistic case (a CubeSat in LEO with bounded
// thrust, sensor noise and shadow), not the paper's scenario with its 9.6 km/s injection error.
inline constexpr std::string_view kDefaultTemplate = "leo";

// The templates' names, in the order of the list in gaingen/cli/CMakeLists.txt.
std::vector<std::string> template_names();

// FILE's stem (its name without the last extension) when it is a mission name that every tool takes: one or
// more letters, digits, '-', '_' and '.', starting with a letter or digit (the loader takes any non-empty
// string; `hostsim run --golden` refuses others, hostsim/app/main.cpp); otherwise nothing.
std::optional<std::string> mission_name_from(const std::filesystem::path& file);

// The text `gaingen init --template template_name` writes, with [mission] name = `mission_name` if given
// (the template's own name otherwise). Throws std::invalid_argument for an unknown template and
// std::logic_error for a template without a [mission] name = "..." line.
std::string init_text(std::string_view template_name, const std::optional<std::string>& mission_name);

// The command: writes init_text(template_name, mission_name_from(file)) to `file`, prints what it wrote on
// `out` and any error on `err` (one line, naming the file); returns the exit status (docs/design.md 2.4):
// 0, 2 when FILE exists (without `force`) or is a directory, 1 when it cannot be written or a template is broken.
int init_command(std::string_view template_name, const std::filesystem::path& file, bool force, std::ostream& out,
                 std::ostream& err);

}  // namespace srpctl::gaingen::cli
