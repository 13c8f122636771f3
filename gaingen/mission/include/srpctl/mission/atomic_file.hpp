// Output files of the host tools appear whole or not at all (design.md 2.4: "on any failure nothing is
// written or half-written").
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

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

// The first half of write_file_atomically, for files that appear together (hostsim's output directories): the
// bytes in a new temporary file next to `path`, fsynced and closed; returns its name, for the caller to rename
// into place (then sync_directory_of) or remove. Throws as write_file_atomically, leaving no temporary.
std::filesystem::path write_temporary_next_to(const std::filesystem::path& path,
                                              const std::function<void(const ByteSink&)>& produce);

// fsyncs the directory holding `path`, making the renames into it durable. Not reported when it fails (some
// file systems refuse fsync on directories): the files are correct either way.
void sync_directory_of(const std::filesystem::path& path);

}  // namespace srpctl::mission
