// The host-side MIT joint bus against simulated motors on the far end of a CAN bus.

#include "hal/mit/mit_joint_bus.hpp"

#include <CppUTest/TestHarness.h>

#include <cmath>
#include <memory>

#include "firmware_like/alloc_guard.hpp"
#include "hal/can/loopback_can.hpp"
#include "hal/mit/mit_motor_sim.hpp"

using namespace ace;
using namespace ace::mit;

namespace {
constexpr double kDt = 0.001;
constexpr Nanos kDtNs = 1'000'000;

// Zero is not representable in the 12-bit velocity and torque fields (it lands on 2047 of
// 0..4095), so a PD-held motor at rest settles where kp (p_des - p) + kd v_des + t_ff = 0 with
// the quantised v_des and t_ff: about 1 mrad short at kp = 20, kd = 1 with the default ranges.
double settled_position(double p_des, double kp, double kd) {
  const MitRanges r;
  const double p_q = from_uint(to_uint(p_des, r.position, 16), r.position, 16);
  const double v_q = from_uint(to_uint(0.0, r.velocity, 12), r.velocity, 12);
  const double t_q = from_uint(to_uint(0.0, r.torque, 12), r.torque, 12);
  const double kp_q = from_uint(to_uint(kp, r.kp, 12), r.kp, 12);
  const double kd_q = from_uint(to_uint(kd, r.kd, 12), r.kd, 12);
  return p_q + (kd_q * v_q + t_q) / kp_q;
}
constexpr double kReplyStep = 25.0 / 65535;  // one position count in a reply
}  // namespace

// The CAN bus holds over-aligned rings: made in setup(), see test/can/loopback_can_test.cpp.
TEST_GROUP(MitJointBus) {
  std::unique_ptr<can::LoopbackBus> bus;
  MitMotorBusSim sim;
  MitJointBus host;
  Nanos now = 1'000'000'000;

  void setup() override {
    bus = std::make_unique<can::LoopbackBus>();
  }
  void teardown() override {
    bus.reset();
  }

  void add(std::uint8_t id, double initial) {
    SimMotorConfig c;
    c.id = id;
    c.initial_position = initial;
    CHECK_TRUE(sim.add_motor(c));
  }
  // One control cycle: host sends, motors answer and move, host reads.
  void cycle(const double* q, std::size_t n) {
    const double zero[MitJointBus::kMaxJoints] = {};
    if (q != nullptr) {
      (void)host.send_targets(std::span<const double>(q, n), std::span<const double>(zero, n),
                              std::span<const double>(zero, n));
    }
    sim.step(bus->b(), kDt);
    now += kDtNs;
    host.poll(now);
  }
};

TEST(MitJointBus, TracksAPositionTargetAndReportsItInTheJointFrame) {
  add(1, 0.3);
  JointConfig j;
  j.motor_id = 1;
  CHECK_TRUE(host.configure(bus->a(), std::span<const JointConfig>(&j, 1), 10 * kDtNs).is_ok());
  CHECK_EQUAL(0, host.enter_motor_mode());
  cycle(nullptr, 0);
  CHECK_TRUE(sim.motor(0).motor_mode);
  const double target = 0.5;
  for (int i = 0; i < 3000; ++i) cycle(&target, 1);
  const double settled = settled_position(target, 20.0, 1.0);
  // By hand: p_q = 34078*25/65535 - 12.5 = 0.499923, kp_q = 163*500/4095 = 19.902,
  // (kd v_q + t_q)/kp_q = (-0.015873 - 0.004396)/19.902 = -0.001018: settles at 0.498905.
  DOUBLES_EQUAL(0.498905, settled, 2e-6);
  DOUBLES_EQUAL(settled, sim.motor(0).position, 1e-6);
  DOUBLES_EQUAL(settled, host.measurement(0).position, kReplyStep);
  CHECK_FALSE(host.stale(0, now));
}

TEST(MitJointBus, SignAndOffsetMapJointToMotorAndBack) {
  add(7, 0.1);
  JointConfig j;
  j.motor_id = 7;
  j.sign = -1.0;
  j.offset = 0.1;  // motor = -joint + 0.1
  CHECK_TRUE(host.configure(bus->a(), std::span<const JointConfig>(&j, 1), 10 * kDtNs).is_ok());
  (void)host.enter_motor_mode();
  const double target = 0.2;
  for (int i = 0; i < 3000; ++i) cycle(&target, 1);
  const double settled = settled_position(-0.2 + 0.1, 20.0, 1.0);  // motor frame
  DOUBLES_EQUAL(settled, sim.motor(0).position, 1e-6);
  DOUBLES_EQUAL(-(settled - 0.1), host.measurement(0).position, kReplyStep);
}

TEST(MitJointBus, MotorLeavesMotorModeWhenCommandsStop) {
  add(1, 0.0);
  JointConfig j;
  CHECK_TRUE(host.configure(bus->a(), std::span<const JointConfig>(&j, 1), 10 * kDtNs).is_ok());
  (void)host.enter_motor_mode();
  const double target = 0.0;
  for (int i = 0; i < 10; ++i) cycle(&target, 1);
  CHECK_TRUE(sim.motor(0).motor_mode);
  for (int i = 0; i < 150; ++i) cycle(nullptr, 0);  // 150 ms of silence, timeout 100 ms
  CHECK_FALSE(sim.motor(0).motor_mode);
  CHECK_TRUE(host.stale(0, now));  // no commands, no replies
}

TEST(MitJointBus, ASilentMotorGoesStaleWhileTheOthersStayFresh) {
  add(1, 0.0);
  add(2, 0.0);
  JointConfig js[2];
  js[0].motor_id = 1;
  js[1].motor_id = 2;
  CHECK_TRUE(host.configure(bus->a(), js, 5 * kDtNs).is_ok());
  const double q[2] = {0, 0};
  for (int i = 0; i < 5; ++i) cycle(q, 2);
  CHECK_FALSE(host.any_stale(now));
  sim.motor(1).silent = true;
  for (int i = 0; i < 10; ++i) cycle(q, 2);
  CHECK_FALSE(host.stale(0, now));
  CHECK_TRUE(host.stale(1, now));
}

TEST(MitJointBus, DampingCommandBrakesWithoutHoldingPosition) {
  add(1, 0.0);
  JointConfig j;
  j.damping_kd = 2.0;
  CHECK_TRUE(host.configure(bus->a(), std::span<const JointConfig>(&j, 1), 10 * kDtNs).is_ok());
  (void)host.enter_motor_mode();
  cycle(nullptr, 0);
  sim.motor(0).velocity = 1.0;  // the arm is moving when the fault comes
  (void)host.send_damping();
  sim.step(bus->b(), kDt);
  // kp = 0 and kd = 2 (exact in 12 bits over 0..5): torque = kd (v_des - v) + t_ff with the
  // quantised zeros v_des = 2047*130/4095 - 65 and t_ff = 2047*36/4095 - 18; no pull to p = 0.
  const double v_des = 2047.0 * 130 / 4095 - 65, t_ff = 2047.0 * 36 / 4095 - 18;
  DOUBLES_EQUAL(2.0 * (v_des - 1.0) + t_ff, sim.motor(0).torque, 1e-9);
  CHECK_TRUE(sim.motor(0).velocity < 1.0);
}

TEST(MitJointBus, ConfigurationErrorsNameTheJoint) {
  JointConfig js[2];
  js[0].motor_id = 3;
  js[1].motor_id = 3;
  Status dup = host.configure(bus->a(), js, kDtNs);
  CHECK_FALSE(dup.is_ok());
  CHECK_TRUE(dup.message().find("joint 1 (motor id 3)") != std::string::npos);
  js[1].motor_id = 4;
  js[1].sign = 0.5;
  CHECK_TRUE(host.configure(bus->a(), js, kDtNs).message().find("sign") != std::string::npos);
  js[1].sign = 1;
  js[1].motor_id = 0;
  CHECK_FALSE(host.configure(bus->a(), js, kDtNs).is_ok());
}

TEST(MitJointBus, PerCycleCallsAllocateNothing) {
  add(1, 0.0);
  add(2, 0.0);
  JointConfig js[2];
  js[0].motor_id = 1;
  js[1].motor_id = 2;
  CHECK_TRUE(host.configure(bus->a(), js, 5 * kDtNs).is_ok());
  const double q[2] = {0.1, -0.1};
  alloc::Scope scope;
  for (int i = 0; i < 5000; ++i) cycle(q, 2);
  (void)host.send_damping();
  CHECK_EQUAL(0u, scope.allocations());
}
