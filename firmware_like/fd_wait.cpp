#include "firmware_like/fd_wait.hpp"

#include <cerrno>

namespace ace {

timespec time_left(Nanos deadline, Nanos now) noexcept {
  const Nanos left = deadline > now ? deadline - now : 0;
  timespec t{};
  t.tv_sec = static_cast<time_t>(left / kNanosPerSecond);
  t.tv_nsec = static_cast<long>(left % kNanosPerSecond);
  return t;
}

int poll_until(pollfd* fds, nfds_t count, Nanos deadline) noexcept {
  for (;;) {
    const timespec left = time_left(deadline, monotonic_now());
    const int r = ::ppoll(fds, count, &left, nullptr);
    if (r >= 0 || errno != EINTR) return r;
  }
}

}  // namespace ace
