// The H1 arm + Inspire hand backend against simulated MIT motors on the loopback CAN bus and a
// simulated hand over a real pty, on a simulated clock.

#include <memory>

#include "hal/h1/h1_arm_backend.hpp"

#include "firmware_like/alloc_guard.hpp"
#include "hal/h1/hand_mapping.hpp"
#include "hal/robot/command_chain.hpp"
#include "test/h1/h1_world.hpp"

#include <CppUTest/TestHarness.h>

// Lets CHECK_EQUAL print a robot error by name.
namespace ace::robot {
inline SimpleString StringFrom(RobotError e) {
  return SimpleString(robot_error_name(e));
}
}  // namespace ace::robot

using namespace ace;
using namespace ace::h1;
using robot::Lifecycle;
using robot::RobotError;

namespace {

// Motor-frame start positions; joint = (motor - offset) * sign.
constexpr double kMotorStart[3] = {0.2, 0.3, 0.5};
// Hand calculation: joint 0 (sign +1, offset 0) 0.2; joint 1 (sign -1) -0.3; joint 2 (offset 0.1)
// 0.4. The 16-bit position field over 25 rad resolves 0.38 mrad.
constexpr double kJointStart[3] = {0.2, -0.3, 0.4};
constexpr double kQuantum = 1e-3;

H1Config arm_config(test::H1World& world) {
  H1Config c;
  for (int i = 0; i < 3; ++i) {
    mit::JointConfig j;
    j.motor_id = static_cast<std::uint8_t>(i + 1);
    c.joints.push_back(j);
  }
  c.joints[1].sign = -1.0;
  c.joints[2].offset = 0.1;
  c.clock = &world;
  return c;
}

}  // namespace

TEST_GROUP(H1Backend) {
  std::unique_ptr<test::H1World> world;
  std::unique_ptr<H1ArmBackend> arm;
  robot::RobotState state;

  void setup() override {
    world = std::make_unique<test::H1World>();
    for (int i = 0; i < 3; ++i) {
      mit::SimMotorConfig m;
      m.id = static_cast<std::uint8_t>(i + 1);
      m.initial_position = kMotorStart[i];
      CHECK_TRUE(world->motors->add_motor(m));
    }
  }
  void teardown() override {
    arm.reset();
    world.reset();
  }
  void make(bool with_hand = true) {
    H1Config c = arm_config(*world);
    if (with_hand) {
      CHECK_TRUE(world->open_hand());
      c.hand_device = world->pty.slave_path();
    }
    arm = std::make_unique<H1ArmBackend>(c, world->bus->a());
  }
  void configure_and_activate() {
    const Status s = arm->configure();
    CHECK_TEXT(s.is_ok(), s.message().c_str());
    const Status a = arm->activate();
    CHECK_TEXT(a.is_ok(), a.message().c_str());
  }
  robot::RobotCommand hold_command() {
    robot::RobotCommand c;
    c.stamp = world->now();
    c.arm_count = 3;
    for (int i = 0; i < 3; ++i) c.arm[i] = kJointStart[i];
    c.hand_count = static_cast<std::uint8_t>(arm->hand_joints());
    for (std::size_t i = 0; i < arm->hand_joints(); ++i) c.hand[i] = 1.0;
    return c;
  }
  // One 1 kHz cycle: send, let the far ends run, poll.
  RobotError cycle(const robot::RobotCommand& c) {
    const RobotError e = arm->send(c);
    if (e != RobotError::None) return e;
    world->tick();
    return arm->poll(state);
  }
};

TEST(H1Backend, HandTargetsMapZeroClosedToOneOpen) {
  CHECK_EQUAL(0, hand_unit_to_angle(0.0));
  CHECK_EQUAL(1000, hand_unit_to_angle(1.0));
  CHECK_EQUAL(500, hand_unit_to_angle(0.5));
  CHECK_EQUAL(250, hand_unit_to_angle(0.25));
  CHECK_EQUAL(1000, hand_unit_to_angle(1.5));
  CHECK_EQUAL(0, hand_unit_to_angle(-0.1));
  DOUBLES_EQUAL(0.75, hand_angle_to_unit(750), 1e-12);
}

TEST(H1Backend, ConfigValidationNamesTheProblem) {
  H1Config c;
  CHECK_FALSE(c.validate().is_ok());  // no joints
  c.joints.resize(9);
  CHECK_FALSE(c.validate().is_ok());  // more than RobotCommand carries
  c.joints.resize(2);
  CHECK_TRUE(c.validate().is_ok());
  c.joint_stale_after = 0;
  CHECK_FALSE(c.validate().is_ok());
}

TEST(H1Backend, DuplicateMotorIdsAreRefusedAtConfigure) {
  make(false);
  H1Config c = arm_config(*world);
  c.joints[2].motor_id = 1;
  H1ArmBackend dup(c, world->bus->a());
  CHECK_FALSE(dup.configure().is_ok());
  CHECK(dup.lifecycle() == Lifecycle::Unconfigured);
}

TEST(H1Backend, ConfigureReadsStateWithoutEnabling) {
  make();
  // The hand stands at 300 (partly closed); a write of the client's default targets would
  // open it to 1000.
  for (int i = 0; i < inspire::kActuators; ++i) {
    world->hand->set_u16(static_cast<std::uint16_t>(inspire::reg::kAngleSet + 2 * i), 300);
  }
  world->hand->step(1.0);
  const Status s = arm->configure();
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  CHECK(arm->lifecycle() == Lifecycle::Inactive);
  for (std::size_t i = 0; i < 3; ++i) CHECK_FALSE(world->motors->motor(i).motor_mode);
  for (int k = 0; k < 5; ++k) {
    world->advance(10 * kNanosPerMilli);  // an unhurried 100 Hz preview loop
    CHECK_EQUAL(RobotError::None, arm->poll(state));
  }
  CHECK_EQUAL(3, state.arm_count);
  for (int i = 0; i < 3; ++i) DOUBLES_EQUAL(kJointStart[i], state.arm[i], kQuantum);
  CHECK_EQUAL(6, state.hand_count);
  DOUBLES_EQUAL(0.3, state.hand[0], 1e-9);
  CHECK_EQUAL(300, world->hand->u16(inspire::reg::kAngleSet));
  for (std::size_t i = 0; i < 3; ++i) CHECK_FALSE(world->motors->motor(i).motor_mode);
}

TEST(H1Backend, SafeEnableFirstTargetIsTheMeasuredPosition) {
  make(false);
  configure_and_activate();
  world->tick();  // the motors handle the first target
  for (std::size_t i = 0; i < 3; ++i) {
    const mit::SimMotorState& m = world->motors->motor(i);
    CHECK_TRUE(m.motor_mode);
    // The first target, in the motor frame, is where the motor is: it does not move.
    DOUBLES_EQUAL(kMotorStart[i], m.last_command.position, kQuantum);
    DOUBLES_EQUAL(20.0, m.last_command.kp, 0.2);
  }
}

TEST(H1Backend, ThroughTheChainTheJointsAndHandFollow) {
  make();
  configure_and_activate();
  robot::ChainConfig cc;
  cc.arm_count = 3;
  cc.hand_count = 6;
  for (int i = 0; i < 3; ++i) cc.arm[i] = {-1.0, 1.0, 1.0, 20.0};
  for (int i = 0; i < 6; ++i) cc.hand[i] = {0.0, 1.0, 10.0, 1000.0};
  cc.period_s = 1e-3;
  cc.watchdog_timeout = 20 * kNanosPerMilli;
  cc.watchdog_action = robot::WatchdogAction::Stop;
  cc.enable_threshold = 0.05;
  robot::CommandChain chain;
  CHECK_TRUE(chain.configure(cc).is_ok());
  world->tick();
  CHECK_EQUAL(RobotError::None, arm->poll(state));
  robot::RobotCommand target = hold_command();
  robot::RobotCommand out;
  CHECK(chain.enable(state, target, world->now(), out).action == robot::ChainAction::Send);
  target.arm[0] = 0.5;  // joint 0 from 0.2 to 0.5
  for (int i = 0; i < 6; ++i) target.hand[i] = 0.5;
  for (int k = 0; k < 1500; ++k) {
    target.stamp = world->now();
    const robot::ChainResult r = chain.step(target, world->now(), out);
    CHECK(r.action == robot::ChainAction::Send);
    CHECK_EQUAL(RobotError::None, cycle(out));
  }
  // kp 20 with the 12-bit zero offsets settles ~1 mrad short (docs/h1-arm-and-inspire.md).
  DOUBLES_EQUAL(0.5, state.arm[0], 5e-3);
  DOUBLES_EQUAL(kJointStart[1], state.arm[1], 5e-3);
  CHECK_EQUAL(500, world->hand->u16(inspire::reg::kAngleSet));
  DOUBLES_EQUAL(0.5, state.hand[0], 2e-3);
}

TEST(H1Backend, DeactivateSendsTheDampingCommand) {
  make(false);
  configure_and_activate();
  CHECK_TRUE(arm->deactivate().is_ok());
  world->tick();
  for (std::size_t i = 0; i < 3; ++i) {
    DOUBLES_EQUAL(0.0, world->motors->motor(i).last_command.kp, 1e-9);
    DOUBLES_EQUAL(1.0, world->motors->motor(i).last_command.kd, 0.01);
  }
  CHECK(arm->lifecycle() == Lifecycle::Inactive);
  CHECK_EQUAL(RobotError::WrongState, arm->send(hold_command()));
}

TEST(H1Backend, SilentMotorIsANamedErrorAndTheOthersAreDamped) {
  make(false);
  configure_and_activate();
  const robot::RobotCommand c = hold_command();
  for (int k = 0; k < 10; ++k) CHECK_EQUAL(RobotError::None, cycle(c));
  world->motors->motor(1).silent = true;
  RobotError e = RobotError::None;
  for (int k = 0; k < 100 && e == RobotError::None; ++k) e = cycle(c);
  CHECK_EQUAL(RobotError::ReportTimeout, e);
  CHECK(arm->fault() == H1Fault::MotorSilent);
  CHECK(arm->lifecycle() == Lifecycle::Error);
  world->tick();
  DOUBLES_EQUAL(0.0, world->motors->motor(0).last_command.kp, 1e-9);
  STRCMP_EQUAL("motor_silent", h1_fault_name(arm->fault()));
}

TEST(H1Backend, TruncatedOrForeignRepliesDoNotKeepASilentMotorAlive) {
  make(false);
  configure_and_activate();
  const robot::RobotCommand c = hold_command();
  for (int k = 0; k < 10; ++k) CHECK_EQUAL(RobotError::None, cycle(c));
  const double before = state.arm[1];
  world->motors->motor(1).silent = true;
  RobotError e = RobotError::None;
  for (int k = 0; k < 100 && e == RobotError::None; ++k) {
    // What a failing motor 2 might still put on the bus: a reply cut to 3 bytes, and one with
    // its data under another identifier.
    can::Frame cut;
    cut.id = mit::MitMotorBusSim::kReplyId;
    cut.len = 3;
    cut.data[0] = 2;
    can::Frame foreign = cut;
    foreign.id = 0x7FF;
    foreign.len = 6;
    (void)world->bus->b().send(cut);
    (void)world->bus->b().send(foreign);
    e = cycle(c);
  }
  CHECK_EQUAL(RobotError::ReportTimeout, e);
  CHECK(arm->fault() == H1Fault::MotorSilent);
  DOUBLES_EQUAL(before, state.arm[1], 0.0);  // nothing decoded from the broken frames
}

TEST(H1Backend, SilentMotorFailsConfigureWithItsId) {
  world->motors->motor(2).silent = true;
  make(false);
  const Status s = arm->configure();
  CHECK_FALSE(s.is_ok());
  CHECK(s.message().find("motor id(s) 3") != std::string::npos);
  CHECK_EQUAL(RobotError::ReportTimeout, arm->last_error());
}

TEST(H1Backend, BusOffStopsAndRecoveryNeedsAnExplicitActivate) {
  make(false);
  configure_and_activate();
  const robot::RobotCommand c = hold_command();
  CHECK_EQUAL(RobotError::None, cycle(c));
  world->bus->a().set_bus_state(can::BusState::BusOff);
  CHECK_EQUAL(RobotError::SocketError, arm->send(c));
  CHECK(arm->fault() == H1Fault::BusOff);
  CHECK(arm->lifecycle() == Lifecycle::Error);
  CHECK_TRUE(arm->reset().is_ok());
  CHECK_FALSE(arm->configure().is_ok());  // still off
  // Bus restarted (ip link set can0 type can restart-ms ...): configure works again, and the
  // motors (which left motor mode by their own timeout) stay off until activate().
  world->bus->a().set_bus_state(can::BusState::Active);
  world->advance(200 * kNanosPerMilli);
  CHECK_TRUE(arm->configure().is_ok());
  CHECK(arm->lifecycle() == Lifecycle::Inactive);
  for (std::size_t i = 0; i < 3; ++i) CHECK_FALSE(world->motors->motor(i).motor_mode);
  CHECK_TRUE(arm->activate().is_ok());
  for (std::size_t i = 0; i < 3; ++i) CHECK_TRUE(world->motors->motor(i).motor_mode);
}

TEST(H1Backend, TransportErrorOtherThanBusOffIsABusError) {
  make(false);
  configure_and_activate();
  robot::RobotCommand c = hold_command();
  // A frame the transport refuses as invalid stands in for an interface that went down: the
  // backend cannot tell them apart and must not call it a full queue.
  for (int k = 0; k < 300; ++k) {
    can::Frame f;
    f.id = 0x7F0;
    f.len = 0;
    (void)world->bus->a().send(f);  // fill the queue toward the motors
  }
  const RobotError e = arm->send(c);
  CHECK_EQUAL(RobotError::SendBlocked, e);
  CHECK(arm->fault() == H1Fault::TxFull);
}

TEST(H1Backend, SilentHandIsANamedError) {
  make();
  configure_and_activate();
  const robot::RobotCommand c = hold_command();
  for (int k = 0; k < 30; ++k) CHECK_EQUAL(RobotError::None, cycle(c));
  world->hand->silent = true;
  RobotError e = RobotError::None;
  for (int k = 0; k < 400 && e == RobotError::None; ++k) e = cycle(c);
  CHECK_EQUAL(RobotError::ReportTimeout, e);
  CHECK(arm->fault() == H1Fault::HandSilent);
}

TEST(H1Backend, CorruptHandRepliesAreANamedError) {
  make();
  configure_and_activate();
  const robot::RobotCommand c = hold_command();
  for (int k = 0; k < 30; ++k) CHECK_EQUAL(RobotError::None, cycle(c));
  RobotError e = RobotError::None;
  for (int k = 0; k < 400 && e == RobotError::None; ++k) {
    world->hand->corrupt_next_reply = true;
    e = cycle(c);
  }
  CHECK_EQUAL(RobotError::MalformedReply, e);
  CHECK(arm->fault() == H1Fault::HandCorrupt);
}

TEST(H1Backend, AHandErrorIsNamedAndClearedOnlyOnRequest) {
  make();
  configure_and_activate();
  const robot::RobotCommand c = hold_command();
  for (int k = 0; k < 30; ++k) CHECK_EQUAL(RobotError::None, cycle(c));
  world->hand->set_u8(inspire::reg::kError + 3, 0x02);  // index finger
  RobotError e = RobotError::None;
  for (int k = 0; k < 400 && e == RobotError::None; ++k) e = cycle(c);
  CHECK_EQUAL(RobotError::ControllerError, e);
  CHECK(arm->fault() == H1Fault::HandError);
  STRCMP_EQUAL("hand_error", h1_fault_name(arm->fault()));
  CHECK_EQUAL(3 << 8 | 0x02, state.robot_error);
  CHECK_EQUAL(RobotError::None, arm->safe_stop());
  // Recovery: reconnect, clear (an explicit request), and the hand reads clean again.
  CHECK(arm->reset().is_ok());
  CHECK(arm->configure().is_ok());
  CHECK(arm->clear_hand_errors().is_ok());
  for (int k = 0; k < 200; ++k) {
    world->tick();
    CHECK_EQUAL(RobotError::None, arm->poll(state));
  }
  CHECK_EQUAL(0, world->hand->u8(inspire::reg::kError + 3));
  CHECK(arm->hand().measurement().error_reads > 0);
  CHECK(arm->activate().is_ok());
}

TEST(H1Backend, ClearingHandErrorsNeedsAnInactiveBackend) {
  make();
  CHECK_FALSE(arm->clear_hand_errors().is_ok());
  configure_and_activate();
  CHECK_FALSE(arm->clear_hand_errors().is_ok());
}

TEST(H1Backend, TheHandsPortGoingAwayIsANamedErrorAndTheArmIsDamped) {
  make();
  configure_and_activate();
  const robot::RobotCommand c = hold_command();
  for (int k = 0; k < 30; ++k) CHECK_EQUAL(RobotError::None, cycle(c));
  // The adapter is unplugged: the far end of the line closes.
  ::close(world->watch_fd);
  world->watch_fd = -1;
  world->hand.reset();
  world->pty.close();
  RobotError e = RobotError::None;
  for (int k = 0; k < 400 && e == RobotError::None; ++k) {
    e = arm->send(c);
    if (e == RobotError::None) {
      world->advance(kNanosPerMilli);
      e = arm->poll(state);
    }
  }
  CHECK_EQUAL(RobotError::SocketError, e);
  CHECK(arm->fault() == H1Fault::HandPortLost);
  STRCMP_EQUAL("hand_port_lost", h1_fault_name(arm->fault()));
  world->tick();
  DOUBLES_EQUAL(0.0, world->motors->motor(0).last_command.kp, 1e-9);
}

TEST(H1Backend, SilentHandFailsConfigure) {
  make();
  world->hand->silent = true;
  CHECK_FALSE(arm->configure().is_ok());
  CHECK(arm->fault() == H1Fault::HandSilent);
  CHECK(arm->lifecycle() == Lifecycle::Unconfigured);
}

TEST(H1Backend, WrongStateAndMalformedCommandsAreRefused) {
  make(false);
  const robot::RobotCommand c = hold_command();
  CHECK_EQUAL(RobotError::WrongState, arm->send(c));
  CHECK_EQUAL(RobotError::WrongState, arm->poll(state));
  CHECK_FALSE(arm->activate().is_ok());
  CHECK(arm->lifecycle() == Lifecycle::Unconfigured);
  CHECK_TRUE(arm->configure().is_ok());
  CHECK_EQUAL(RobotError::WrongState, arm->send(c));
  CHECK_EQUAL(RobotError::WrongState, arm->safe_stop());
  for (std::size_t i = 0; i < 3; ++i) CHECK_FALSE(world->motors->motor(i).motor_mode);
  CHECK_TRUE(arm->activate().is_ok());
  robot::RobotCommand bad = c;
  bad.arm_count = 2;
  CHECK_EQUAL(RobotError::BadCommand, arm->send(bad));
  bad = c;
  bad.arm[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK_EQUAL(RobotError::BadCommand, arm->send(bad));
  CHECK(arm->lifecycle() == Lifecycle::Active);
  CHECK_EQUAL(RobotError::None, arm->safe_stop());
  CHECK(arm->lifecycle() == Lifecycle::Inactive);
}

TEST(H1Backend, CyclesDoNotAllocate) {
  make();
  configure_and_activate();
  const robot::RobotCommand c = hold_command();
  for (int k = 0; k < 20; ++k) CHECK_EQUAL(RobotError::None, cycle(c));
  std::uint64_t allocations = 0;
  {
    alloc::Scope scope;
    for (int k = 0; k < 200; ++k) {
      if (arm->send(c) != RobotError::None) break;
      world->tick();
      if (arm->poll(state) != RobotError::None) break;
    }
    allocations = scope.allocations();
  }
  CHECK_EQUAL(0u, allocations);
  CHECK(arm->lifecycle() == Lifecycle::Active);
}
