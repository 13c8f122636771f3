// The host's end of the HIL byte channel: the address parser, the serial line and the TCP connection
// (peer_link.hpp; the child process is peer_process.cpp).
#include "peer_link.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "peer_process.hpp"

namespace srpctl::hostsim {

namespace {

// The rates a UART is set to (termios has a constant for each; "the baud rates a UART uses").
struct Rate {
  long baud;
  speed_t speed;
};
constexpr Rate kRates[] = {{1200, B1200},       {2400, B2400},       {4800, B4800},       {9600, B9600},
                           {19200, B19200},     {38400, B38400},     {57600, B57600},     {115200, B115200},
                           {230400, B230400},   {460800, B460800},   {500000, B500000},   {576000, B576000},
                           {921600, B921600},   {1000000, B1000000}, {1500000, B1500000}, {2000000, B2000000},
                           {3000000, B3000000}, {4000000, B4000000}};

std::string rate_list() {
  std::string out;
  for (const Rate& r : kRates) out += (out.empty() ? "" : ", ") + std::to_string(r.baud);
  return out;
}

long parse_number(const std::string& text, const std::string& what, const std::string& address) {
  std::size_t used = 0;
  long v = 0;
  try {
    v = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || v <= 0)
    throw std::invalid_argument("--peer \"" + address + "\": " + what + " \"" + text + "\" is no positive integer");
  return v;
}

}  // namespace

PeerAddress parse_peer_address(const std::string& text) {
  PeerAddress a;
  a.text = text;
  const std::size_t colon = text.find(':');
  const std::string scheme = colon == std::string::npos ? "" : text.substr(0, colon);
  const std::string rest = colon == std::string::npos ? "" : text.substr(colon + 1);
  if (scheme == "exec") {
    a.kind = PeerAddress::Kind::exec;
    std::size_t start = 0;
    while ((start = rest.find_first_not_of(" \t", start)) != std::string::npos) {
      const std::size_t end = rest.find_first_of(" \t", start);
      a.argv.push_back(rest.substr(start, end == std::string::npos ? std::string::npos : end - start));
      start = end;
    }
    if (a.argv.empty()) throw std::invalid_argument("--peer \"" + text + "\": expected exec:PROGRAM [ARGS]");
    return a;
  }
  if (scheme == "serial") {
    a.kind = PeerAddress::Kind::serial;
    const std::size_t comma = rest.rfind(',');
    a.device = rest.substr(0, comma);
    if (comma != std::string::npos) a.baud = parse_number(rest.substr(comma + 1), "baud rate", text);
    if (a.device.empty()) throw std::invalid_argument("--peer \"" + text + "\": expected serial:DEVICE[,BAUD]");
    bool known = false;
    for (const Rate& r : kRates) known = known || r.baud == a.baud;
    if (!known)
      throw std::invalid_argument("--peer \"" + text + "\": baud rate " + std::to_string(a.baud) +
                                  " is none a UART is set to; expected one of " + rate_list());
    return a;
  }
  if (scheme == "tcp") {
    a.kind = PeerAddress::Kind::tcp;
    const std::size_t last = rest.rfind(':');
    if (last == std::string::npos || last == 0)
      throw std::invalid_argument("--peer \"" + text + "\": expected tcp:HOST:PORT");
    a.host = rest.substr(0, last);
    if (a.host.size() > 2 && a.host.front() == '[' && a.host.back() == ']')
      a.host = a.host.substr(1, a.host.size() - 2);
    const long port = parse_number(rest.substr(last + 1), "port", text);
    if (port > 65535) throw std::invalid_argument("--peer \"" + text + "\": port " + std::to_string(port) + " > 65535");
    a.port = static_cast<int>(port);
    return a;
  }
  throw std::invalid_argument("--peer \"" + text +
                              "\": expected exec:PROGRAM [ARGS], serial:DEVICE[,BAUD] or tcp:HOST:PORT");
}

namespace detail {

WriteResult write_all(int fd, const std::uint8_t* data, std::size_t length, int timeout_ms, int& error) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (length > 0) {
    const ssize_t n = ::write(fd, data, length);
    if (n > 0) {
      data += n;
      length -= static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK)) {
      error = n == 0 ? 0 : errno;
      return WriteResult::closed;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    if (left <= 0) return WriteResult::timeout;
    pollfd p{fd, POLLOUT, 0};
    if (::poll(&p, 1, static_cast<int>(left)) < 0 && errno != EINTR) {
      error = errno;
      return WriteResult::closed;
    }
    if ((p.revents & (POLLERR | POLLHUP | POLLNVAL)) != 0 && (p.revents & POLLOUT) == 0) {
      error = EPIPE;
      return WriteResult::closed;
    }
  }
  return WriteResult::ok;
}

long read_some(int fd, std::uint8_t* buffer, std::size_t capacity, int timeout_ms, int& error) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now()).count();
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, left > 0 ? static_cast<int>(left) : 0);
    if (r < 0 && errno == EINTR) continue;
    if (r < 0) {
      error = errno;
      return -1;
    }
    if (r == 0) return 0;
    const ssize_t n = ::read(fd, buffer, capacity);
    if (n < 0 && (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK)) {
      if ((p.revents & (POLLHUP | POLLERR)) != 0) {  // no data and hung up: a pty whose other side closed
        error = EIO;
        return -1;
      }
      continue;
    }
    if (n <= 0) {
      error = n == 0 ? 0 : errno;
      return -1;
    }
    return static_cast<long>(n);
  }
}

namespace {

// A file descriptor channel (serial line, socket): bounded writes and reads, and how it ended in words.
class FdLink : public PeerLink {
 public:
  ~FdLink() override {
    if (fd_ >= 0) ::close(fd_);
  }
  bool write(const std::uint8_t* data, std::size_t length, int timeout_ms) override {
    int error = 0;
    const WriteResult r = write_all(fd_, data, length, timeout_ms, error);
    if (r == WriteResult::timeout)
      how_ = "took no bytes for " + std::to_string(timeout_ms) + " ms (" + stalled_ + ")";
    else if (r == WriteResult::closed)
      how_ = ended(error);
    return r == WriteResult::ok;
  }
  long read(std::uint8_t* buffer, std::size_t capacity, int timeout_ms) override {
    int error = 0;
    const long n = read_some(fd_, buffer, capacity, timeout_ms, error);
    if (n < 0) how_ = ended(error);
    return n;
  }
  std::string gone(int) override { return how_.empty() ? "closed the link" : how_; }

 protected:
  virtual std::string ended(int error) const = 0;
  int fd_ = -1;
  std::string how_;
  std::string stalled_;
};

class SerialLink final : public FdLink {
 public:
  explicit SerialLink(const PeerAddress& a) : device_(a.device) {
    stalled_ = "the line stalled: nothing reads the other end, or a flow control that srpctl does not use holds it";
    // O_NONBLOCK: open does not wait for a modem's carrier; the reads and writes are bounded by poll anyway.
    fd_ = ::open(a.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0) {
      const int e = errno;
      if (e == ENOENT || e == ENODEV || e == ENXIO)
        fail("no such device (" + std::string(std::strerror(e)) +
             "): is the adapter plugged in, the board powered? (ls /dev/ttyUSB* /dev/ttyACM*)");
      if (e == EBUSY) fail("the port is busy: another program has it open exclusively");
      if (e == EACCES) fail("permission denied: add yourself to the group that owns it (dialout on Debian)");
      fail(std::strerror(e));
    }
    // Exclusively: flock for other srpctl (and other cooperating) programs, TIOCEXCL against further opens.
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
      fail(errno == EWOULDBLOCK ? "the port is busy: another program holds it (flock)" : std::strerror(errno));
    termios t{};
    if (::tcgetattr(fd_, &t) != 0)
      fail(errno == ENOTTY ? "not a terminal device (serial:DEVICE needs a serial port or a pseudo-terminal)"
                           : std::strerror(errno));
    (void)::ioctl(fd_, TIOCEXCL);
    // Raw 8N1, no flow control (neither RTS/CTS nor XON/XOFF: 0x11 and 0x13 are payload bytes), receiver on,
    // modem lines ignored; reads return what is there (VMIN = VTIME = 0, poll does the waiting).
    ::cfmakeraw(&t);
    t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | CSTOPB | CRTSCTS);
    t.c_cflag |= CS8 | CLOCAL | CREAD;
    t.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY);
    t.c_cc[VMIN] = 0;
    t.c_cc[VTIME] = 0;
    speed_t speed = B115200;
    for (const Rate& r : kRates)
      if (r.baud == a.baud) speed = r.speed;
    if (::cfsetispeed(&t, speed) != 0 || ::cfsetospeed(&t, speed) != 0 || ::tcsetattr(fd_, TCSANOW, &t) != 0)
      fail("cannot set " + std::to_string(a.baud) + " baud, raw 8N1: " + std::strerror(errno));
    (void)::tcflush(fd_, TCIOFLUSH);  // bytes of an earlier session are not this one's
  }
  ~SerialLink() override {
    if (fd_ >= 0) (void)::ioctl(fd_, TIOCNXCL);  // the next session (montecarlo's next run) may open it again
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    throw HilLinkError("serial:" + device_ + ": " + what);
  }
  std::string ended(int error) const override {
    return "hung up (" + (error == 0 ? std::string("end of file") : std::string(std::strerror(error))) +
           "): the other end closed the line or the adapter was unplugged";
  }
  std::string device_;
};

class TcpLink final : public FdLink {
 public:
  TcpLink(const PeerAddress& a, int connect_timeout_ms) : where_(a.host + ":" + std::to_string(a.port)) {
    stalled_ = "the peer reads nothing";
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    const int g = ::getaddrinfo(a.host.c_str(), std::to_string(a.port).c_str(), &hints, &found);
    if (g != 0) throw HilLinkError("tcp:" + where_ + ": unknown host: " + ::gai_strerror(g));
    std::string why = "no address";
    for (addrinfo* ai = found; ai != nullptr && fd_ < 0; ai = ai->ai_next) {
      const int fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
      if (fd < 0) continue;
      int e = ::connect(fd, ai->ai_addr, ai->ai_addrlen) == 0 ? 0 : errno;
      if (e == EINPROGRESS) {
        pollfd p{fd, POLLOUT, 0};
        int r = 0;
        while ((r = ::poll(&p, 1, connect_timeout_ms)) < 0 && errno == EINTR) {
        }
        socklen_t len = sizeof e;
        if (r == 0)
          e = ETIMEDOUT;
        else if (::getsockopt(fd, SOL_SOCKET, SO_ERROR, &e, &len) != 0)
          e = errno;
      }
      if (e == 0) {
        fd_ = fd;
        break;
      }
      why = e == ETIMEDOUT ? "no answer within " + std::to_string(connect_timeout_ms) + " ms" : std::strerror(e);
      ::close(fd);
    }
    ::freeaddrinfo(found);
    if (fd_ < 0) throw HilLinkError("tcp:" + where_ + ": cannot connect: " + why);
    const int one = 1;  // a frame goes out when written, not when Nagle's algorithm has collected more
    (void)::setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }

 private:
  std::string ended(int error) const override {
    return error == 0 ? std::string("closed the connection")
                      : "lost the connection (" + std::string(std::strerror(error)) + ")";
  }
  std::string where_;
};

}  // namespace

std::unique_ptr<PeerLink> open_peer_link(const HilOptions& o) {
  switch (o.peer.kind) {
    case PeerAddress::Kind::serial:
      return std::make_unique<SerialLink>(o.peer);
    case PeerAddress::Kind::tcp:
      return std::make_unique<TcpLink>(o.peer, o.hello_timeout_ms);
    case PeerAddress::Kind::exec:
      break;
  }
  try {
    return std::make_unique<PeerProcess>(o.peer_command);
  } catch (const std::runtime_error& e) {
    if (dynamic_cast<const HilLinkError*>(&e) != nullptr) throw;
    throw HilLinkError(e.what());
  }
}

}  // namespace detail
}  // namespace srpctl::hostsim
