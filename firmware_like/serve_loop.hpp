#pragma once
// The loop of the `ace emu …` device emulators: calls `tick(dt)` at a fixed rate on absolute
// deadlines until SIGINT or SIGTERM, then returns how many ticks ran.

#include <cstdint>

#include "firmware_like/clock.hpp"
#include "firmware_like/stop_signal.hpp"

namespace ace {

template <class Tick>
std::uint64_t serve_until_stopped(double rate_hz, Tick&& tick) {
  install_stop_signal_handlers();
  MonotonicClock clock;
  const auto period = static_cast<Nanos>(1e9 / rate_hz);
  const double dt = 1.0 / rate_hz;
  Nanos deadline = clock.now();
  std::uint64_t ticks = 0;
  while (!stop_requested()) {
    tick(dt);
    ++ticks;
    deadline += period;
    const Nanos now = clock.now();
    if (deadline < now) deadline = now;  // an emulator may fall behind; it never bursts
    clock.sleep_until(deadline);
  }
  return ticks;
}

}  // namespace ace
