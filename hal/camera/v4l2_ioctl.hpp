#pragma once
// ioctl on a V4L2 device, retried when a signal interrupts it (the drivers return EINTR from
// blocking calls such as VIDIOC_DQBUF).

#include <sys/ioctl.h>

#include <cerrno>

namespace ace::camera {

inline int xioctl(int fd, unsigned long request, void* arg) noexcept {
  int r;
  do {
    r = ::ioctl(fd, request, arg);
  } while (r < 0 && errno == EINTR);
  return r;
}

}  // namespace ace::camera
