// Output files of the host tools appear whole or not at all: on any failure nothing is written or
// half-written. One file (write_file_atomically), or the files of one output directory together
// (write_files_atomically: gaingen design's four, hostsim's run, hil, montecarlo and merge outputs).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace srpctl::mission {

// Writes `bytes` to `path` atomically: into a new temporary file in the same directory (so that the rename
// does not cross file systems), fsync, rename over `path`, then fsync the directory so that the rename itself
// is durable. A reader sees either the old file or the complete new one. On failure throws std::system_error
// (naming the path and the failed step) and leaves no temporary file behind; `path` is then untouched.
// The new file gets mode 0666 minus the umask, like a file created by open(2).
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

/// Takes the bytes of a file in order, a chunk at a time.
using ByteSink = std::function<void(std::string_view)>;

// The same for bytes made while they are written (a file too large to hold whole): `produce` gives them to
// the sink in order. If it throws, the temporary file is removed and `path` is untouched.
void write_file_atomically(const std::filesystem::path& path, const std::function<void(const ByteSink&)>& produce);

// The first half of write_file_atomically, for files that appear together (write_files_atomically): the
// bytes in a new temporary file next to `path`, fsynced and closed; returns its name, for the caller to rename
// into place (then sync_directory_of) or remove. Throws as write_file_atomically, leaving no temporary.
std::filesystem::path write_temporary_next_to(const std::filesystem::path& path,
                                              const std::function<void(const ByteSink&)>& produce);

// fsyncs the directory holding `path`, making the renames into it durable. Not reported when it fails (some
// file systems refuse fsync on directories): the files are correct either way.
void sync_directory_of(const std::filesystem::path& path);

/// A file's name and its bytes, or what makes them while the file is staged (a CSV formatted a buffer at a
/// time, never held whole).
struct OutputFile {
  using Produce = std::function<void(const ByteSink&)>;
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
/// (all written, then each fsynced, their writebacks under way together), then renamed, and the
/// directory fsynced once; a failure while staging leaves none of them.
void write_files_atomically(const std::filesystem::path& dir, const OutputFiles& files);

}  // namespace srpctl::mission
