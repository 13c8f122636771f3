// Where hostsim finds what it needs at run time: relative to its own executable, never a path of the
// source or build tree, so that an installed prefix can be moved (docs/integration.md). The build tree
// has the same layout (hostsim/app/CMakeLists.txt stages it), so both work alike.
#pragma once

#include <filesystem>

/// The directory of the running executable (/proc/self/exe); std::filesystem::filesystem_error when
/// it cannot be read.
std::filesystem::path executable_dir();

/// hostsim's run-time data, <executable dir>/../share/srpctl: report/make_report.py.
std::filesystem::path data_dir();
