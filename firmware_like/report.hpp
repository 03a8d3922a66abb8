#pragma once
// Human-readable timing reports for loops and stages (printed at the end of a run).

#include <cstdio>

#include "firmware_like/loop.hpp"
#include "firmware_like/timing_stats.hpp"

namespace ace {

// "p50 3.1 µs  p99 25.0 µs  p99.9 61.0 µs  max 120.0 µs" for a TimingStats in nanoseconds.
void print_timing(std::FILE* out, const char* label, const TimingStats& stats);
// Loop counters, period error, cycle time and every stage's execution time.
void print_loop_report(std::FILE* out, const Loop& loop);

}  // namespace ace
