// Bench `backend_h1`: the H1 arm backend (four MIT-mode joints) over the in-process CAN
// loopback at 1 kHz against the simulated motors: per-cycle cost of send (one command frame per
// joint) + poll (every reply), achieved rate, period jitter. The motors answer between cycles,
// outside the measurement. The Inspire hand (10-100 Hz on serial) is not part of this loop.

#include <cmath>
#include <cstdio>

#include "hal/can/loopback_can.hpp"
#include "hal/h1/h1_arm_backend.hpp"
#include "hal/mit/mit_motor_sim.hpp"
#include "test/bench/bench_backend_loop.hpp"

namespace {

constexpr int kJoints = 4;  // shoulder pitch, roll, yaw, elbow

// Real time whose set-up waits keep the motors answering.
class MotorClock final : public ace::Clock {
 public:
  MotorClock(ace::can::LoopbackBus& bus, ace::mit::MitMotorBusSim& motors)
      : bus_(bus), motors_(motors) {}
  ace::Nanos now() noexcept override { return ace::monotonic_now(); }
  void sleep_until(ace::Nanos deadline) noexcept override {
    while (now() < deadline) {
      motors_.step(bus_.b(), 1e-3);
      real_.sleep_until(std::min(deadline, now() + 200 * ace::kNanosPerMicro));
    }
  }

 private:
  ace::can::LoopbackBus& bus_;
  ace::mit::MitMotorBusSim& motors_;
  ace::MonotonicClock real_;
};

}  // namespace

int main() {
  using namespace ace;
  constexpr const char* kBench = "backend_h1";
  can::LoopbackBus bus;
  mit::MitMotorBusSim motors;
  h1::H1Config config;
  for (int i = 0; i < kJoints; ++i) {
    mit::SimMotorConfig m;
    m.id = static_cast<std::uint8_t>(i + 1);
    m.initial_position = 0.1 * i;
    if (!motors.add_motor(m)) return 1;
    mit::JointConfig j;
    j.motor_id = m.id;
    config.joints.push_back(j);
  }
  MotorClock clock(bus, motors);
  config.clock = &clock;
  h1::H1ArmBackend arm(config, bus.a());
  if (Status s = arm.configure(); !s) {
    std::fprintf(stderr, "bench_backend_h1: %s\n", s.message().c_str());
    return 1;
  }
  if (Status s = arm.activate(); !s) {
    std::fprintf(stderr, "bench_backend_h1: %s\n", s.message().c_str());
    return 1;
  }
  robot::RobotState state;
  (void)arm.poll(state);
  robot::RobotCommand c;
  c.arm_count = kJoints;
  c.arm = state.arm;
  const double q0 = state.arm[0];
  const bool ok = bench::run_backend_loop(
      kBench, 1000.0,
      [&](int k) {
        c.stamp = monotonic_now();
        c.arm[0] = q0 + 0.2 * std::sin(0.002 * k);
        return arm.send(c) == robot::RobotError::None && arm.poll(state) == robot::RobotError::None;
      },
      [&](double dt) { motors.step(bus.b(), dt); });
  if (!ok) {
    std::fprintf(stderr, "bench_backend_h1: a cycle failed: %s (%s)\n",
                 robot::robot_error_name(arm.last_error()), h1::h1_fault_name(arm.fault()));
    return 1;
  }
  (void)arm.safe_stop();
  return 0;
}
