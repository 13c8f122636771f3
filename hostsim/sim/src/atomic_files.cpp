// The output directory of a hostsim command (atomic_files.hpp).
#include "srpctl/hostsim/atomic_files.hpp"

#include <system_error>

#include "srpctl/mission/atomic_file.hpp"

namespace srpctl::hostsim {

void write_files_atomically(const std::filesystem::path& dir, const OutputFiles& files) {
  std::filesystem::create_directories(dir);
  std::vector<std::filesystem::path> staged;
  try {
    for (const OutputFile& f : files) {
      staged.push_back(dir / ("." + f.name + ".hostsim-staged"));
      if (f.produce) {
        mission::write_file_atomically(staged.back(), f.produce);
      } else {
        mission::write_file_atomically(staged.back(), f.bytes);
      }
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& path : staged) std::filesystem::remove(path, ignored);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) std::filesystem::rename(staged[i], dir / files[i].name);
}

}  // namespace srpctl::hostsim
