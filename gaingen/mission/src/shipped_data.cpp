// The tools' shipped data (shipped_data.hpp).
#include "srpctl/mission/shipped_data.hpp"

namespace srpctl::mission {

std::filesystem::path executable_dir() { return std::filesystem::read_symlink("/proc/self/exe").parent_path(); }

// SRPCTL_DATA_DIR_FROM_BIN: the data directory relative to the executable's, one definition in
// gaingen/mission/CMakeLists.txt for the install rules, the staged build tree and this.
std::filesystem::path shipped_data_dir() { return (executable_dir() / SRPCTL_DATA_DIR_FROM_BIN).lexically_normal(); }

std::filesystem::path shipped_gravity_file() { return shipped_data_dir() / "gravity" / "GGM03S-degree20.txt"; }

Mission parse_mission_with_shipped_data(const std::string& bytes, const std::string& file,
                                        const std::vector<std::string>& overrides) {
  Mission m = parse_mission(bytes, file, overrides);
  if (m.forces && m.forces->gravity_file.empty() && m.forces->uses_gravity_file())
    m.forces->gravity_file = shipped_gravity_file();
  return m;
}

}  // namespace srpctl::mission
