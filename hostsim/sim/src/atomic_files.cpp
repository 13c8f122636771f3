// The output directory of a hostsim command (atomic_files.hpp).
#include "srpctl/hostsim/atomic_files.hpp"

#include <system_error>

#include "srpctl/mission/atomic_file.hpp"

namespace srpctl::hostsim {

void write_files_atomically(const std::filesystem::path& dir, const OutputFiles& files) {
  std::filesystem::create_directories(dir);
  // Each file staged as its own temporary (written, fsynced), renamed only when all are; one directory fsync
  // for all the renames.
  std::vector<std::filesystem::path> staged;
  try {
    for (const OutputFile& f : files) {
      const OutputFile::Produce bytes = [&f](const mission::ByteSink& sink) { sink(f.bytes); };
      staged.push_back(mission::write_temporary_next_to(dir / f.name, f.produce ? f.produce : bytes));
    }
  } catch (...) {
    std::error_code ignored;
    for (const auto& path : staged) std::filesystem::remove(path, ignored);
    throw;
  }
  for (std::size_t i = 0; i < files.size(); ++i) std::filesystem::rename(staged[i], dir / files[i].name);
  if (!files.empty()) mission::sync_directory_of(dir / files.front().name);
}

}  // namespace srpctl::hostsim
