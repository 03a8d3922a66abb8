#include "hal/xarm/tcp.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "firmware_like/fd_wait.hpp"

namespace ace::xarm::tcp {

namespace {
void set_nodelay(int fd) noexcept {
  const int one = 1;
  (void)::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
}

std::string where(const std::string& host, std::uint16_t port) {
  return "connect " + host + ":" + std::to_string(port);
}
}  // namespace

int connect_to(const std::string& host, std::uint16_t port, Nanos timeout, robot::RobotError& error,
               std::string& message) {
  using robot::RobotError;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  if (::inet_pton(AF_INET, host.c_str(), &addr.sin_addr) != 1) {
    error = RobotError::ConnectFailed;
    message = where(host, port) + ": not an IPv4 address";
    return -1;
  }
  int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = RobotError::ConnectFailed;
    message = where(host, port) + ": socket: " + std::strerror(errno);
    return -1;
  }
  int rc = ::connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr);
  int err = rc == 0 ? 0 : errno;
  if (err == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    const Nanos deadline = monotonic_now() + timeout;
    rc = poll_until(&p, 1, deadline);  // it retries after EINTR itself
    if (rc == 0) {
      ::close(fd);
      error = RobotError::ConnectTimeout;
      message = where(host, port) + ": no answer within " +
                std::to_string(timeout / kNanosPerMilli) + " ms";
      return -1;
    }
    socklen_t len = sizeof err;
    if (rc < 0 || ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) != 0) err = errno;
  }
  if (err != 0) {
    ::close(fd);
    error = err == ECONNREFUSED ? RobotError::ConnectRefused : RobotError::ConnectFailed;
    message = where(host, port) + ": " + std::strerror(err);
    return -1;
  }
  set_nodelay(fd);
  error = RobotError::None;
  return fd;
}

int listen_loopback(std::uint16_t port, std::uint16_t& bound, std::string& message) {
  int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    message = std::string("socket: ") + std::strerror(errno);
    return -1;
  }
  const int one = 1;
  (void)::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(fd, 8) != 0) {
    message = "listen on 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(errno);
    ::close(fd);
    return -1;
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  bound = ntohs(addr.sin_port);
  return fd;
}

int accept_client(int listen_fd) noexcept {
  const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
  if (fd >= 0) set_nodelay(fd);
  return fd;
}

Io receive(int fd, std::span<std::uint8_t> out, std::size_t& got) noexcept {
  got = 0;
  if (out.empty()) return Io::Ok;
  for (;;) {
    const ssize_t n = ::recv(fd, out.data(), out.size(), MSG_DONTWAIT);
    if (n > 0) {
      got = static_cast<std::size_t>(n);
      return Io::Ok;
    }
    if (n == 0) return Io::Closed;
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Io::WouldBlock;
    return errno == ECONNRESET ? Io::Closed : Io::Error;
  }
}

Io send_some(int fd, std::span<const std::uint8_t> bytes, std::size_t& sent) noexcept {
  sent = 0;
  while (sent < bytes.size()) {
    const ssize_t n =
        ::send(fd, bytes.data() + sent, bytes.size() - sent, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n > 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return Io::WouldBlock;
    return (n < 0 && (errno == EPIPE || errno == ECONNRESET)) ? Io::Closed : Io::Error;
  }
  return Io::Ok;
}

bool wait_readable(int fd, Nanos timeout) noexcept {
  pollfd p{fd, POLLIN, 0};
  return poll_until(&p, 1, monotonic_now() + timeout) > 0;  // it retries after EINTR itself
}

void close_fd(int& fd) noexcept {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace ace::xarm::tcp
