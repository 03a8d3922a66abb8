#include "firmware_like/report.hpp"

namespace ace {

namespace {
double us(Nanos ns) {
  return static_cast<double>(ns) / 1000.0;
}
}  // namespace

void print_timing(std::FILE* out, const char* label, const TimingStats& stats) {
  const TimingSummary s = stats.summary();
  std::fprintf(out,
               "    %-22s n %-8llu mean %8.1f  p50 %8.1f  p99 %8.1f  p99.9 %8.1f  max %8.1f us\n",
               label, static_cast<unsigned long long>(s.count), s.mean / 1000.0, us(s.p50),
               us(s.p99), us(s.p999), us(s.max));
}

void print_loop_report(std::FILE* out, const Loop& loop) {
  const LoopCounters& c = loop.counters();
  char polls[40] = "";
  if (loop.config().polls > 1) {
    std::snprintf(polls, sizeof polls, ", polled %d times a period", loop.config().polls);
  }
  std::fprintf(out, "  loop '%s' at %.1f Hz%s: %llu cycles, %llu overruns, %llu missed deadlines\n",
               loop.config().name, 1e9 / static_cast<double>(loop.config().period), polls,
               static_cast<unsigned long long>(c.cycles),
               static_cast<unsigned long long>(c.overruns),
               static_cast<unsigned long long>(c.missed));
  print_timing(out, "period error", loop.period_error());
  print_timing(out, "wake-up latency", loop.wake_latency());
  print_timing(out, "cycle time", loop.cycle_time());
  for (std::size_t i = 0; i < loop.stage_count(); ++i) {
    char label[48];
    std::snprintf(label, sizeof label, "stage %s", loop.stage(i).name());
    print_timing(out, label, loop.stage_time(i));
  }
}

}  // namespace ace
