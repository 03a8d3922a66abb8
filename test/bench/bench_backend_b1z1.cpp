// Bench `backend_b1z1`: the B1 + Z1 backend against the simulated B1 and Z1 controller over
// loopback UDP at the SDK's 500 Hz: per-cycle cost of send (both command datagrams) + poll
// (both states), achieved rate, period jitter. The sims answer between cycles, outside the
// measurement.

#include <cmath>
#include <cstdio>

#include "hal/unitree/sims.hpp"
#include "hal/unitree_backend/b1z1_backend.hpp"
#include "test/bench/bench_backend_loop.hpp"

namespace {

// Real time whose set-up waits keep the sims answering.
class SimClock final : public ace::Clock {
 public:
  SimClock(ace::unitree::B1Sim& b1, ace::unitree::Z1Sim& z1) : b1_(b1), z1_(z1) {}
  ace::Nanos now() noexcept override { return ace::monotonic_now(); }
  void sleep_until(ace::Nanos deadline) noexcept override {
    while (now() < deadline) {
      b1_.step(1e-3);
      z1_.step(1e-3);
      real_.sleep_until(std::min(deadline, now() + 200 * ace::kNanosPerMicro));
    }
  }

 private:
  ace::unitree::B1Sim& b1_;
  ace::unitree::Z1Sim& z1_;
  ace::MonotonicClock real_;
};

}  // namespace

int main() {
  using namespace ace;
  using namespace ace::unitree;
  constexpr const char* kBench = "backend_b1z1";
  net::Endpoint any;
  if (!net::parse_endpoint("127.0.0.1", 0, any)) return 1;
  B1Sim b1;
  Z1Sim z1;
  if (Status s = b1.open(any); !s) {
    std::fprintf(stderr, "bench_backend_b1z1: %s\n", s.message().c_str());
    return 1;
  }
  if (Status s = z1.open(any); !s) {
    std::fprintf(stderr, "bench_backend_b1z1: %s\n", s.message().c_str());
    return 1;
  }
  SimClock clock(b1, z1);
  B1Z1Config config;
  config.b1.local = any;
  config.b1.robot = b1.socket().local();
  config.z1.local = any;
  config.z1.robot = z1.socket().local();
  config.clock = &clock;
  B1Z1Backend backend(config);
  if (Status s = backend.configure(); !s) {
    std::fprintf(stderr, "bench_backend_b1z1: %s\n", s.message().c_str());
    return 1;
  }
  if (Status s = backend.activate(); !s) {
    std::fprintf(stderr, "bench_backend_b1z1: %s\n", s.message().c_str());
    return 1;
  }
  robot::RobotState state;
  robot::RobotCommand c;
  c.arm_count = B1Z1Backend::kArmJoints;
  BaseCommand base;
  const bool ok = bench::run_backend_loop(
      kBench, 500.0,
      [&](int k) {
        c.stamp = monotonic_now();
        c.arm[0] = 0.2 * std::sin(0.004 * k);
        base.stamp = c.stamp;
        base.forward = 0.3;
        return backend.set_base_velocity(base) == robot::RobotError::None &&
               backend.send(c) == robot::RobotError::None &&
               backend.poll(state) == robot::RobotError::None;
      },
      [&](double dt) {
        b1.step(dt);
        z1.step(dt);
      });
  if (!ok) {
    std::fprintf(stderr, "bench_backend_b1z1: a cycle failed: %s (%s)\n",
                 robot::robot_error_name(backend.last_error()), b1z1_fault_name(backend.fault()));
    return 1;
  }
  (void)backend.safe_stop();
  return 0;
}
