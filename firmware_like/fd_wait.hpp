#pragma once
// Waiting for file descriptors until an absolute CLOCK_MONOTONIC deadline, to the nanosecond.
// poll() takes whole milliseconds: rounding up turned a 300 us servo-bus reply budget into a
// 1 ms wait, longer than a 1 kHz period, so one late reply cost the control loop a whole cycle.
// ppoll() takes a timespec; with the loop threads' 1 ns timer slack the wake-up is on time.

#include <poll.h>
#include <time.h>

#include "firmware_like/clock.hpp"

namespace ace {

// The time from `now` to `deadline`, never negative (a passed deadline polls once, no wait).
timespec time_left(Nanos deadline, Nanos now) noexcept;

// ppoll() on `fds` until `deadline` (monotonic_now() clock); retries after EINTR with the
// time then left. Returns what ppoll returns: > 0 ready, 0 deadline passed, < 0 error (errno).
int poll_until(pollfd* fds, nfds_t count, Nanos deadline) noexcept;

}  // namespace ace
