// What the operator is told, as text: the mode switch refused for the reason that holds (no
// robot arm for it, no contact points), the summary's mode after a switch and how tracking
// started, the e-stop's answer to s, and a live status line that never keeps the tail of a
// longer one.

#include <stdio.h>

#include <memory>
#include <string>

#include "app/run/pipeline.hpp"
#include "test/app/run_child.hpp"
#include "test/common/owned_pipeline.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace ace;

namespace {

std::string summary_of(app::Pipeline& p) {
  char* text = nullptr;
  std::size_t size = 0;
  FILE* f = open_memstream(&text, &size);
  p.print_summary(f);
  std::fclose(f);
  std::string out(text, size);
  free(text);
  return out;
}

}  // namespace

// Whole-pipeline tests: the pipeline is the group's (test/common/owned_pipeline.hpp).
TEST_GROUP(OperatorText) {
  test_support::OwnedPipeline p;
  void setup() override {
    p.begin();
  }
  void teardown() override {
    p.end();
  }
};

TEST(OperatorText, AOneArmRigRefusesMirrorForWantOfTheArm) {
  app::RunConfig c = app::default_run_config();
  const Status l = app::load_run_config("configs/single_arm_demo.yaml", c);
  CHECK_TEXT(l.is_ok(), l.message().c_str());
  c.telemetry_file.clear();
  const Status b = p->build(c);
  CHECK_TEXT(b.is_ok(), b.message().c_str());
  const Status s = p->motion().request_mode(mapping::Mode::mirror);
  STRCMP_CONTAINS("mode mirror: there is no left robot arm", s.message().c_str());
  CHECK_TRUE(s.message().find("wrist_init_pos") == std::string::npos);
}

TEST(OperatorText, BimanualWithoutContactPointsIsRefused) {
  app::RunConfig c = app::default_run_config();
  for (mapping::ArmMappingConfig* a : {&c.mapping.left, &c.mapping.right}) {
    a->contact_operator_point.setZero();
    a->contact_target_point.setZero();
  }
  c.telemetry_file.clear();
  const Status b = p->build(c);
  CHECK_TEXT(b.is_ok(), b.message().c_str());
  const Status s = p->motion().request_mode(mapping::Mode::bimanual);
  STRCMP_CONTAINS("mode bimanual: this configuration sets no contact points", s.message().c_str());
}

TEST(OperatorText, TheSummaryTellsTheModeAtTheEndAndHowTrackingStarted) {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.telemetry_file.clear();
  CHECK_TRUE(p->build(c).is_ok());
  // The summary reads the loops' counters, so it is taken while no loop runs.
  std::string before = summary_of(*p);
  STRCMP_CONTAINS("mode normal)", before.c_str());
  STRCMP_CONTAINS("start: not started", before.c_str());
  CHECK_TRUE(p->start().is_ok());
  p->request_start();
  CHECK_TRUE(p->motion().request_mode(mapping::Mode::mirror).is_ok());
  for (int i = 0;
       i < 100 && (!p->motion().started() || p->motion().mode() != mapping::Mode::mirror); ++i) {
    app_test::sleep_ms(20);
  }
  p->stop();
  const std::string after = summary_of(*p);
  STRCMP_CONTAINS("mode mirror, started in normal)", after.c_str());
  STRCMP_CONTAINS("start: on request (s key, --no-gesture or gRPC)", after.c_str());
}

TEST(OperatorText, AfterTheEStopTheSKeySaysItHoldsAndTheLineIsErased) {
  app_test::RunChild child;
  CHECK_TRUE(child.start({"--duration", "20", "--telemetry", ""}, true));
  CHECK_TRUE(child.wait_for("running", 20));
  CHECK_TRUE(child.wait_for("faults:", 10));
  child.type('e');
  CHECK_TRUE(child.wait_for("EMERGENCY STOP", 10));
  child.type('s');
  const bool said = child.wait_for("the emergency stop holds until ace run is restarted", 10);
  child.signal(SIGINT);
  child.wait_exit(20);
  if (!said) FAIL(child.output().c_str());
  // Every redraw erases the rest of the line.
  CHECK_TRUE(child.output().find("\033[K") != std::string::npos);
}

TEST(OperatorText, ExoFaultsNameTheirArmAndAreCounted) {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.telemetry_file.clear();
  CHECK_TRUE(p->build(c).is_ok());
  CHECK_TRUE(p->start().is_ok());
  dxl::Emulator::Periodic faults;
  faults.corrupt_every = 20;  // every 20th reply of the right arm's bus arrives corrupted
  p->exo_emulator(1)->set_periodic_faults(faults);
  app_test::sleep_ms(600);
  char line[1024];
  p->format_status(line, sizeof line, 0.6);
  p->stop();
  const app::ExoStage::Counts right = p->exo_stage(1)->counts();
  const app::ExoStage::Counts left = p->exo_stage(0)->counts();
  const std::uint64_t cycles = p->exo_stage(1)->bus().stats().cycles;
  CHECK_TRUE(right.crc_errors > 0);
  CHECK_TRUE(right.crc_errors <= cycles / 20 + 2);
  LONGS_EQUAL(0, left.crc_errors);
  STRCMP_CONTAINS(" | exo right: ", line);
  // The left arm's entry, if any, counts no CRC error.
  const std::string shown(line);
  const std::size_t l = shown.find("exo left: ");
  if (l != std::string::npos) STRCMP_CONTAINS("exo left: 0 crc", shown.substr(l).c_str());
  const std::string summary = summary_of(*p);
  STRCMP_CONTAINS(("exo right (" + p->exo_emulator(1)->path() + "): ").c_str(), summary.c_str());
  STRCMP_CONTAINS((std::to_string(right.crc_errors) + " CRC errors").c_str(), summary.c_str());
  STRCMP_CONTAINS("good; 0 CRC errors", summary.c_str());  // the left arm
}

TEST(OperatorText, ALateMockThreadIsNoRobotLinkFault) {
  app::RunConfig c = app::default_run_config();  // the in-process xArm mocks
  c.telemetry_file.clear();
  CHECK_TRUE(p->build(c).is_ok());
  CHECK_TRUE(p->start().is_ok());
  p->request_start();
  app_test::sleep_ms(200);
  // The mock's report thread falls silent for three times the wire backend's 200 ms timeout,
  // as a starved thread would.
  p->xarm_mock(0)->pause_reports(true);
  app_test::sleep_ms(600);
  p->xarm_mock(0)->pause_reports(false);
  app_test::sleep_ms(200);
  const bool failed = p->failed();
  p->stop();
  if (failed) FAIL(p->failure().c_str());
  CHECK_FALSE(p->faults().latched(app::AppFault::RobotLinkLost));
}

TEST(OperatorText, ARefusedEnableNamesTheJointTheDistanceAndTheThreshold) {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.enable_threshold = 1e-6;  // no first target is that close: every enable is refused
  c.telemetry_file.clear();
  CHECK_TRUE(p->build(c).is_ok());
  CHECK_TRUE(p->start().is_ok());
  p->request_start();
  for (int i = 0; i < 200 && p->robot_stage(1)->enable_refusal().count == 0; ++i) {
    app_test::sleep_ms(10);
  }
  app_test::sleep_ms(100);
  char line[1024];
  p->format_status(line, sizeof line, 1.0);
  p->stop();
  const app::RobotStage::EnableRefusal e = p->robot_stage(1)->enable_refusal();
  CHECK_TRUE(e.count > 0);
  CHECK_TRUE(e.joint >= 0 && e.joint < 7);
  CHECK_TRUE(e.distance > 1e-6);
  LONGS_EQUAL(0, p->robot_stage(1)->sent());
  STRCMP_CONTAINS("| enable refused right: joint ", line);
  const std::string summary = summary_of(*p);
  STRCMP_CONTAINS("safe enable refused", summary.c_str());
  STRCMP_CONTAINS(", never enabled: the first target of joint ", summary.c_str());
  STRCMP_CONTAINS("over robot.enable_threshold 0.000 rad", summary.c_str());
  // A refused enable is not a link fault.
  CHECK_FALSE(p->failed());
  CHECK_FALSE(p->faults().latched(app::AppFault::RobotLinkLost));
}

TEST(OperatorText, WatchdogHoldsNameTheirArmAndAreCounted) {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.telemetry_file.clear();
  CHECK_TRUE(p->build(c).is_ok());
  CHECK_TRUE(p->start().is_ok());
  p->request_start();
  for (int i = 0; i < 200 && p->robot_stage(1)->sent() < 50; ++i) app_test::sleep_ms(10);
  // The right exoskeleton arm's bus goes silent: its wrist goes stale, no new command reaches
  // the right robot arm and its watchdog holds it (after 50 ms).
  p->exo_emulator(1)->drop_replies(1000000);
  for (int i = 0; i < 300 && p->robot_stage(1)->holds() < 20; ++i) app_test::sleep_ms(10);
  char line[1024];
  p->format_status(line, sizeof line, 2.0);
  p->stop();
  const std::uint64_t right = p->robot_stage(1)->holds();
  const std::uint64_t left = p->robot_stage(0)->holds();
  CHECK_TRUE(p->robot_stage(1)->sent() >= 50);
  CHECK_TRUE(right >= 20);
  const std::string shown(line);
  const std::size_t at = shown.find(" | robot right: ");
  CHECK_TRUE_TEXT(at != std::string::npos, line);
  // The count shown is the one at that moment: at least one, at most the final count.
  const unsigned long long on_line = std::stoull(shown.substr(at + 16));
  CHECK_TRUE(on_line >= 1 && on_line <= right);
  STRCMP_CONTAINS(" watchdog holds", shown.substr(at).c_str());
  // An arm the watchdog never held has no entry.
  if (left == 0) CHECK_TRUE_TEXT(shown.find("robot left:") == std::string::npos, line);
  const std::string summary = summary_of(*p);
  STRCMP_CONTAINS((" commands sent, " + std::to_string(right) + " watchdog holds").c_str(),
                  summary.c_str());
}
