#pragma once
// Shared fixed-rate loop of the backend benchmarks: wakes at absolute deadlines, runs one
// backend cycle (measured in thread CPU time), then lets the far end (mock or sim) answer
// outside the measurement. Reports cpu_us_per_cycle (median), its p99, rate_hz and
// jitter_p99_us (|actual period - nominal|). ACE_BENCH_QUICK=1 runs 0.5 s instead of 3 s.

#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "firmware_like/clock.hpp"
#include "test/bench/bench_json.hpp"

namespace ace::bench {

inline bool quick() {
  const char* q = std::getenv("ACE_BENCH_QUICK");
  return q != nullptr && *q != '\0' && *q != '0';
}

inline Nanos thread_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<Nanos>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
}

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

// cycle(k) runs the backend's send + poll and returns false on an error (which ends the run);
// far_end(dt) steps the mock or sim. Returns false when a cycle failed.
template <class Cycle, class FarEnd>
bool run_backend_loop(const std::string& bench, double rate_hz, Cycle&& cycle, FarEnd&& far_end) {
  const double seconds = quick() ? 0.5 : 3.0;
  const Nanos period = static_cast<Nanos>(1e9 / rate_hz);
  const int cycles = static_cast<int>(seconds * rate_hz);
  std::vector<double> jitter_us;
  std::vector<double> cpu_us;
  jitter_us.reserve(static_cast<std::size_t>(cycles));
  cpu_us.reserve(static_cast<std::size_t>(cycles));
  MonotonicClock clock;
  const Nanos start = clock.now();
  Nanos deadline = start;
  Nanos previous = 0;
  for (int k = 0; k < cycles; ++k) {
    deadline += period;
    clock.sleep_until(deadline);
    const Nanos woke = clock.now();
    if (previous != 0) {
      jitter_us.push_back(std::fabs(static_cast<double>(woke - previous - period)) / 1e3);
    }
    previous = woke;
    const Nanos c0 = thread_cpu_now();
    const bool ok = cycle(k);
    cpu_us.push_back(static_cast<double>(thread_cpu_now() - c0) / 1e3);
    if (!ok) return false;
    far_end(1.0 / rate_hz);
  }
  const double elapsed = static_cast<double>(clock.now() - start) * 1e-9;
  emit(bench, "cpu_us_per_cycle", median(cpu_us), "us");
  emit(bench, "cpu_us_per_cycle_p99", percentile(cpu_us, 0.99), "us");
  emit(bench, "rate_hz", cycles / elapsed, "Hz");
  emit(bench, "jitter_p99_us", percentile(jitter_us, 0.99), "us");
  return true;
}

}  // namespace ace::bench
