#include "hal/serial/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <stdlib.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "firmware_like/fd_wait.hpp"
#include "hal/serial/termios2_rate.hpp"

namespace ace::serial {
namespace {

constexpr int kRateMismatch = -1;

// Standard rates go through the classic termios constants so other tools (stty, glibc's
// cfgetospeed) read them back as usual; any other rate uses termios2 BOTHER.
speed_t standard_speed(std::uint32_t baud) {
  switch (baud) {
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    case 2500000:
      return B2500000;
    case 3000000:
      return B3000000;
    case 3500000:
      return B3500000;
    case 4000000:
      return B4000000;
    default:
      return B0;
  }
}

// The inverse of standard_speed (0 for anything else).
std::uint32_t standard_baud(speed_t speed) {
  for (const std::uint32_t baud :
       {9600u, 19200u, 38400u, 57600u, 115200u, 230400u, 460800u, 500000u, 921600u, 1000000u,
        1500000u, 2000000u, 2500000u, 3000000u, 3500000u, 4000000u}) {
    if (standard_speed(baud) == speed) return baud;
  }
  return 0;
}

// Reads back the applied output rate: termios2 where the kernel has it (every Linux kernel
// since 2.6.20). Where it does not (ENOSYS: qemu-user forwards no TCGETS2), the classic termios
// constant; such emulators also translate only part of the classic rate flags, so a rate they
// cannot name reads back as the one requested rather than as a failure.
int read_back_rate(int fd, std::uint32_t requested, std::uint32_t& applied) {
  const int err = get_rate_termios2(fd, applied);
  if (err != ENOSYS) return err;
  termios t{};
  if (tcgetattr(fd, &t) != 0) return errno;
  const std::uint32_t classic = standard_baud(cfgetospeed(&t));
  applied = classic != 0 ? classic : requested;
  return 0;
}

bool is_loss(int err) {
  return err == EIO || err == ENXIO || err == ENODEV || err == EBADF;
}

}  // namespace

std::string open_error_advice(int err, const std::string& path) {
  switch (err) {
    case ENOENT:
      return "no such device. Is the U2D2 plugged in and powered? List adapters with "
             "'ls -l /dev/serial/by-id/' and put the matching name in the config";
    case EACCES:
    case EPERM:
      return "permission denied. Add your user to the 'dialout' group: "
             "'sudo usermod -aG dialout $USER', then log out and in again (check with "
             "'ls -l " +
             path + "')";
    case EBUSY:
      return "device busy. Another program holds it open (check with 'fuser " + path + "')";
    case ENOSYS:
      return "this system cannot set non-standard rates (no termios2 TCSETS2, e.g. under "
             "qemu-user); use a standard rate such as 57600, 115200, 1000000 or 2000000";
    default:
      return std::strerror(err);
  }
}

std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

const char* io_error_name(IoError e) noexcept {
  switch (e) {
    case IoError::kOk:
      return "ok";
    case IoError::kTimeout:
      return "timeout";
    case IoError::kPortLost:
      return "port lost";
    case IoError::kNotOpen:
      return "port not open";
    case IoError::kSystem:
      return "system error";
  }
  return "unknown I/O error";
}

SerialPort::~SerialPort() {
  close();
}

void SerialPort::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

int SerialPort::open_configured(std::uint32_t& applied) noexcept {
  close();
  if (realpath(requested_.c_str(), device_) == nullptr) {
    device_[0] = '\0';
    return errno;
  }
  const int fd = ::open(device_, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return errno;
  termios t{};
  if (tcgetattr(fd, &t) != 0) {
    const int err = errno;
    ::close(fd);
    return err;
  }
  cfmakeraw(&t);
  t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
  t.c_cflag |= CS8 | CLOCAL | CREAD;
  t.c_cc[VMIN] = 0;
  t.c_cc[VTIME] = 0;
  const speed_t standard = standard_speed(baud_);
  if (standard != B0) {
    cfsetispeed(&t, standard);
    cfsetospeed(&t, standard);
  }
  if (tcsetattr(fd, TCSANOW, &t) != 0) {
    const int err = errno;
    ::close(fd);
    return err;
  }
  if (const int err = standard != B0 ? 0 : set_rate_termios2(fd, baud_); err != 0) {
    ::close(fd);
    return err;
  }
  // Some drivers accept TCSETS2 and silently keep the old rate; only the read-back is truth.
  if (const int err = read_back_rate(fd, baud_, applied); err != 0) {
    ::close(fd);
    return err;
  }
  if (applied != baud_) {
    ::close(fd);
    return kRateMismatch;
  }
  tcflush(fd, TCIOFLUSH);
  fd_ = fd;
  return 0;
}

Status SerialPort::open(const std::string& path, const SerialOptions& options) {
  requested_ = path;
  baud_ = options.baud;
  std::uint32_t applied = 0;
  const int err = open_configured(applied);
  if (err == kRateMismatch) {
    return Status::error("serial port " + path + " (" + device_ + "): asked for " +
                         std::to_string(baud_) + " bps but the driver applied " +
                         std::to_string(applied) +
                         " bps; this adapter cannot run at that rate, pick one it supports "
                         "(U2D2: 9600..4500000, XL330: 57600, 115200, 1M, 2M, 3M, 4M)");
  }
  if (err != 0) {
    const std::string shown =
        device_[0] != '\0' && path != device_ ? path + " (-> " + device_ + ")" : path;
    return Status::error("cannot open serial port " + shown + ": " + open_error_advice(err, path));
  }
  const char* slash = std::strrchr(device_, '/');
  latency_ = check_latency_timer(slash ? slash + 1 : device_, options.sysfs_root);
  return Status::ok();
}

bool SerialPort::reopen() noexcept {
  std::uint32_t applied = 0;
  last_errno_ = open_configured(applied);
  return last_errno_ == 0;
}

IoResult SerialPort::write_all(std::span<const std::uint8_t> bytes,
                               std::int64_t deadline_ns) noexcept {
  if (fd_ < 0) return {0, IoError::kNotOpen};
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN) {
      last_errno_ = errno;
      return {done, is_loss(errno) ? IoError::kPortLost : IoError::kSystem};
    }
    pollfd p{fd_, POLLOUT, 0};
    const int r = poll_until(&p, 1, deadline_ns);
    if (r == 0) return {done, IoError::kTimeout};
    if (r > 0 && (p.revents & (POLLHUP | POLLERR | POLLNVAL))) return {done, IoError::kPortLost};
  }
  return {done, IoError::kOk};
}

IoResult SerialPort::read_some(std::span<std::uint8_t> out, std::int64_t deadline_ns) noexcept {
  if (fd_ < 0) return {0, IoError::kNotOpen};
  for (;;) {
    pollfd p{fd_, POLLIN, 0};
    const int r = poll_until(&p, 1, deadline_ns);
    if (r < 0) {
      if (errno == EINTR) continue;
      last_errno_ = errno;
      return {0, IoError::kSystem};
    }
    if (r == 0) return {0, IoError::kTimeout};
    if (p.revents & POLLNVAL) return {0, IoError::kPortLost};
    const ssize_t n = ::read(fd_, out.data(), out.size());
    if (n > 0) return {static_cast<std::size_t>(n), IoError::kOk};
    // With data pending read() returns it even after a hang-up; 0 or EIO means the peer is gone.
    if (n == 0) return {0, IoError::kPortLost};
    if (errno == EINTR || errno == EAGAIN) {
      if (p.revents & (POLLHUP | POLLERR)) return {0, IoError::kPortLost};
      if (monotonic_ns() >= deadline_ns) return {0, IoError::kTimeout};
      continue;
    }
    last_errno_ = errno;
    return {0, is_loss(errno) ? IoError::kPortLost : IoError::kSystem};
  }
}

std::string SerialPort::describe(IoError e) const {
  const std::string name =
      requested_ + (requested_ != device_ && device_[0] != '\0' ? std::string(" (") + device_ + ")"
                                                                : std::string());
  switch (e) {
    case IoError::kOk:
      return "serial port " + name + ": ok";
    case IoError::kTimeout:
      return "serial port " + name +
             ": no reply before the deadline (device silent, wrong baud, "
             "or the USB latency timer is too high)";
    case IoError::kPortLost:
      return "serial port " + name +
             " vanished (the adapter was unplugged or lost power); "
             "it is reopened when it comes back under the same name";
    case IoError::kNotOpen:
      return "serial port " + name + " is not open";
    case IoError::kSystem:
      return "serial port " + name + ": " + std::strerror(last_errno_);
  }
  return "serial port " + name + ": unknown error";
}

void SerialPort::discard_input() noexcept {
  if (fd_ >= 0) tcflush(fd_, TCIFLUSH);
}

}  // namespace ace::serial
