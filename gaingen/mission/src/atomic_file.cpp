// write(2)-level implementation: std::ofstream can neither fsync nor create a file exclusively.
#include "srpctl/mission/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <random>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace srpctl::mission {
namespace {

[[noreturn]] void throw_errno(int error, const std::string& what) {
  throw std::system_error(error, std::generic_category(), what);
}

// Closes and removes the temporary file unless released (after the rename succeeded).
class TemporaryFile {
 public:
  TemporaryFile(int fd, std::filesystem::path path) : fd_(fd), path_(std::move(path)) {}
  TemporaryFile(TemporaryFile&& other) noexcept
      : fd_(other.fd_), path_(std::move(other.path_)), released_(other.released_) {
    other.fd_ = -1;
    other.released_ = true;
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  TemporaryFile& operator=(TemporaryFile&&) = delete;
  ~TemporaryFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!released_) ::unlink(path_.c_str());
  }
  int fd() const { return fd_; }
  const std::filesystem::path& path() const { return path_; }
  // close(2) can report a deferred write error (NFS), so it is checked, once.
  int close() {
    const int result = ::close(fd_);
    fd_ = -1;
    return result;
  }
  void release() { released_ = true; }

 private:
  int fd_;
  std::filesystem::path path_;
  bool released_ = false;
};

TemporaryFile create_temporary_next_to(const std::filesystem::path& path) {
  std::random_device entropy;
  std::mt19937_64 generator((static_cast<std::uint64_t>(entropy()) << 32) ^ entropy() ^
                            static_cast<std::uint64_t>(::getpid()));
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  for (int attempt = 0; attempt < 100; ++attempt) {
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, ".tmp.%016llx", static_cast<unsigned long long>(generator()));
    const std::filesystem::path candidate = directory / ("." + path.filename().string() + suffix);
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) return TemporaryFile(fd, candidate);
    if (errno != EEXIST)
      throw_errno(errno, "cannot create a temporary file for " + path.string() + " in " + directory.string());
  }
  throw_errno(EEXIST, "cannot create a temporary file for " + path.string() + ": 100 names taken");
}

// A temporary next to `path` with the produced bytes written, neither synced nor closed.
TemporaryFile stage_next_to(const std::filesystem::path& path, const std::function<void(const ByteSink&)>& produce) {
  if (path.empty() || !path.has_filename())
    throw_errno(EINVAL, "cannot write \"" + path.string() + "\": not a file name");
  TemporaryFile temporary = create_temporary_next_to(path);
  produce([&temporary](std::string_view bytes) {
    const char* data = bytes.data();
    std::size_t remaining = bytes.size();
    while (remaining > 0) {
      const ssize_t written = ::write(temporary.fd(), data, remaining);
      if (written < 0) {
        if (errno == EINTR) continue;
        throw_errno(errno, "cannot write " + temporary.path().string());
      }
      data += written;
      remaining -= static_cast<std::size_t>(written);
    }
  });
  return temporary;
}

// Its bytes on the disk (fsync), closed; removed on failure.
void make_durable(TemporaryFile& temporary) {
  if (::fsync(temporary.fd()) != 0) throw_errno(errno, "cannot fsync " + temporary.path().string());
  if (temporary.close() != 0) throw_errno(errno, "cannot close " + temporary.path().string());
}

}  // namespace

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  write_file_atomically(path, [bytes](const ByteSink& sink) { sink(bytes); });
}

std::filesystem::path write_temporary_next_to(const std::filesystem::path& path,
                                              const std::function<void(const ByteSink&)>& produce) {
  TemporaryFile temporary = stage_next_to(path, produce);
  make_durable(temporary);
  temporary.release();
  return temporary.path();
}

void sync_directory_of(const std::filesystem::path& path) {
  const std::filesystem::path directory = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  const int directory_fd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directory_fd >= 0) {
    ::fsync(directory_fd);
    ::close(directory_fd);
  }
}

void write_file_atomically(const std::filesystem::path& path, const std::function<void(const ByteSink&)>& produce) {
  const std::filesystem::path temporary = write_temporary_next_to(path, produce);
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(temporary.c_str());
    throw_errno(error, "cannot rename " + temporary.string() + " to " + path.string());
  }
  // Make the rename durable. The complete file is already in place, so a failure here is not reported.
  sync_directory_of(path);
}

void write_files_atomically(const std::filesystem::path& dir, const OutputFiles& files) {
  std::filesystem::create_directories(dir);
  // Each file staged as its own temporary, renamed only when all are on the disk; one directory fsync for
  // all the renames. Any failure before the renames removes every temporary (~TemporaryFile).
  std::vector<TemporaryFile> staged;
  staged.reserve(files.size());
  for (const OutputFile& f : files) {
    const OutputFile::Produce bytes = [&f](const ByteSink& sink) { sink(f.bytes); };
    staged.push_back(stage_next_to(dir / f.name, f.produce ? f.produce : bytes));
  }
#if defined(__linux__)
  // Start every file's writeback before waiting for the first: the fsyncs then wait on writes already under
  // way together, not one after another. Only a hint: fsync below is what makes the data durable.
  for (const TemporaryFile& t : staged) ::sync_file_range(t.fd(), 0, 0, SYNC_FILE_RANGE_WRITE);
#endif
  for (TemporaryFile& t : staged) make_durable(t);
  for (TemporaryFile& t : staged) t.release();
  for (std::size_t i = 0; i < files.size(); ++i) std::filesystem::rename(staged[i].path(), dir / files[i].name);
  if (!files.empty()) sync_directory_of(dir / files.front().name);
}

}  // namespace srpctl::mission
