// The files of a hostsim command's output directory (run, montecarlo, merge, hil), written together: each
// one staged whole (mission/atomic_file.hpp) before any is put in place, so that a failure while writing
// (disk full) leaves none of them.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "srpctl/mission/atomic_file.hpp"

namespace srpctl::hostsim {

/// A file's name and its bytes, or what makes them while the file is staged (a CSV formatted a buffer at a
/// time, never held whole).
struct OutputFile {
  using Produce = std::function<void(const mission::ByteSink&)>;
  OutputFile(std::string file_name, std::string file_bytes)
      : name(std::move(file_name)), bytes(std::move(file_bytes)) {}
  OutputFile(std::string file_name, Produce make) : name(std::move(file_name)), produce(std::move(make)) {}
  std::string name;
  std::string bytes;  // unless produce is set
  Produce produce;
};

/// In the order they are written.
using OutputFiles = std::vector<OutputFile>;

/// Writes the files into dir (created if missing): all staged whole under hidden temporary names first
/// (mission::write_temporary_next_to: written, fsynced), then renamed, and the directory fsynced once; a
/// failure while staging leaves none of them.
void write_files_atomically(const std::filesystem::path& dir, const OutputFiles& files);

}  // namespace srpctl::hostsim
