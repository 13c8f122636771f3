// The files of a hostsim command's output directory (run, montecarlo, merge, hil), written together: each
// one staged whole (mission/atomic_file.hpp) before any is put in place, so that a failure while writing
// (disk full) leaves none of them.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace srpctl::hostsim {

/// (file name, bytes), in the order they are written.
using OutputFiles = std::vector<std::pair<std::string, std::string>>;

/// Writes the files into dir (created if missing): all staged whole under hidden names first
/// (mission::write_file_atomically), then renamed; a failure while staging leaves none of them.
void write_files_atomically(const std::filesystem::path& dir, const OutputFiles& files);

}  // namespace srpctl::hostsim
