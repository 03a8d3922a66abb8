// Bench `backend_xarm`: the per-cycle cost of the xArm backend (servo_j encode + send + collect
// answers and reports), and a 100 Hz command loop against the mock controller over loopback:
// achieved rate and p99 period jitter (ACE_BENCH_QUICK=1: 0.5 s instead of 3 s).

#include <time.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "firmware_like/clock.hpp"
#include "hal/xarm/control_frame.hpp"
#include "hal/xarm/mock_server.hpp"
#include "hal/xarm/xarm_backend.hpp"
#include "test/bench/bench_backend_loop.hpp"
#include "test/bench/bench_json.hpp"

namespace {

constexpr const char* kBench = "backend_xarm";
constexpr double kRateHz = 100.0;  // the typical servo_j rate (the controller takes <= 250 Hz)

ace::Nanos thread_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<ace::Nanos>(ts.tv_sec) * ace::kNanosPerSecond + ts.tv_nsec;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

ace::robot::RobotCommand command(int k) {
  ace::robot::RobotCommand c;
  c.stamp = ace::monotonic_now();
  c.arm_count = ace::xarm::kJoints;
  c.arm[0] = 0.05 * std::sin(0.01 * k);
  return c;
}

}  // namespace

int main() {
  using namespace ace::xarm;

  // Encoding alone, for scale.
  {
    std::array<std::uint8_t, kMaxRequestFrame> buf{};
    std::array<double, kJoints> q{0.1, -0.2, 0.3, 0.4, -0.5, 0.6, 0.7};
    const int kN = ace::bench::quick() ? 100'000 : 1'000'000;
    std::uint16_t tid = 1;
    volatile std::size_t sink = 0;
    const ace::Nanos t0 = ace::monotonic_now();
    for (int i = 0; i < kN; ++i) {
      q[0] += 1e-9;
      sink = sink + encode_servo_j(tid, q, buf);
      tid = next_transaction_id(tid);
    }
    const double ns = static_cast<double>(ace::monotonic_now() - t0) / kN;
    ace::bench::emit(kBench, "encode_servo_j_ns", ns, "ns");
  }

  MockServer mock;
  if (ace::Status s = mock.start({}); !s) {
    std::fprintf(stderr, "bench_backend_xarm: %s\n", s.message().c_str());
    return 1;
  }
  XarmConfig config;
  config.control_port = mock.control_port();
  config.report_port = mock.report_port();
  XarmBackend arm(config);
  if (ace::Status s = arm.configure(); !s) {
    std::fprintf(stderr, "bench_backend_xarm: %s\n", s.message().c_str());
    return 1;
  }
  if (ace::Status s = arm.activate(); !s) {
    std::fprintf(stderr, "bench_backend_xarm: %s\n", s.message().c_str());
    return 1;
  }

  const ace::Nanos period = static_cast<ace::Nanos>(1e9 / kRateHz);
  const int cycles = static_cast<int>((ace::bench::quick() ? 0.5 : 3.0) * kRateHz);
  std::vector<double> jitter_us;
  std::vector<double> cpu_us;
  jitter_us.reserve(cycles);
  cpu_us.reserve(cycles);
  ace::robot::RobotState state;
  const std::uint64_t reports_before = arm.reports_received();
  ace::MonotonicClock clock;
  const ace::Nanos start = clock.now();
  ace::Nanos deadline = start;
  ace::Nanos previous = 0;
  for (int k = 0; k < cycles; ++k) {
    deadline += period;
    clock.sleep_until(deadline);
    const ace::Nanos woke = clock.now();
    if (previous != 0) {
      jitter_us.push_back(std::fabs(static_cast<double>(woke - previous - period)) / 1e3);
    }
    previous = woke;
    const ace::Nanos c0 = thread_cpu_now();
    const ace::robot::RobotError e1 = arm.send(command(k));
    const ace::robot::RobotError e2 = arm.poll(state);
    cpu_us.push_back(static_cast<double>(thread_cpu_now() - c0) / 1e3);
    if (e1 != ace::robot::RobotError::None || e2 != ace::robot::RobotError::None) {
      std::fprintf(stderr, "bench_backend_xarm: cycle %d: %s / %s\n", k,
                   ace::robot::robot_error_name(e1), ace::robot::robot_error_name(e2));
      return 1;
    }
  }
  const double elapsed = static_cast<double>(clock.now() - start) * 1e-9;
  const double report_rate = static_cast<double>(arm.reports_received() - reports_before) / elapsed;
  arm.safe_stop();
  arm.finalize();
  mock.stop();

  ace::bench::emit(kBench, "cpu_us_per_cycle", ace::bench::median(cpu_us), "us");
  ace::bench::emit(kBench, "cpu_us_per_cycle_p99", percentile(cpu_us, 0.99), "us");
  ace::bench::emit(kBench, "rate_hz", cycles / elapsed, "Hz");
  ace::bench::emit(kBench, "jitter_p99_us", percentile(jitter_us, 0.99), "us");
  ace::bench::emit(kBench, "report_rate_hz", report_rate, "Hz");
  return 0;
}
