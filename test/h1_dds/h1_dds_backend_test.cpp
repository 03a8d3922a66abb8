// The h1_dds backend against `ace emu h1`'s simulation over Cyclone DDS on loopback: safe enable,
// the blend weight's ramps, tracking, the CRC on every command, the hands' mapping, and one test
// per fault (silent, stale, corrupt state).

#include "hal/h1_dds/h1_dds_arm.hpp"

#include "test/common/skip.hpp"
#include "test/h1_dds/h1_dds_world.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;
using namespace ace::h1dds;
using namespace ace::h1dds::test;
using robot::RobotError;

namespace {
struct Rig {
  SimThread sim;
  std::shared_ptr<H1DdsLink> link;
  std::unique_ptr<H1DdsArm> left, right;
  Status start(bool hands) {
    if (Status s = sim.start(hands); !s) return s;
    link = std::make_shared<H1DdsLink>(fast_config(hands));
    left = std::make_unique<H1DdsArm>(link, 0);
    right = std::make_unique<H1DdsArm>(link, 1);
    if (Status s = left->configure(); !s) return s;
    return right->configure();
  }
  ~Rig() {
    left.reset();
    right.reset();
    link.reset();
    sim.stop();
  }
};

robot::RobotCommand command_from(const robot::RobotState& s) {
  robot::RobotCommand c;
  c.stamp = monotonic_now();
  c.arm_count = s.arm_count;
  c.hand_count = s.hand_count;
  c.arm = s.arm;
  c.hand = s.hand;
  return c;
}
}  // namespace

TEST_GROUP(H1DdsBackend){};

TEST(H1DdsBackend, EnableRampsTheWeightUpTracksAndStopRampsItDown) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  Rig rig;
  rig.sim.with([](H1Sim& s) {
    s.set_pose(12, 0.1);   // right shoulder pitch
    s.set_pose(16, -0.2);  // left shoulder pitch
    return 0;
  });
  const Status s = rig.start(false);
  if (!s) FAIL(s.message().c_str());
  robot::RobotState right;
  CHECK(rig.right->poll(right) == RobotError::None);
  LONGS_EQUAL(4, right.arm_count);
  DOUBLES_EQUAL(0.1, right.arm[0], 1e-3);
  // Nothing is published before an arm is enabled: the robot's controller has the arms.
  CHECK_FALSE(rig.sim.with([](H1Sim& x) { return x.arm_sdk_heard(); }));

  CHECK(rig.right->activate().is_ok());
  robot::RobotCommand c = command_from(right);
  c.arm[0] = 0.4;
  // The weight climbs over ramp_up_s (0.2 s), never in one step.
  double previous = 0.0, largest_step = 0.0;
  CHECK(eventually(1000, [&] {
    c.stamp = monotonic_now();
    (void)rig.right->send(c);
    const double w = rig.sim.with([](H1Sim& x) { return x.weight(); });
    largest_step = std::max(largest_step, w - previous);
    previous = w;
    return w >= 1.0;
  }));
  CHECK(largest_step < 0.2);
  // Full authority: the shoulder goes to the target (PD, no gravity in the simulation).
  CHECK(eventually(2000, [&] {
    c.stamp = monotonic_now();
    (void)rig.right->send(c);
    return std::abs(rig.sim.with([](H1Sim& x) { return x.q(12); }) - 0.4) < 0.01;
  }));
  // The inactive left arm is held where it was; every command carried a correct CRC.
  DOUBLES_EQUAL(-0.2, rig.sim.with([](H1Sim& x) { return x.q(16); }), 0.01);
  const H1SimCounters k = rig.sim.with([](H1Sim& x) { return x.counters(); });
  CHECK(k.arm_sdk > 50);
  CHECK_EQUAL(0u, k.bad_crc);
  CHECK(rig.sim.with([](H1Sim& x) { return x.last_arm_sdk().head[0] == 0xFE; }));

  // Stop: the weight goes down the ramp and ends at 0 (the robot's controller takes over).
  CHECK(rig.right->safe_stop() == RobotError::None);
  sleep_ms(50);
  const double mid = rig.sim.with([](H1Sim& x) { return x.weight(); });
  CHECK(mid > 0.0 && mid < 1.0);
  CHECK(eventually(1000, [&] { return rig.sim.with([](H1Sim& x) { return x.weight(); }) == 0.0; }));
}

TEST(H1DdsBackend, SilentStateIsALostLink) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  Rig rig;
  const Status s = rig.start(false);
  if (!s) FAIL(s.message().c_str());
  robot::RobotState st;
  CHECK(rig.right->poll(st) == RobotError::None);
  rig.sim.sim().set_silent(true);
  CHECK(eventually(1000, [&] { return rig.right->poll(st) == RobotError::ReportTimeout; }));
  CHECK(rig.link->fault() == H1DdsFault::StateSilent);
  STRCMP_EQUAL("h1_state_silent", h1_dds_fault_name(rig.link->fault()));
}

TEST(H1DdsBackend, FrozenTickIsStaleState) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  Rig rig;
  const Status s = rig.start(false);
  if (!s) FAIL(s.message().c_str());
  robot::RobotState st;
  rig.sim.sim().set_stale(true);
  CHECK(eventually(1000, [&] { return rig.left->poll(st) == RobotError::ReportTimeout; }));
  CHECK(rig.link->fault() == H1DdsFault::StateStale);
}

TEST(H1DdsBackend, StatesWithABadCrcAreRejectedThenAFault) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  Rig rig;
  const Status s = rig.start(false);
  if (!s) FAIL(s.message().c_str());
  robot::RobotState st;
  rig.sim.sim().set_bad_crc(true);
  CHECK(eventually(1000, [&] { return rig.left->poll(st) == RobotError::MalformedReport; }));
  CHECK(rig.link->fault() == H1DdsFault::StateCorrupt);
}

TEST(H1DdsBackend, HandTargetsReachTheServiceMappedAndOrdered) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  Rig rig;
  const Status s = rig.start(true);
  if (!s) FAIL(s.message().c_str());
  robot::RobotState left;
  CHECK(rig.left->poll(left) == RobotError::None);
  LONGS_EQUAL(6, left.hand_count);
  // The simulated hand starts open: service 1.0 is angle 0 for the fingers, -0.1 rotation.
  DOUBLES_EQUAL(0.0, left.hand[2], 1e-6);
  DOUBLES_EQUAL(-0.1, left.hand[0], 1e-6);
  CHECK(rig.left->activate().is_ok());
  robot::RobotCommand c = command_from(left);
  c.hand[5] = 0.85;  // left pinky half closed -> entry 6 at 0.5
  c.hand[1] = 0.5;   // left thumb bend closed -> entry 10 at 0.0
  CHECK(eventually(2000, [&] {
    c.stamp = monotonic_now();
    (void)rig.left->send(c);
    return rig.sim.with(
        [](H1Sim& x) { return std::abs(x.hand(6) - 0.5) < 1e-3 && std::abs(x.hand(10)) < 1e-3; });
  }));
  // The right hand (not enabled) is left where it was: open.
  DOUBLES_EQUAL(1.0, rig.sim.with([](H1Sim& x) { return x.hand(0); }), 1e-9);
}

// A robot that publishes its state but has no subscriber on the command topic (another mode,
// another firmware) is refused at start: commands into nothing would leave the arms unmoved
// while the tracking-error rule waits for them to follow.
TEST(H1DdsBackend, ARobotThatDoesNotListenForCommandsIsRefusedAtStart) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  SimThread sim;
  if (const Status s = sim.start(false); !s) FAIL(s.message().c_str());
  H1DdsConfig c = fast_config(false);
  c.command_topic = "rt/arm_sdk_unheard";
  c.setup_timeout = 300 * kNanosPerMilli;
  H1DdsLink link(c);
  const Status s = link.start();
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("h1_dds: nobody subscribes to rt/arm_sdk_unheard", s.message().c_str());
  CHECK_FALSE(link.is_open());
  sim.stop();
}
