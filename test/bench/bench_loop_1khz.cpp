// Bench `loop_1khz`: period error of a 1 kHz loop, idle and with a competing CPU load on every
// core, with default scheduling (what a user without RT privileges gets) and, where the
// process may, SCHED_FIFO. The headline rows use the control loop's own configuration (sleep to
// kControlSpin before each deadline, spin the rest); the `sleep_only_` rows sleep all the way.

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "firmware_like/clock.hpp"
#include "firmware_like/loop.hpp"
#include "firmware_like/rt_setup.hpp"
#include "test/bench/bench_json.hpp"

namespace {

// A little arithmetic each cycle, like a small control stage.
class WorkStage : public ace::Stage {
 public:
  const char* name() const noexcept override { return "work"; }
  void step(const ace::CycleInfo& c) noexcept override {
    double x = static_cast<double>(c.cycle);
    for (int i = 0; i < 200; ++i) x = x * 0.999 + 1.0;
    sink_ = x;
  }

 private:
  volatile double sink_ = 0;
};

struct Result {
  ace::TimingSummary period_error;
  std::uint64_t overruns = 0;
  std::uint64_t missed = 0;
  bool fifo_ok = true;
};

// The spin margin `ace run` gives its control loop (docs/executive.md).
constexpr ace::Nanos kControlSpin = 100 * ace::kNanosPerMicro;

Result run_loop(double seconds, bool load, int fifo_priority, ace::Nanos spin) {
  std::atomic<bool> stop_load{false};
  std::vector<std::thread> hogs;
  if (load) {
    const unsigned n = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < n; ++i) {
      hogs.emplace_back([&] {
        volatile double y = 1;
        while (!stop_load.load(std::memory_order_relaxed)) y = y * 1.0000001;
      });
    }
  }
  Result result;
  std::thread runner([&] {
    (void)ace::rt::set_timer_slack(1);  // as the executive does for every loop thread
    if (fifo_priority > 0) result.fifo_ok = ace::rt::set_fifo_priority(fifo_priority).ok;
    ace::MonotonicClock clock;
    ace::LoopConfig config{"bench", ace::kNanosPerMilli};
    config.spin = spin;
    ace::Loop loop(config, clock);
    WorkStage work;
    (void)loop.add(work);
    if (!loop.configure() || !loop.activate()) std::exit(1);
    loop.run_cycles(static_cast<std::uint64_t>(seconds * 1000));
    loop.shutdown();
    result.period_error = loop.period_error().summary();
    result.overruns = loop.counters().overruns;
    result.missed = loop.counters().missed;
  });
  runner.join();
  stop_load = true;
  for (auto& t : hogs) t.join();
  return result;
}

void report(const std::string& prefix, const Result& r) {
  const auto us = [](ace::Nanos ns) { return static_cast<double>(ns) / 1000.0; };
  ace::bench::emit("loop_1khz", prefix + "period_error_p50_us", us(r.period_error.p50), "us");
  ace::bench::emit("loop_1khz", prefix + "period_error_p99_us", us(r.period_error.p99), "us");
  ace::bench::emit("loop_1khz", prefix + "period_error_p999_us", us(r.period_error.p999), "us");
  ace::bench::emit("loop_1khz", prefix + "period_error_max_us", us(r.period_error.max), "us");
  ace::bench::emit("loop_1khz", prefix + "overruns", static_cast<double>(r.overruns), "count");
}

}  // namespace

int main() {
  const double seconds = std::getenv("ACE_BENCH_QUICK") != nullptr ? 2.0 : 10.0;
  report("", run_loop(seconds, false, 0, kControlSpin));
  report("sleep_only_", run_loop(seconds, false, 0, 0));
  // A core given to the loop (`loops.spin_us` = the period, as with isolcpus on a board): no
  // sleep at all, so the figure is the scheduler's and the machine's noise alone.
  report("dedicated_", run_loop(seconds, false, 0, ace::kNanosPerMilli));
  report("loaded_", run_loop(seconds, true, 0, kControlSpin));
  report("sleep_only_loaded_", run_loop(seconds, true, 0, 0));
  const Result fifo = run_loop(seconds, true, 80, kControlSpin);
  if (fifo.fifo_ok) {
    report("fifo_loaded_", fifo);
  } else {
    std::printf("loop_1khz: SCHED_FIFO not permitted here; FIFO figures skipped\n");
  }
  return 0;
}
