// Where hostsim finds what it needs at run time: relative to its own executable, never a path of the
// source or build tree, so that an installed prefix can be moved (docs/integration.md). The build tree
// has the same layout (hostsim/app/CMakeLists.txt stages it), so both work alike.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "srpctl/mission/mission.hpp"

/// The directory of the running executable (/proc/self/exe); std::filesystem::filesystem_error when
/// it cannot be read.
std::filesystem::path executable_dir();

/// hostsim's run-time data, <executable dir>/../share/srpctl: report/make_report.py.
std::filesystem::path data_dir();

/// The shipped gravity field, <data dir>/gravity/GGM03S-degree20.txt (docs/gravity.md).
std::filesystem::path shipped_gravity_file();

/// mission::parse_mission, with forces.gravity_file set to shipped_gravity_file() when [forces] uses a gravity model
/// and the file names none (the one place hostsim fills in its shipped data).
srpctl::mission::Mission parse_mission_with_shipped_data(const std::string& bytes, const std::string& file,
                                                         const std::vector<std::string>& overrides = {});
