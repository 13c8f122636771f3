// The HIL peer process (peer_process.hpp).
#include "peer_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>

namespace srpctl::hostsim::detail {

namespace {

// The path execvp would run: `name` itself if it has a '/', else the first executable PATH entry; empty
// when there is none.
std::string find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : std::string();
  const char* path = std::getenv("PATH");
  std::string dirs = path != nullptr ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const std::string dir = end > start ? dirs.substr(start, end - start) : ".";
    const std::string candidate = dir + "/" + name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    start = end + 1;
  }
  return {};
}

}  // namespace

PeerProcess::PeerProcess(const std::vector<std::string>& argv) {
  if (argv.empty()) throw std::runtime_error("no peer program");
  int in[2], out[2];  // in: host -> peer stdin, out: peer stdout -> host
  if (::pipe2(in, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  if (::pipe2(out, O_CLOEXEC) != 0) {
    ::close(in[0]);
    ::close(in[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  }
  // Our end of the peer's stdin does not block (bounded writes); the peer's end stays blocking.
  (void)::fcntl(in[1], F_SETFL, ::fcntl(in[1], F_GETFL) | O_NONBLOCK);
  // fork + exec rather than posix_spawn: the child asks to be killed when hostsim dies (PR_SET_PDEATHSIG),
  // so an emulator never outlives a hostsim that was itself killed. Between fork and exec the child makes
  // async-signal-safe calls only (the argv and the program's path are prepared before the fork).
  std::vector<std::string> args = argv;
  std::vector<char*> cargs;
  for (std::string& a : args) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  const std::string program = find_program(argv[0]);
  const pid_t parent = ::getpid();
  int rc = 0;
  pid_ = program.empty() ? -1 : ::fork();
  if (pid_ == 0) {
    if (::prctl(PR_SET_PDEATHSIG, SIGKILL) != 0 || ::getppid() != parent) ::_exit(127);  // parent already gone
    if (::dup2(in[0], 0) < 0 || ::dup2(out[1], 1) < 0) ::_exit(127);  // dup2 clears FD_CLOEXEC on the copy
    ::execv(program.c_str(), cargs.data());
    ::_exit(127);  // exec failed: the host sees the peer exit with 127
  }
  if (pid_ < 0) rc = program.empty() ? ENOENT : errno;
  ::close(in[0]);
  ::close(out[1]);
  to_peer_ = in[1];
  from_peer_ = out[0];
  if (rc != 0) {
    ::close(to_peer_);
    ::close(from_peer_);
    pid_ = -1;
    throw std::runtime_error("cannot start " + argv[0] + ": " + std::strerror(rc));
  }
}

PeerProcess::~PeerProcess() {
  if (to_peer_ >= 0) ::close(to_peer_);
  if (from_peer_ >= 0) ::close(from_peer_);
  if (pid_ > 0 && !reaped_) {
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
  }
}

bool PeerProcess::write(const std::uint8_t* data, std::size_t length, int timeout_ms) {
  int error = 0;
  const WriteResult r = write_all(to_peer_, data, length, timeout_ms, error);  // SIGPIPE ignored: EPIPE here
  write_timed_out_ = r == WriteResult::timeout;
  write_timeout_ms_ = timeout_ms;
  return r == WriteResult::ok;
}

long PeerProcess::read(std::uint8_t* buffer, std::size_t capacity, int timeout_ms) {
  int error = 0;
  return read_some(from_peer_, buffer, capacity, timeout_ms, error);
}

std::string PeerProcess::gone(int wait_ms) {
  const std::string how = exit_description(wait_ms);
  if (!how.empty()) return how;
  if (write_timed_out_)
    return "took no input for " + std::to_string(write_timeout_ms_) + " ms (its stdin pipe stayed full)";
  return "closed the link";
}

std::string PeerProcess::exit_description(int wait_ms) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(wait_ms);
  while (!reaped_) {
    const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
    if (r == pid_) {
      reaped_ = true;
      break;
    }
    if (std::chrono::steady_clock::now() >= deadline) return "";
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (WIFEXITED(status_)) return "exited with status " + std::to_string(WEXITSTATUS(status_));
  if (WIFSIGNALED(status_)) return "was killed by signal " + std::to_string(WTERMSIG(status_));
  return "ended";
}

}  // namespace srpctl::hostsim::detail
