// hostsim's run-time paths (runtime_paths.hpp).
#include "runtime_paths.hpp"

std::filesystem::path executable_dir() { return std::filesystem::read_symlink("/proc/self/exe").parent_path(); }

// SRPCTL_DATA_DIR_FROM_BIN: the data directory relative to the executable's, one definition in
// hostsim/app/CMakeLists.txt for the install rules, the staged build tree and this.
std::filesystem::path data_dir() { return (executable_dir() / SRPCTL_DATA_DIR_FROM_BIN).lexically_normal(); }
