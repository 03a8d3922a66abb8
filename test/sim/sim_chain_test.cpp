// The simulated robot behind the command safety chain, as `ace run` drives it: safe enable,
// streaming with the watchdog's hold, e-stop through safe_stop, and a fresh enable afterwards.

#include <cmath>
#include <memory>

#include "hal/robot/command_chain.hpp"
#include "hal/sim/sim_backend.hpp"
#include "test/sim/sim_test_util.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;
using namespace ace::sim;
using robot::ChainAction;
using robot::ChainReason;
using robot::RobotCommand;
using robot::RobotError;
using robot::RobotState;

namespace {
constexpr Nanos kPeriod = 10 * kNanosPerMilli;  // a 100 Hz teleoperation loop
}

TEST_GROUP(SimBehindTheChain) {
  ManualClock clock{1'000 * kNanosPerSecond};
  std::unique_ptr<SimBackend> sim;
  std::unique_ptr<robot::CommandChain> chain;
  RobotState state;

  void setup() override {
    sim = std::make_unique<SimBackend>(test::franka_config(clock));
    CHECK_TRUE(sim->configure().is_ok());
    robot::ChainConfig cc;
    cc.arm_count = static_cast<std::uint8_t>(sim->arm_joints());
    cc.hand_count = static_cast<std::uint8_t>(sim->hand_joints());
    for (std::size_t i = 0; i < cc.arm_count; ++i) {
      cc.arm[i] = sim->limits()[i];
      cc.arm[i].max_velocity = 1.0;  // slower than the robot, as for a first session
    }
    for (std::size_t i = 0; i < cc.hand_count; ++i) cc.hand[i] = sim->limits()[cc.arm_count + i];
    cc.period_s = 0.01;
    cc.watchdog_timeout = 50 * kNanosPerMilli;
    cc.enable_threshold = 0.05;
    chain = std::make_unique<robot::CommandChain>();
    CHECK_TRUE(chain->configure(cc).is_ok());
    CHECK_TRUE(sim->activate().is_ok());
    CHECK_EQUAL(static_cast<int>(RobotError::None), static_cast<int>(sim->poll(state)));
  }
  void teardown() override {
    chain.reset();
    sim.reset();
  }
  RobotCommand operator_at(double j1) {
    RobotCommand c;
    c.stamp = clock.now();
    c.arm_count = state.arm_count;
    c.hand_count = state.hand_count;
    c.arm = state.arm;
    c.arm[0] = j1;
    c.hand[0] = 1.0;
    return c;
  }
};

TEST(SimBehindTheChain, EnableRefusesAFarOperatorAndStreamsFromTheMeasuredPose) {
  RobotCommand out;
  auto r = chain->enable(state, operator_at(0.4), clock.now(), out);
  CHECK(r.action == ChainAction::Block);
  CHECK_TRUE(robot::has_reason(r.reasons, ChainReason::EnableTooFar));
  r = chain->enable(state, operator_at(0.02), clock.now(), out);
  CHECK(r.action == ChainAction::Send);
  CHECK_EQUAL(static_cast<int>(RobotError::None), static_cast<int>(sim->send(out)));
  // The operator moves to 0.5 rad; the chain's 1 rad/s reaches it in about 0.5 s.
  for (int k = 0; k < 100; ++k) {
    clock.advance(kPeriod);
    CHECK_EQUAL(static_cast<int>(RobotError::None), static_cast<int>(sim->poll(state)));
    RobotCommand latest = operator_at(0.5);
    r = chain->step(latest, clock.now(), out);
    CHECK(r.action == ChainAction::Send);
    CHECK_EQUAL(static_cast<int>(RobotError::None), static_cast<int>(sim->send(out)));
  }
  DOUBLES_EQUAL(0.5, state.arm[0], 0.02);
}

TEST(SimBehindTheChain, StaleOperatorHoldsAndEStopStopsTheSim) {
  RobotCommand out;
  CHECK(chain->enable(state, operator_at(0.0), clock.now(), out).action == ChainAction::Send);
  CHECK_EQUAL(static_cast<int>(RobotError::None), static_cast<int>(sim->send(out)));
  const RobotCommand last = operator_at(0.3);  // then the operator's stream stops
  robot::ChainResult r;
  for (int k = 0; k < 50; ++k) {
    clock.advance(kPeriod);
    (void)sim->poll(state);
    r = chain->step(last, clock.now(), out);
    CHECK(r.action == ChainAction::Send);
    CHECK_EQUAL(static_cast<int>(RobotError::None), static_cast<int>(sim->send(out)));
  }
  CHECK_TRUE(robot::has_reason(r.reasons, ChainReason::WatchdogHold));
  CHECK(state.arm[0] < 0.3);  // held before reaching the stale target
  chain->trigger_estop();
  clock.advance(kPeriod);
  r = chain->step(last, clock.now(), out);
  CHECK(r.action == ChainAction::Stop);
  CHECK_EQUAL(static_cast<int>(RobotError::None), static_cast<int>(sim->safe_stop()));
  CHECK_EQUAL(static_cast<int>(robot::Lifecycle::Inactive), static_cast<int>(sim->lifecycle()));
  clock.advance(kPeriod);
  CHECK(chain->step(last, clock.now(), out).action == ChainAction::Block);
  CHECK_EQUAL(static_cast<int>(RobotError::WrongState), static_cast<int>(sim->send(out)));
}
