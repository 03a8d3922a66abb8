// B1 and Z1 links against their simulated far ends over real loopback UDP sockets.

#include <CppUTest/TestHarness.h>
#include <unistd.h>

#include "firmware_like/alloc_guard.hpp"
#include "hal/unitree/links.hpp"
#include "hal/unitree/sims.hpp"

using namespace ace;
using namespace ace::unitree;

namespace {
net::Endpoint loopback(std::uint16_t port) {
  net::Endpoint e;
  CHECK_TRUE(net::parse_endpoint("127.0.0.1", port, e).is_ok());
  return e;
}
constexpr Nanos kCycle = 2 * kNanosPerMilli;  // 500 Hz, as the SDK examples run
}  // namespace

TEST_GROUP(UnitreeLinks) {
  Nanos now = kNanosPerSecond;
};

TEST(UnitreeLinks, B1WalksForwardOnAVelocityCommand) {
  B1Sim robot;
  CHECK_TRUE(robot.open(loopback(0)).is_ok());
  B1Link link;
  LinkConfig cfg;
  cfg.local = loopback(0);
  cfg.robot = robot.socket().local();
  CHECK_TRUE(link.open(cfg).is_ok());
  b1::HighCmd walk;
  walk.mode = b1::Mode::Walk;
  walk.gait = 1;
  walk.velocity = {0.5f, 0.0f};
  for (int i = 0; i < 1000; ++i) {  // 2 s
    CHECK_TRUE(link.send(walk));
    usleep(50);
    robot.step(0.002);
    usleep(50);
    now += kCycle;
    link.poll(now);
  }
  CHECK_FALSE(link.stale(now));
  // After 2 s with a 0.2 s lag the base covers 0.5 * (2 - 0.2) ≈ 0.9 m.
  DOUBLES_EQUAL(0.9, link.state().position[0], 0.03);
  DOUBLES_EQUAL(0.5, link.state().velocity[0], 0.01);
  CHECK_EQUAL(0u, robot.counters().crc_mismatches);
  CHECK_EQUAL(0u, link.counters().crc_mismatches);
  CHECK_TRUE(link.state().mode == b1::Mode::Walk);
}

TEST(UnitreeLinks, B1LinkGoesStaleWhenTheRobotFallsSilent) {
  B1Sim robot;
  CHECK_TRUE(robot.open(loopback(0)).is_ok());
  B1Link link;
  LinkConfig cfg;
  cfg.local = loopback(0);
  cfg.robot = robot.socket().local();
  cfg.stale_after = 20 * kNanosPerMilli;
  CHECK_TRUE(link.open(cfg).is_ok());
  for (int i = 0; i < 5; ++i) {
    (void)link.send(b1::HighCmd{});
    usleep(100);
    robot.step(0.002);
    usleep(100);
    now += kCycle;
    link.poll(now);
  }
  CHECK_FALSE(link.stale(now));
  robot.silent = true;
  for (int i = 0; i < 15; ++i) {
    (void)link.send(b1::HighCmd{});
    robot.step(0.002);
    now += kCycle;
    link.poll(now);
  }
  CHECK_TRUE(link.stale(now));
}

TEST(UnitreeLinks, DatagramsFromAnotherSenderOrOfTheWrongSizeAreIgnored) {
  B1Sim robot;
  CHECK_TRUE(robot.open(loopback(0)).is_ok());
  B1Link link;
  LinkConfig cfg;
  cfg.local = loopback(0);
  cfg.robot = robot.socket().local();
  CHECK_TRUE(link.open(cfg).is_ok());
  net::UdpSocket stranger;
  CHECK_TRUE(stranger.open(loopback(0)).is_ok());
  std::array<std::uint8_t, b1::kHighStateLength> fake{};
  b1::encode_high_state(b1::HighState{}, fake);
  CHECK_TRUE(stranger.send_to(link.socket().local(), fake) == net::UdpResult::Ok);
  usleep(200);
  link.poll(now);
  CHECK_EQUAL(1u, link.counters().wrong_sender);
  CHECK_TRUE(link.stale(now));
}

TEST(UnitreeLinks, Z1TracksJointTargetsInJointCtrlAndRefusesUnsupportedStates) {
  Z1Sim arm;
  CHECK_TRUE(arm.open(loopback(0)).is_ok());
  Z1Link link;
  LinkConfig cfg;
  cfg.local = loopback(0);
  cfg.robot = arm.socket().local();
  CHECK_TRUE(link.open(cfg).is_ok());
  z1::SendCmd cmd;
  cmd.state = z1::FsmState::JointCtrl;
  cmd.track = true;
  cmd.joints[0].position = 0.3f;
  cmd.joints[6].position = -0.6f;  // gripper
  for (int i = 0; i < 400; ++i) {  // 0.8 s: 0.6 rad at 1.5 rad/s needs 0.4 s
    (void)link.send(cmd);
    usleep(50);
    arm.step(0.002);
    usleep(50);
    now += kCycle;
    link.poll(now);
  }
  CHECK_TRUE(link.state().state == z1::FsmState::JointCtrl);
  DOUBLES_EQUAL(0.3, link.state().joints[0].position, 1e-4);
  DOUBLES_EQUAL(-0.6, link.state().joints[6].position, 1e-4);
  z1::SendCmd teach = cmd;
  teach.state = z1::FsmState::Teach;
  (void)link.send(teach);
  usleep(200);
  arm.step(0.002);
  CHECK_EQUAL(1u, arm.counters().refused_transitions);
  CHECK_TRUE(arm.state().state == z1::FsmState::JointCtrl);
}

TEST(UnitreeLinks, PerCycleCallsAllocateNothing) {
  Z1Sim arm;
  CHECK_TRUE(arm.open(loopback(0)).is_ok());
  Z1Link link;
  LinkConfig cfg;
  cfg.local = loopback(0);
  cfg.robot = arm.socket().local();
  CHECK_TRUE(link.open(cfg).is_ok());
  B1Sim robot;
  CHECK_TRUE(robot.open(loopback(0)).is_ok());
  B1Link b1link;
  cfg.robot = robot.socket().local();
  CHECK_TRUE(b1link.open(cfg).is_ok());
  alloc::Scope scope;
  for (int i = 0; i < 500; ++i) {
    (void)link.send(z1::SendCmd{});
    (void)b1link.send(b1::HighCmd{});
    arm.step(0.002);
    robot.step(0.002);
    link.poll(now);
    b1link.poll(now);
  }
  CHECK_EQUAL(0u, scope.allocations());
}

TEST(UnitreeLinks, BadAddressesAreExplained) {
  net::Endpoint e;
  Status s = net::parse_endpoint("192.168.123.x", 8082, e);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("not an IPv4 address") != std::string::npos);
  B1Link link;
  LinkConfig cfg;
  cfg.local = loopback(0);
  CHECK_FALSE(link.open(cfg).is_ok());  // no robot port
}
