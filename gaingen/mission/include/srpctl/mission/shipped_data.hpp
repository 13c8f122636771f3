// The data srpctl ships for its tools (gaingen, hostsim), found relative to the running executable, never a path
// of the source or build tree, so that an installed prefix can be moved (docs/integration.md): <bin>/../share/srpctl,
// installed and in the build tree alike (gaingen/mission/CMakeLists.txt stages it).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "srpctl/mission/mission.hpp"

namespace srpctl::mission {

/// The directory of the running executable (/proc/self/exe); std::filesystem::filesystem_error when it cannot be read.
std::filesystem::path executable_dir();

/// The tools' run-time data, <executable dir>/../share/srpctl.
std::filesystem::path shipped_data_dir();

/// The shipped gravity field, <data dir>/gravity/GGM03S-degree20.txt (docs/gravity.md).
std::filesystem::path shipped_gravity_file();

/// parse_mission, with forces.gravity_file set to shipped_gravity_file() when [forces] uses a gravity model and the
/// file names none (the one place the tools fill in the shipped data).
Mission parse_mission_with_shipped_data(const std::string& bytes, const std::string& file,
                                        const std::vector<std::string>& overrides = {});

}  // namespace srpctl::mission
