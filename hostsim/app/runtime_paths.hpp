// Where hostsim finds what it needs at run time: srpctl::mission's shipped data (shipped_data.hpp), relative to the
// executable, never a path of the source or build tree (docs/integration.md).
#pragma once

#include <filesystem>

#include "srpctl/mission/shipped_data.hpp"

using srpctl::mission::parse_mission_with_shipped_data;
using srpctl::mission::shipped_gravity_file;

/// hostsim's run-time data, <executable dir>/../share/srpctl: report/make_report.py.
inline std::filesystem::path data_dir() { return srpctl::mission::shipped_data_dir(); }
