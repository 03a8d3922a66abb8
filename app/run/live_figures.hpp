#pragma once
// The loop rates and latencies the operator console plots: sampled by the thread that prints
// the status line (it owns the loops' snapshot readers) and handed to the console's thread.

#include <array>
#include <cstdint>

#include "app/run/latency.hpp"
#include "firmware_like/clock.hpp"

namespace ace::app {

struct LiveLoopFigures {
  bool present = false;
  double rate_hz = 0.0;  // cycles per second between the last two snapshots
  Nanos period_error_p99 = 0;
  Nanos max_cycle = 0;
  std::uint64_t overruns = 0;
  std::uint64_t missed = 0;
};

struct LiveLatencyFigure {
  bool seen = false;  // recorded at least once since the start
  Nanos newest = 0;
  Nanos peak = 0;  // largest since the previous sample
};

struct LiveFigures {
  LiveLoopFigures control;
  std::array<LiveLoopFigures, 2> vision;  // each exoskeleton arm's camera loop, if it has one
  std::array<LiveLatencyFigure, static_cast<std::size_t>(Latency::Count)> latency{};
};

}  // namespace ace::app
