// dxl_cycle: one exoskeleton read cycle (FAST SYNC READ of six XL330 positions) against the
// servo-bus emulator over a pty at 1 Mbps.
//   wire_bound_us     wire-time bound of the cycle at that baud (what real hardware costs)
//   cpu_us_per_cycle  CPU time of the driver's own work per cycle (CLOCK_THREAD_CPUTIME_ID of the
//                     calling thread: building nothing, write, poll, read, parse, convert), goal
//                     <= 100 us; the emulator runs on its own thread and is not counted
//   wall_us_per_cycle request-to-sample time over the pty (no wire pacing; informative)
// Each value is the median over several runs.

#include <time.h>

#include <cstdio>
#include <vector>

#include "hal/dynamixel/emulator.hpp"
#include "hal/dynamixel/exo_bus.hpp"
#include "test/bench/bench_json.hpp"

namespace {

constexpr int kRuns = 7;
constexpr int kCyclesPerRun = 400;

std::int64_t thread_cpu_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

int main() {
  ace::dxl::Emulator emu;
  ace::dxl::EmulatorOptions eo;
  eo.baud = 1'000'000;
  eo.motion = ace::dxl::human_motion(3);
  if (ace::Status s = emu.start(eo); !s) {
    std::fprintf(stderr, "bench dxl_cycle: %s\n", s.message().c_str());
    return 1;
  }
  ace::dxl::ExoBus bus;
  ace::dxl::ExoBusConfig config;
  config.port = emu.path();
  config.baud = eo.baud;
  if (ace::Status s = bus.configure(config); !s) {
    std::fprintf(stderr, "bench dxl_cycle: %s\n", s.message().c_str());
    return 1;
  }
  for (int i = 0; i < 50; ++i) (void)bus.cycle();  // warm caches and the pty

  std::vector<double> cpu_us, wall_us;
  int stale = 0;
  for (int run = 0; run < kRuns; ++run) {
    std::int64_t cpu = 0;
    const std::int64_t wall0 = ace::serial::monotonic_ns();
    for (int i = 0; i < kCyclesPerRun; ++i) {
      const std::int64_t c0 = thread_cpu_ns();
      const ace::dxl::CycleResult r = bus.cycle();
      cpu += thread_cpu_ns() - c0;
      stale += r.fresh ? 0 : 1;
    }
    const std::int64_t wall = ace::serial::monotonic_ns() - wall0;
    cpu_us.push_back(static_cast<double>(cpu) / kCyclesPerRun / 1000.0);
    wall_us.push_back(static_cast<double>(wall) / kCyclesPerRun / 1000.0);
  }
  if (stale > 0) {
    std::fprintf(stderr, "bench dxl_cycle: %d stale cycles:", stale);
    for (std::size_t f = 1; f < bus.stats().by_fault.size(); ++f) {
      if (bus.stats().by_fault[f] == 0) continue;
      std::fprintf(stderr, " %s %llu", ace::dxl::exo_fault_name(static_cast<ace::dxl::ExoFault>(f)),
                   static_cast<unsigned long long>(bus.stats().by_fault[f]));
    }
    std::fprintf(stderr, "\n");
  }
  ace::bench::emit("dxl_cycle", "wire_bound_us",
                   static_cast<double>(bus.wire_time().bound_ns) / 1000.0, "us");
  ace::bench::emit("dxl_cycle", "cpu_us_per_cycle", ace::bench::median(cpu_us), "us");
  ace::bench::emit("dxl_cycle", "wall_us_per_cycle", ace::bench::median(wall_us), "us");
  // A loaded machine starves the emulator thread now and then; only a broken bus fails the run.
  return stale > kRuns * kCyclesPerRun / 10 ? 1 : 0;
}
