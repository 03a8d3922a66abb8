// Safety end to end: faults injected through the servo-bus emulator, the hand stage, the xArm
// mock and the simulated arm, checked on the command stream the robot actually receives.

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "app/run/pipeline.hpp"
#include "app/run/record_bridge.hpp"
#include "test/app/run_child.hpp"
#include "test/common/owned_pipeline.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace ace;

namespace {

using ace::app_test::sleep_ms;

// The simulated rig on the kinematic arm, every command sent (1 kHz), short hold and ramp.
app::RunConfig fast_rig(app::BackendKind backend = app::BackendKind::sim) {
  app::RunConfig c = app::default_run_config();
  c.backend = backend;
  c.command_rate_hz = backend == app::BackendKind::sim ? 1000.0 : 250.0;
  c.mapping.hold_cycles = 50;
  c.mapping.ramp_cycles = 50;
  c.telemetry_file.clear();
  return c;
}

struct Rig {
  test_support::OwnedPipeline p;
  void start(const app::RunConfig& c) {
    const Status b = p->build(c);
    if (!b) FAIL(b.message().c_str());
    const Status s = p->start();
    if (!s) FAIL(s.message().c_str());
    p->request_start();
  }
  // Waits until the mapping tracks and commands flow.
  void wait_tracking() {
    for (int i = 0; i < 400 && !(p->motion().started() && p->sim_arm(1)->commands() > 200); ++i) {
      sleep_ms(5);
    }
    CHECK(p->motion().started());
  }
};

// Both read the log while the pipeline may still run: one count, taken once, names the entries.
double max_arm_step(const app::LoggedBackend& sim, std::size_t from, std::size_t n) {
  const std::uint64_t newest = sim.commands() - 1;
  double m = 0;
  for (std::size_t i = from; i + 1 < from + n; ++i) {
    const auto& a = sim.at(newest - i).command;
    const auto& b = sim.at(newest - i - 1).command;
    for (std::size_t j = 0; j < a.arm_count; ++j) m = std::max(m, std::fabs(a.arm[j] - b.arm[j]));
  }
  return m;
}

double max_hand_step(const app::LoggedBackend& sim, std::size_t from, std::size_t n) {
  const std::uint64_t newest = sim.commands() - 1;
  double m = 0;
  for (std::size_t i = from; i + 1 < from + n; ++i) {
    const auto& a = sim.at(newest - i).command;
    const auto& b = sim.at(newest - i - 1).command;
    for (std::size_t j = 0; j < a.hand_count; ++j)
      m = std::max(m, std::fabs(a.hand[j] - b.hand[j]));
  }
  return m;
}

// The socket path (xArm backend and mock, a dropped connection) allocates process-wide state on
// first use; run it once before CppUTest's leak accounting.
const bool kXarmWarm = [] {
  app::Pipeline p;
  if (!p.build(fast_rig(app::BackendKind::xarm_mock)).is_ok() || !p.start().is_ok()) return false;
  for (int i = 0; i < 200 && p.robot_stage(1)->sent() < 10; ++i) sleep_ms(5);
  p.xarm_mock(1)->drop_connections();
  for (int i = 0; i < 200 && !p.failed(); ++i) sleep_ms(5);
  (void)p.failure();
  p.stop();
  return true;
}();

}  // namespace

// The emulators and mocks allocate on their own threads: the rig's pipeline is the group's
// (test/common/owned_pipeline.hpp), begun in setup and stopped in teardown even when a check
// failed midway.
TEST_GROUP(SafetyE2E) {
  Rig rig;
  void setup() override {
    rig.p.begin();
  }
  void teardown() override {
    rig.p.end();
  }
};

TEST(SafetyE2E, StaleExoskeletonDataHoldsTheArm) {
  rig.start(fast_rig());
  rig.wait_tracking();
  sleep_ms(300);
  const app::LoggedBackend& sim = *rig.p->sim_arm(1);
  CHECK(max_arm_step(sim, 0, 100) > 1e-6);  // moving with the operator before the fault
  const Nanos fault = monotonic_now();
  rig.p->exo_emulator(1)->drop_replies(1000000);
  sleep_ms(1200);
  rig.p->stop();
  // The watchdog (50 ms) held the arm, decelerating within the acceleration limit (about 80
  // commands; longer in wall time when a loaded machine slows the loop): every command received
  // from 700 ms after the fault on is the same, at rest.
  std::size_t n = 0;
  while (n + 1 < std::min<std::uint64_t>(sim.commands(), app::LoggedBackend::kLog) &&
         sim.recent(n + 1).received > fault + 700 * kNanosPerMilli) {
    ++n;
  }
  CHECK(n >= 5);
  DOUBLES_EQUAL(0.0, max_arm_step(sim, 0, n), 0.0);
  CHECK(rig.p->faults().latched(app::AppFault::ExoStale));
  CHECK(rig.p->faults().latched(app::AppFault::WatchdogHold));
  CHECK_FALSE(rig.p->faults().latched(app::AppFault::RobotLinkLost));
  LONGS_EQUAL(0, rig.p->allocations_after_start());
}

TEST(SafetyE2E, LostHandHoldsTheHandWhileTheArmContinues) {
  rig.start(fast_rig());
  rig.wait_tracking();
  sleep_ms(500);
  const app::LoggedBackend& sim = *rig.p->sim_arm(1);
  const Nanos lost = monotonic_now();
  rig.p->hand_stage(1)->set_hand_visible(false);
  sleep_ms(800);
  rig.p->stop();
  // From 300 ms after the loss (hand_stale_after 250 ms): the hand's targets do not change, the
  // arm keeps following the exoskeleton.
  std::size_t n = 0;
  while (n + 1 < std::min<std::uint64_t>(sim.commands(), app::LoggedBackend::kLog) &&
         sim.recent(n + 1).received > lost + 300 * kNanosPerMilli) {
    ++n;
  }
  CHECK(n >= 20);
  CHECK(sim.recent(0).command.hand_count == 6);
  DOUBLES_EQUAL(0.0, max_hand_step(sim, 0, n), 0.0);
  CHECK(max_arm_step(sim, 0, n) > 1e-5);
  CHECK(rig.p->faults().latched(app::AppFault::HandLost));
  LONGS_EQUAL(0, rig.p->allocations_after_start());
}

// The scripted hand is a simulated component: neither the start (the control loop runs before
// the vision loop's first message) nor a late vision loop may call it lost. With the staleness
// limit at 1 ms every scripted message (30 Hz) would be stale by the time the control loop reads
// it; the hand must still drive the robot hand and raise no hand_lost, until it is hidden.
TEST(SafetyE2E, AScriptedHandIsNeverLostOnlyHidden) {
  app::RunConfig c = fast_rig();
  c.hand_stale_after_ms = 1.0;
  c.script_phase_s = 0.3;  // a new pose every 0.3 s
  rig.start(c);
  rig.wait_tracking();
  sleep_ms(600);
  const app::LoggedBackend& sim = *rig.p->sim_arm(1);
  const bool lost_while_shown = rig.p->faults().latched(app::AppFault::HandLost);
  // The scripted hand goes through its poses, so the hand targets change.
  const double hand_moved = max_hand_step(sim, 0, 500);
  rig.p->hand_stage(1)->set_hand_visible(false);
  for (int i = 0; i < 100 && !rig.p->faults().latched(app::AppFault::HandLost); ++i) sleep_ms(5);
  rig.p->stop();
  CHECK_FALSE(lost_while_shown);
  CHECK(hand_moved > 1e-4);
  CHECK(rig.p->faults().latched(app::AppFault::HandLost));
  LONGS_EQUAL(0, rig.p->allocations_after_start());
}

TEST(SafetyE2E, EStopStopsTheRobotAndBlocksCommands) {
  rig.start(fast_rig());
  rig.wait_tracking();
  const app::LoggedBackend& sim = *rig.p->sim_arm(1);
  rig.p->trigger_estop();
  sleep_ms(100);
  const std::uint64_t after = sim.commands();
  const std::uint64_t stops = sim.stops();
  sleep_ms(300);
  const std::uint64_t later = sim.commands();
  rig.p->stop();
  LONGS_EQUAL(after, later);  // nothing reached the robot after the stop
  CHECK(stops >= 1);
  CHECK(rig.p->robot_stage(0)->stopped());
  CHECK(rig.p->faults().latched(app::AppFault::EStop));
}

TEST(SafetyE2E, LostSimLinkStopsWithAClearMessage) {
  rig.start(fast_rig());
  rig.wait_tracking();
  rig.p->sim_arm(0)->cut_link(true);
  for (int i = 0; i < 100 && !rig.p->failed(); ++i) sleep_ms(5);
  CHECK(rig.p->failed());
  STRCMP_CONTAINS("robot link lost on the left arm: peer_closed", rig.p->failure().c_str());
  STRCMP_CONTAINS("the robot was stopped", rig.p->failure().c_str());
  rig.p->stop();
  CHECK(rig.p->faults().latched(app::AppFault::RobotLinkLost));
}

TEST(SafetyE2E, XarmMockDroppingTheConnectionStopsTheRun) {
  app::RunConfig c = fast_rig(app::BackendKind::xarm_mock);
  rig.start(c);
  for (int i = 0; i < 400 && rig.p->robot_stage(1)->sent() < 50; ++i) sleep_ms(5);
  CHECK(rig.p->robot_stage(1)->sent() >= 50);
  CHECK(rig.p->xarm_mock(1)->snapshot().servo_commands > 0);
  rig.p->xarm_mock(1)->drop_connections();
  for (int i = 0; i < 200 && !rig.p->failed(); ++i) sleep_ms(5);
  CHECK(rig.p->failed());
  STRCMP_CONTAINS("robot link lost on the right arm", rig.p->failure().c_str());
  rig.p->stop();
}

TEST(SafetyE2E, MappingOutsideTheSafetySphereIsClamped) {
  app::RunConfig c = fast_rig();
  // A small sphere and a large scale: the operator's motion leaves it all the time.
  for (auto* a : {&c.mapping.left, &c.mapping.right}) {
    a->workspace_center = a->initial_position;
    a->workspace_radius = 0.05;
    a->position_scale.setConstant(6.0);
  }
  CHECK(rig.p->build(c).is_ok());
  app::SentCommandRing& ring = rig.p->enable_recording();
  CHECK(rig.p->start().is_ok());
  rig.p->request_start();
  const Eigen::Matrix3d q = c.mapping.robot_from_target;
  const Eigen::Vector3d centre = c.mapping.right.workspace_center;
  int checked = 0, flagged = 0;
  double worst = 0;
  const Nanos end = monotonic_now() + 1500 * kNanosPerMilli;
  while (monotonic_now() < end) {
    app::SentCommandMsg m;
    while (ring.try_pop(m)) {
      const app::ArmCommand& a = m.payload.requested;
      if (m.payload.arm != 1 || a.ik_unreachable || !rig.p->motion().started()) continue;
      Eigen::Isometry3d local;
      CHECK(rig.p->solver(1)->fk(a.command.arm.data(), local));
      const Eigen::Vector3d robot = local.translation() + c.arm[1].base_position;
      const Eigen::Vector3d target = q.transpose() * robot;
      worst = std::max(worst, (target - centre).norm());
      ++checked;
      flagged += a.outside_sphere ? 1 : 0;
    }
    sleep_ms(5);
  }
  rig.p->stop();
  CHECK(checked > 200);
  CHECK(flagged > 0);
  // The IK's own tolerance (unreachable_m 1 cm) on top of the 5 cm sphere.
  CHECK(worst <= 0.05 + 0.01);
  CHECK(rig.p->faults().latched(app::AppFault::SphereClamped));
}

TEST_GROUP(PlatformConfigs){
    // The emulators and mocks allocate on their own threads while CppUTest switches its
    // per-test accounting; their memory is checked by their own suites, so these whole-pipeline
    // tests run with plain new/delete. Allocations on the loop threads are still counted by the
    // pipeline's guard (allocations_after_start).
    void setup() override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

// Every shipped platform runs on its mock or simulated backend: commands reach every enabled
// arm, no ring drops, no allocation after start, no lost link.
TEST(PlatformConfigs, EveryConfigRunsOnItsMockOrSim) {
  const char* files[] = {"configs/xarm7_ability.yaml", "configs/xarm7_ability_mirror.yaml",
                         "configs/h1_inspire.yaml",    "configs/h1_inspire_mirror.yaml",
                         "configs/b1_z1.yaml",         "configs/franka_gripper_bimanual.yaml",
                         "configs/gr1_gripper.yaml",   "configs/single_arm_demo.yaml"};
  for (const char* f : files) {
    app::RunConfig c = app::default_run_config();
    const Status l = app::load_run_config(f, c);
    if (!l) FAIL(l.message().c_str());
    c.telemetry_file.clear();
    app::Pipeline p;
    const Status b = p.build(c);
    if (!b) FAIL((std::string(f) + ": " + b.message()).c_str());
    const Status s = p.start();
    if (!s) FAIL((std::string(f) + ": " + s.message()).c_str());
    p.request_start();
    sleep_ms(600);
    p.stop();
    for (int r = 0; r < 2; ++r) {
      if (!c.arm[r].enabled) continue;
      if (p.robot_stage(r)->sent() == 0) FAIL((std::string(f) + ": no command sent").c_str());
    }
    CHECK_FALSE(p.failed());
    LONGS_EQUAL(0, p.ring_drops());
    LONGS_EQUAL(0, p.allocations_after_start());
  }
}

TEST_GROUP(Recording){void setup()
                          override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

// Episodes need HDF5 (absent from the cross sysroot).
#if __has_include(<hdf5.h>)
TEST(Recording, SentCommandsBecomeAnEpisode) {
  const std::string dir = "/tmp/ace-run-record-test-" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  app::Pipeline p;
  CHECK(p.build(fast_rig()).is_ok());
  app::RecordBridge bridge;
  app::TapOutputs tap;
  const Status s = bridge.start(p, {dir, "", "", ""}, tap);
  if (!s) FAIL(s.message().c_str());
  CHECK(p.enable_tap(tap).is_ok());
  CHECK(p.start().is_ok());
  bridge.episodes().start();
  sleep_ms(500);
  p.stop();
  CHECK(bridge.stop().is_ok());
  CHECK(bridge.control_rows() > 50);
  // One record per command of the right arm.
  CHECK(bridge.control_rows() <= p.robot_stage(1)->sent());
  LONGS_EQUAL(0, p.ring_drops());
  LONGS_EQUAL(0, p.allocations_after_start());
  CHECK(std::filesystem::exists(dir + "/episode_0.hdf5"));
  std::filesystem::remove_all(dir);
}
#endif
