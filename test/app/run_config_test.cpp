// Run configurations: defaults, every shipped platform file, and error messages that name the
// file, the line, the key and the accepted values.

#include <string>

#include "app/run/run_config.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;

namespace {
// yaml-cpp allocates static state on first use; do it before CppUTest's leak accounting.
const bool kWarm = [] {
  app::RunConfig c = app::default_run_config();
  (void)app::parse_run_config("platform: warm\nloops: {rate_hz: 500}\n", "warm", c);
  (void)app::parse_run_config("a: [", "warm", c);
  return true;
}();

std::string error_of(const std::string& text) {
  app::RunConfig c = app::default_run_config();
  const Status s = app::parse_run_config(text, "test.yaml", c);
  CHECK_FALSE(s.is_ok());
  return s.message();
}

// A switch under loops: off by default, on when the key says true, and `bad` (neither true nor
// false) refused.
void check_loops_switch_is_off_unless_asked(const std::string& key, bool app::RunConfig::*field,
                                            const std::string& bad) {
  app::RunConfig c = app::default_run_config();
  CHECK_FALSE(c.*field);
  CHECK_TRUE(app::parse_run_config("loops: {" + key + ": true}\n", key + ".yaml", c).is_ok());
  CHECK_TRUE(c.*field);
  STRCMP_CONTAINS(("key 'loops." + key + "': must be true or false").c_str(),
                  error_of("loops: {" + key + ": " + bad + "}\n").c_str());
}
}  // namespace

TEST_GROUP(RunConfig){};

TEST(RunConfig, DefaultIsTheSimulatedXarmAbilityRig) {
  const app::RunConfig c = app::default_run_config();
  CHECK(app::validate(c).is_ok());
  CHECK(c.backend == app::BackendKind::xarm_mock);
  CHECK(c.mapping.mode == mapping::Mode::normal);
  CHECK(c.arm[0].end_effector == app::EndEffector::ability_hand);
  CHECK(c.hand_source == app::HandSource::scripted);
  DOUBLES_EQUAL(1000.0, c.rate_hz, 0.0);
}

TEST(RunConfig, EveryPlatformFileLoads) {
  const char* files[] = {"configs/xarm7_ability.yaml", "configs/xarm7_ability_mirror.yaml",
                         "configs/h1_inspire.yaml",    "configs/h1_inspire_mirror.yaml",
                         "configs/b1_z1.yaml",         "configs/franka_gripper_bimanual.yaml",
                         "configs/gr1_gripper.yaml",   "configs/single_arm_demo.yaml"};
  for (const char* f : files) {
    app::RunConfig c = app::default_run_config();
    const Status s = app::load_run_config(f, c);
    if (!s) FAIL(s.message().c_str());
    STRCMP_EQUAL(f, c.source.c_str());
  }
  app::RunConfig mirror = app::default_run_config();
  CHECK(app::load_run_config("configs/h1_inspire_mirror.yaml", mirror).is_ok());
  CHECK(mirror.mapping.mode == mapping::Mode::mirror);
  app::RunConfig b1 = app::default_run_config();
  CHECK(app::load_run_config("configs/b1_z1.yaml", b1).is_ok());
  CHECK(b1.base == app::BaseControl::hand_gestures);
  CHECK_FALSE(b1.arm[0].enabled);
}

TEST(RunConfig, UnknownKeyNamesFileLineKeyAndAcceptedKeys) {
  const std::string m = error_of("platform: x\nloops:\n  rate: 500\n");
  STRCMP_CONTAINS("test.yaml:3: key 'loops.rate': unknown key", m.c_str());
  STRCMP_CONTAINS("accepted: rate_hz, vision_rate_hz", m.c_str());
}

TEST(RunConfig, BadChoiceListsTheAcceptedValues) {
  const std::string m = error_of("robot:\n  backend: ur5\n");
  STRCMP_CONTAINS("test.yaml:2: key 'robot.backend': 'ur5' is not accepted", m.c_str());
  STRCMP_CONTAINS("xarm_mock, xarm, sim", m.c_str());
  const std::string e = error_of("robot:\n  left: {end_effector: claw}\n");
  STRCMP_CONTAINS("key 'robot.left.end_effector'", e.c_str());
  STRCMP_CONTAINS("none, gripper, ability_hand, inspire_hand", e.c_str());
}

TEST(RunConfig, OutOfRangeAndMalformedValues) {
  STRCMP_CONTAINS("key 'loops.rate_hz': must be in [1, 20000] (got 0)",
                  error_of("loops: {rate_hz: 0}\n").c_str());
  STRCMP_CONTAINS("key 'exo.left.enabled': must be true or false",
                  error_of("exo:\n  left: {enabled: maybe}\n").c_str());
  STRCMP_CONTAINS("key 'robot.left.base_position': must be a list of 3 numbers",
                  error_of("robot:\n  left: {base_position: [1, 2]}\n").c_str());
  STRCMP_CONTAINS("test.yaml:2:1:", error_of("loops: [\n").c_str());
  // Positions and angles beyond any bench: a typo or millimetres written as metres.
  STRCMP_CONTAINS(
      "key 'robot.left.base_position': each number must be within [-10, 10] (got 1e308)",
      error_of("robot:\n  left: {base_position: [0, 1e308, 0]}\n").c_str());
  STRCMP_CONTAINS("key 'robot.right.base_rpy': each number must be within [-12.5664, 12.5664]",
                  error_of("robot:\n  right: {base_rpy: [0, 0, 400]}\n").c_str());
  STRCMP_CONTAINS("key 'mapping.right.center': each number must be within [-10, 10] (got 350)",
                  error_of("mapping:\n  right: {center: [350, 0, 200]}\n").c_str());
  STRCMP_CONTAINS("key 'loops.command_rate_hz': must be in [30, 20000] (got 5)",
                  error_of("loops: {command_rate_hz: 5}\n").c_str());
  STRCMP_CONTAINS("key 'loops.command_rate_hz': must not exceed rate_hz",
                  error_of("loops: {rate_hz: 100, command_rate_hz: 200}\n").c_str());
  STRCMP_CONTAINS("key 'loops.thread_plan'", error_of("loops: {thread_plan: fast}\n").c_str());
  STRCMP_CONTAINS("planned, flat", error_of("loops: {thread_plan: fast}\n").c_str());
}

TEST(RunConfig, TheThreadPlanIsPlannedUnlessAskedFlat) {
  app::RunConfig c = app::default_run_config();
  CHECK_FALSE(c.flat_thread_plan);
  CHECK_TRUE(app::parse_run_config("loops: {thread_plan: flat}\n", "flat.yaml", c).is_ok());
  CHECK_TRUE(c.flat_thread_plan);
  CHECK_TRUE(app::parse_run_config("loops: {thread_plan: planned}\n", "p.yaml", c).is_ok());
  CHECK_FALSE(c.flat_thread_plan);
}

TEST(RunConfig, VisionLoopsPollTwiceACameraPeriodUnlessToldOtherwise) {
  app::RunConfig c = app::default_run_config();
  CHECK_EQUAL(2, c.vision_polls);
  CHECK_TRUE(app::parse_run_config("loops: {vision_polls: 1}\n", "p.yaml", c).is_ok());
  CHECK_EQUAL(1, c.vision_polls);
  STRCMP_CONTAINS("key 'loops.vision_polls': must be in [1, 16] (got 0)",
                  error_of("loops: {vision_polls: 0}\n").c_str());
  STRCMP_CONTAINS("key 'loops.vision_polls'", error_of("loops: {vision_polls: 1.5}\n").c_str());
}

TEST(RunConfig, TheQuietCpuChoiceIsOffUnlessAsked) {
  check_loops_switch_is_off_unless_asked("quiet_cpu", &app::RunConfig::quiet_cpu, "0");
}

TEST(RunConfig, MemoryIsLockedOnlyWhenAsked) {
  check_loops_switch_is_off_unless_asked("lock_memory", &app::RunConfig::lock_memory, "1");
}

TEST(RunConfig, CrossKeyRules) {
  STRCMP_CONTAINS("drives robot.left", error_of("robot:\n  left: {enabled: false}\n").c_str());
  STRCMP_CONTAINS("mapping: mapping key 'left.",
                  error_of("mapping:\n  left: {radius: 0.001}\n").c_str());
  STRCMP_CONTAINS("key 'hand.source': video needs a video: hand.video",
                  error_of("hand: {source: video}\n").c_str());
}

TEST(RunConfig, RecordKeysSetTheCameraFramesOfTheEpisodes) {
  app::RunConfig c = app::default_run_config();
  CHECK_EQUAL(640, c.record.image_width);  // ACT/ALOHA's 480 x 640, JPEG quality 90
  CHECK_EQUAL(480, c.record.image_height);
  CHECK_EQUAL(90, c.record.jpeg_quality);
  const Status s = app::parse_run_config(
      "record:\n  image_width: 320\n  image_height: 240\n  jpeg_quality: 0\n", "r.yaml", c);
  if (!s) FAIL(s.message().c_str());
  CHECK_EQUAL(320, c.record.image_width);
  CHECK_EQUAL(240, c.record.image_height);
  CHECK_EQUAL(0, c.record.jpeg_quality);
  STRCMP_CONTAINS("key 'record.image_width': must be in [8, 640] (got 1280)",
                  error_of("record:\n  image_width: 1280\n").c_str());
  STRCMP_CONTAINS("key 'record.jpeg_quality': must be in [0, 100]",
                  error_of("record:\n  jpeg_quality: 101\n").c_str());
  STRCMP_CONTAINS("key 'record.fps': unknown key", error_of("record:\n  fps: 30\n").c_str());
}
