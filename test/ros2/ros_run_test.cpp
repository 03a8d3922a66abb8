// The ROS 2 topics in a running pipeline: the run's configuration section, the joint names each
// arm publishes, /diagnostics saying what the run does, and an e-stop on <ns>/estop stopping
// the robot exactly as the e key does (nothing reaches it afterwards).

#include <unistd.h>

#include <chrono>
#include <memory>
#include <thread>

#include "app/run/pipeline.hpp"
#include "app/run/ros_bridge.hpp"
#include "app/run/run_config.hpp"
#include "hal/dds/ros2_types.hpp"
#include "test/common/owned_pipeline.hpp"
#include "test/common/skip.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;
namespace ros = ace::dds::ros;

namespace {

void sleep_ms(int ms) {
  std::this_thread::sleep_for(std::chrono::milliseconds(ms));
}

int own_domain() {
  return 40 + static_cast<int>(::getpid() % 180);
}

app::RunConfig ros_rig() {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.command_rate_hz = 1000.0;
  c.mapping.hold_cycles = 50;
  c.mapping.ramp_cycles = 50;
  c.telemetry_file.clear();
  c.ros2.enabled = true;
  c.ros2.domain = own_domain();
  c.ros2.loopback = true;
  return c;
}

}  // namespace

// The pipeline (test/common/owned_pipeline.hpp) and the bridge are the group's, so that
// teardown stops their threads even when a check failed midway; the loop's tap writes into the
// bridge's channel, so the loops stop before the bridge goes.
TEST_GROUP(RosRun) {
  test_support::OwnedPipeline pipeline;
  std::unique_ptr<app::RosBridge> ros;
  void setup() override {
    pipeline.begin();
  }
  void teardown() override {
    if (ros) ros->stop();
    pipeline->stop();
    ros.reset();
    pipeline.end();
  }
  void start(const app::RunConfig& c) {
    const Status b = pipeline->build(c);
    CHECK_TEXT(b.is_ok(), b.message().c_str());
    ros = std::make_unique<app::RosBridge>(*pipeline);
    const Status o = ros->open();
    CHECK_TEXT(o.is_ok(), o.message().c_str());
    const Status s = pipeline->start();
    CHECK_TEXT(s.is_ok(), s.message().c_str());
    CHECK(ros->start().is_ok());
    pipeline->request_start();
  }
};

TEST(RosRun, ConfigurationSectionIsCheckedKeyByKey) {
  app::RunConfig c = app::default_run_config();
  const Status ok = app::parse_run_config(
      "ros2: {enabled: true, namespace: /lab/rig_1, domain: 7, loopback: true, rate_hz: 50, "
      "diagnostics_hz: 1, estop: false}\n",
      "r.yaml", c);
  CHECK_TEXT(ok.is_ok(), ok.message().c_str());
  CHECK(c.ros2.enabled);
  STRCMP_EQUAL("/lab/rig_1", c.ros2.ros_namespace.c_str());
  CHECK_EQUAL(7, c.ros2.domain);
  CHECK(c.ros2.loopback);
  DOUBLES_EQUAL(50.0, c.ros2.rate_hz, 0.0);
  CHECK_FALSE(c.ros2.estop);
  const struct {
    const char* text;
    const char* says;
  } bad[] = {
      {"ros2: {namespace: ace}\n", "must start with '/'"},
      {"ros2: {domain: 300}\n", "domain"},
      {"ros2: {rate_hz: 100, diagnostics_hz: 200}\n", "diagnostics_hz"},
      {"ros2: {topics: all}\n", "topics"},
      {"robot: {backend: h1_dds, left: {end_effector: inspire_hand}, right: {end_effector: "
       "inspire_hand}, h1_dds: {interface: eth0}}\nros2: {enabled: true}\n",
       "one domain has one network set-up per process"},
  };
  for (const auto& b : bad) {
    app::RunConfig d = app::default_run_config();
    const Status s = app::parse_run_config(b.text, "r.yaml", d);
    CHECK_FALSE_TEXT(s.is_ok(), b.text);
    CHECK_TEXT(s.message().find(b.says) != std::string::npos, s.message().c_str());
    CHECK_TEXT(s.message().find("r.yaml") != std::string::npos, s.message().c_str());
  }
}

TEST(RosRun, EachArmPublishesItsModelsJointNames) {
  app::RunConfig c = ros_rig();
  c.backend = app::BackendKind::xarm_mock;
  c.command_rate_hz = 250.0;
  app::Pipeline p;
  const Status b = p.build(c);
  CHECK_TEXT(b.is_ok(), b.message().c_str());
  const ros2::RosTopicsConfig t = app::ros_topics_config(p);
  CHECK(t.robot_arm[0] && t.robot_arm[1]);
  // The xArm7's seven joints from its model file; the xArm reports no hand joints for its
  // Ability hands, so only the commanded message carries them (after the arm's).
  CHECK_EQUAL(7u, t.measured_names[1].size());
  STRCMP_EQUAL("joint1", t.measured_names[1][0].c_str());
  STRCMP_EQUAL("joint7", t.measured_names[1][6].c_str());
  CHECK(t.commanded_names[1].size() > 7u);
  STRCMP_EQUAL("joint7", t.commanded_names[1][6].c_str());
  STRCMP_EQUAL("xarm7_ability", t.hardware_id.c_str());
}

TEST(RosRun, AnEStopOnTheTopicStopsTheRobotLikeTheKey) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  start(ros_rig());
  for (int i = 0;
       i < 400 && !(pipeline->motion().started() && pipeline->sim_arm(1)->commands() > 200); ++i) {
    sleep_ms(5);
  }
  CHECK(pipeline->motion().started());

  dds::ParticipantConfig pc;
  pc.domain = own_domain();
  pc.loopback_only = true;
  dds::Participant peer;
  CHECK(peer.open(pc).is_ok());
  dds::Writer estop;
  const ros::Bool yes{true};
  CHECK(estop.open(peer, "rt/ace/estop", dds::TypeId::RosBool, dds::kWriterDefaults, &yes).is_ok());
  CHECK(estop.wait_matched(1, 3 * kNanosPerSecond));
  CHECK(estop.write(&yes));
  for (int i = 0; i < 300 && !pipeline->faults().latched(app::AppFault::EStop); ++i) sleep_ms(10);
  CHECK(pipeline->faults().latched(app::AppFault::EStop));
  sleep_ms(100);
  const app::LoggedBackend& sim = *pipeline->sim_arm(1);
  const std::uint64_t after = sim.commands();
  sleep_ms(300);
  LONGS_EQUAL(after, sim.commands());  // nothing reached the robot after the stop
  CHECK(sim.stops() >= 1);
  CHECK(pipeline->robot_stage(0)->stopped());
  CHECK_EQUAL(1u, ros->topics().estops());

  // /diagnostics says so.
  ros2::DiagnosticsMessage d;
  d.begin({0, 0});
  ros->describe(d);
  const ros::DiagnosticArray& m = d.message();
  CHECK(m.status.length >= 3u);  // the run, then each robot arm
  CHECK_EQUAL(ros::kError, m.status.buffer[0].level);
  STRCMP_CONTAINS("e-stopped", m.status.buffer[0].message);
  STRCMP_EQUAL("state", m.status.buffer[0].values.buffer[0].key);
  STRCMP_EQUAL("estopped", m.status.buffer[0].values.buffer[0].value);
  STRCMP_EQUAL("ace: robot left arm", m.status.buffer[1].name);
  CHECK_EQUAL(0u, ros->topics().allocations());
}
