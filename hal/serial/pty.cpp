#include "hal/serial/pty.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace ace::serial {
namespace {

Status sys_error(const char* what) {
  return Status::error(std::string(what) + ": " + std::strerror(errno));
}

void make_raw(int fd) {
  termios t{};
  if (tcgetattr(fd, &t) != 0) return;
  cfmakeraw(&t);
  t.c_cflag |= CLOCAL | CREAD;
  tcsetattr(fd, TCSANOW, &t);
}

}  // namespace

PtyMaster::~PtyMaster() {
  close();
}

Status PtyMaster::open() {
  close();
  const int m = posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (m < 0) return sys_error("posix_openpt");
  if (grantpt(m) != 0 || unlockpt(m) != 0) {
    Status s = sys_error("grantpt/unlockpt");
    ::close(m);
    return s;
  }
  char name[128];
  if (ptsname_r(m, name, sizeof name) != 0) {
    Status s = sys_error("ptsname_r");
    ::close(m);
    return s;
  }
  const int s = ::open(name, O_RDWR | O_NOCTTY | O_CLOEXEC | O_NONBLOCK);
  if (s < 0) {
    Status st = sys_error("open pty slave");
    ::close(m);
    return st;
  }
  make_raw(m);
  make_raw(s);
  master_ = m;
  own_slave_ = s;
  slave_path_ = name;
  return Status::ok();
}

void PtyMaster::close() {
  if (own_slave_ >= 0) ::close(own_slave_);
  if (master_ >= 0) ::close(master_);
  own_slave_ = -1;
  master_ = -1;
}

}  // namespace ace::serial
