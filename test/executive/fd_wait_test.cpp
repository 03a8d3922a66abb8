// Waiting on a descriptor to the nanosecond: a sub-millisecond budget stays sub-millisecond
// (poll()'s whole milliseconds made a 300 us servo reply budget a 1 ms wait).

#include <unistd.h>

#include "firmware_like/fd_wait.hpp"

#include <CppUTest/TestHarness.h>

using ace::Nanos;

TEST_GROUP(FdWait){};

TEST(FdWait, TheTimeLeftKeepsItsNanoseconds) {
  const Nanos now = 5'000'000'123;
  const timespec a = ace::time_left(now + 300'000, now);  // 300 us, not 1 ms
  LONGS_EQUAL(0, a.tv_sec);
  LONGS_EQUAL(300'000, a.tv_nsec);
  const timespec b = ace::time_left(now + 2'500'000'001, now);
  LONGS_EQUAL(2, b.tv_sec);
  LONGS_EQUAL(500'000'001, b.tv_nsec);
  const timespec past = ace::time_left(now - 1, now);  // passed: poll once, do not wait
  LONGS_EQUAL(0, past.tv_sec);
  LONGS_EQUAL(0, past.tv_nsec);
}

TEST(FdWait, ReportsReadyDataAndAPassedDeadline) {
  int fds[2];
  LONGS_EQUAL(0, ::pipe(fds));
  pollfd p{fds[0], POLLIN, 0};
  LONGS_EQUAL(0, ace::poll_until(&p, 1, ace::monotonic_now() + 200'000));  // nothing yet
  const char byte = 'x';
  LONGS_EQUAL(1, ::write(fds[1], &byte, 1));
  p.revents = 0;
  LONGS_EQUAL(1, ace::poll_until(&p, 1, ace::monotonic_now() - 1));  // ready even past it
  CHECK(p.revents & POLLIN);
  ::close(fds[0]);
  ::close(fds[1]);
}
