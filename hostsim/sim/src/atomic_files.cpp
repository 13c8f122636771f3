// The output directory of a hostsim command (atomic_files.hpp).
#include "srpctl/hostsim/atomic_files.hpp"

#include <system_error>

#include "srpctl/mission/atomic_file.hpp"

namespace srpctl::hostsim {

void write_files_atomically(const std::filesystem::path& dir, const OutputFiles& files) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> staged;
  try {
    for (const auto& [name, text] : files) {
      staged.push_back(dir / ("." + name + ".hostsim-staged"));
      mission::write_file_atomically(staged.back(), text);
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& path : staged) std::filesystem::remove(path, ignored);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) std::filesystem::rename(staged[i], dir / files[i].first);
}

}  // namespace srpctl::hostsim
