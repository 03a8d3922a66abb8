// The ROS 2 topics end to end inside one process: a RosFrame written into the channel comes out
// of Cyclone readers of another participant as the ROS messages it describes (names, values,
// frames, stamps in ROS time), an e-stop on <ns>/estop reaches the run, and publishing with
// nobody subscribed in this process allocates nothing after warm-up.

#include "pipeline/ros2/ros_topics.hpp"

#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "hal/dds/ros2_types.hpp"
#include "test/common/skip.hpp"

#ifdef ACE_HAVE_CYCLONEDDS
#include <dds/dds.h>
#endif

#include <CppUTest/TestHarness.h>

using namespace ace;
namespace ros = ace::dds::ros;

namespace {

dds::ParticipantConfig own_loopback() {
  dds::ParticipantConfig c;
  c.domain = 40 + static_cast<int>(::getpid() % 180);
  c.loopback_only = true;
  return c;
}

Nanos realtime_now() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<Nanos>(t.tv_sec) * kNanosPerSecond + t.tv_nsec;
}

double seconds(const ros::Time& t) {
  return static_cast<double>(t.sec) + static_cast<double>(t.nanosec) * 1e-9;
}

class FakeRun final : public ros2::RosRunSource {
 public:
  void describe(ros2::DiagnosticsMessage& out) noexcept override {
    out.status(ros::kWarn, "ace: run", "tracking the operator", "unit_rig");
    out.value("state", "tracking");
    out.value("active_faults", "exo_bus");
  }
  void external_estop() noexcept override { ++estops; }
  int estops = 0;
};

ros2::RosTopicsConfig config_for_test() {
  ros2::RosTopicsConfig c;
  c.ros_namespace = "/ace_test";
  c.participant = own_loopback();
  c.robot_arm = {true, false};
  c.exo_arm = {false, true};
  c.measured_names[0] = {"joint1", "joint2", "gripper"};
  c.commanded_names[0] = {"joint1", "joint2", "gripper"};
  return c;
}

// A frame whose every value is known: left robot arm, right exoskeleton arm.
ros2::RosFrame known_frame(Nanos mono) {
  ros2::RosFrame f;
  f.stamp = mono;
  ros2::RosArm& a = f.arm[0];
  a.enabled = true;
  a.arm_count = 2;
  a.hand_count = 1;
  a.measured_stamp = mono;
  a.commanded_stamp = mono;
  a.measured[0] = 0.1;
  a.measured[1] = 0.2;
  a.measured[2] = 0.3;
  a.commanded[0] = 0.4;
  a.commanded[1] = 0.5;
  a.commanded[2] = 0.6;
  a.target = {true, mono, {0.3, 0.1, 0.2}, {0.0, 0.0, std::sin(M_PI / 8), std::cos(M_PI / 8)}};
  ros2::RosExo& x = f.exo[1];
  x.wrist = {true, mono, {-0.1, 0.2, 0.05}, {0.0, 0.0, 0.0, 1.0}};
  x.hand_present = true;
  x.hand_stamp = mono;
  for (std::size_t i = 0; i < 21; ++i) {
    x.keypoints[i] = {0.01f * static_cast<float>(i), -0.01f * static_cast<float>(i), 0.5f};
  }
  return f;
}

struct Probe {
  dds::Reader reader;
  dds::OwnedSample sample;
  bool got = false;
};

bool open_probe(Probe& p, dds::Participant& part, const char* topic, dds::TypeId type, int depth) {
  if (!p.sample.allocate(type).is_ok()) return false;
  const dds::Qos q{dds::Reliability::Reliable, dds::Durability::Volatile, depth, 0};
  return p.reader.open(part, topic, type, q).is_ok();
}

}  // namespace

TEST_GROUP(RosTopics){};

TEST(RosTopics, AFrameArrivesAsTheRosMessagesItDescribes) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  ros2::RosFrameChannel frames;
  FakeRun run;
  ros2::RosTopics topics;
  const Status opened = topics.open(config_for_test(), frames, run);
  CHECK_TEXT(opened.is_ok(), opened.message().c_str());

  dds::Participant peer;
  CHECK(peer.open(own_loopback()).is_ok());
  Probe joints, commands, target, wrist, keypoints, tf, diagnostics;
  CHECK(open_probe(joints, peer, "rt/ace_test/robot/left/joint_states", dds::TypeId::RosJointState,
                   10));
  CHECK(open_probe(commands, peer, "rt/ace_test/robot/left/joint_commands",
                   dds::TypeId::RosJointState, 10));
  CHECK(open_probe(target, peer, "rt/ace_test/robot/left/target_pose", dds::TypeId::RosPoseStamped,
                   10));
  CHECK(
      open_probe(wrist, peer, "rt/ace_test/exo/right/wrist_pose", dds::TypeId::RosPoseStamped, 10));
  CHECK(open_probe(keypoints, peer, "rt/ace_test/exo/right/hand_keypoints",
                   dds::TypeId::RosPoseArray, 10));
  CHECK(open_probe(tf, peer, "rt/tf", dds::TypeId::RosTFMessage, 100));
  CHECK(open_probe(diagnostics, peer, "rt/diagnostics", dds::TypeId::RosDiagnosticArray, 10));
  dds::Writer estop;
  const ros::Bool any{};
  CHECK(estop.open(peer, "rt/ace_test/estop", dds::TypeId::RosBool, dds::kWriterDefaults, &any)
            .is_ok());

  const Nanos mono = monotonic_now();
  const Nanos real = realtime_now();
  frames.write(known_frame(mono));
  Probe* probes[] = {&joints, &commands, &target, &wrist, &keypoints, &tf, &diagnostics};
  const Nanos end = monotonic_now() + 5 * kNanosPerSecond;
  bool all = false;
  while (!all && monotonic_now() < end) {
    topics.publish_cycle(monotonic_now());
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    all = true;
    for (Probe* p : probes) {
      if (!p->got) p->got = p->reader.take(p->sample.get(), 0, monotonic_now()) > 0;
      all = all && p->got;
    }
    frames.write(known_frame(mono));
  }
  CHECK_TEXT(all, "every topic delivered a sample");

  // Stamps: the monotonic capture time in ROS (system clock) time.
  const double want_s = static_cast<double>(real) * 1e-9;
  const auto& js = joints.sample.as<ros::JointState>();
  DOUBLES_EQUAL(want_s, seconds(js.header.stamp), 0.05);
  STRCMP_EQUAL("ace_test/robot_left_base", js.header.frame_id);
  CHECK_EQUAL(3u, js.name.length);
  STRCMP_EQUAL("joint1", js.name.buffer[0]);
  STRCMP_EQUAL("gripper", js.name.buffer[2]);
  CHECK_EQUAL(3u, js.position.length);
  DOUBLES_EQUAL(0.2, js.position.buffer[1], 0.0);
  CHECK_EQUAL(0u, js.velocity.length);
  const auto& cs = commands.sample.as<ros::JointState>();
  DOUBLES_EQUAL(0.6, cs.position.buffer[2], 0.0);

  const auto& tp = target.sample.as<ros::PoseStamped>();
  DOUBLES_EQUAL(0.3, tp.pose.position.x, 0.0);
  DOUBLES_EQUAL(std::cos(M_PI / 8), tp.pose.orientation.w, 1e-15);
  const auto& wp = wrist.sample.as<ros::PoseStamped>();
  STRCMP_EQUAL("ace_test/operator", wp.header.frame_id);
  DOUBLES_EQUAL(0.05, wp.pose.position.z, 0.0);

  const auto& kp = keypoints.sample.as<ros::PoseArray>();
  STRCMP_EQUAL("ace_test/exo_right_hand", kp.header.frame_id);
  CHECK_EQUAL(21u, kp.poses.length);
  DOUBLES_EQUAL(0.05, kp.poses.buffer[5].position.x, 1e-7);
  DOUBLES_EQUAL(-0.2, kp.poses.buffer[20].position.y, 1e-7);
  DOUBLES_EQUAL(1.0, kp.poses.buffer[20].orientation.w, 0.0);

  const auto& t = tf.sample.as<ros::TFMessage>();
  CHECK_EQUAL(2u, t.transforms.length);
  STRCMP_EQUAL("ace_test/robot_left_base", t.transforms.buffer[0].header.frame_id);
  STRCMP_EQUAL("ace_test/robot_left_target", t.transforms.buffer[0].child_frame_id);
  STRCMP_EQUAL("ace_test/operator", t.transforms.buffer[1].header.frame_id);
  STRCMP_EQUAL("ace_test/exo_right_wrist", t.transforms.buffer[1].child_frame_id);
  DOUBLES_EQUAL(-0.1, t.transforms.buffer[1].transform.translation.x, 0.0);

  const auto& d = diagnostics.sample.as<ros::DiagnosticArray>();
  CHECK_EQUAL(1u, d.status.length);
  CHECK_EQUAL(ros::kWarn, d.status.buffer[0].level);
  STRCMP_EQUAL("ace: run", d.status.buffer[0].name);
  STRCMP_EQUAL("unit_rig", d.status.buffer[0].hardware_id);
  CHECK_EQUAL(2u, d.status.buffer[0].values.length);
  STRCMP_EQUAL("active_faults", d.status.buffer[0].values.buffer[1].key);
  STRCMP_EQUAL("exo_bus", d.status.buffer[0].values.buffer[1].value);

  // E-stop: false is no stop; true is.
  CHECK(estop.wait_matched(1, 2 * kNanosPerSecond));
  const ros::Bool no{false}, yes{true};
  CHECK(estop.write(&no));
  CHECK(estop.write(&yes));
  const Nanos until = monotonic_now() + 3 * kNanosPerSecond;
  while (run.estops == 0 && monotonic_now() < until) {
    topics.publish_cycle(monotonic_now());
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (int i = 0; i < 10; ++i) topics.publish_cycle(monotonic_now());
  CHECK_EQUAL(1, run.estops);
  CHECK_EQUAL(1u, topics.estops());
  CHECK_EQUAL(0u, topics.refused());
}

TEST(RosTopics, PublishingAllocatesNothingAfterWarmUp) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  // Nobody in this process subscribes: a local reader would be handed the writer's own
  // serialized samples, which turns the writers' reuse off (hal/dds/dds.hpp).
  ros2::RosFrameChannel frames;
  FakeRun run;
  ros2::RosTopicsConfig c = config_for_test();
  c.robot_arm = {true, true};
  c.exo_arm = {true, true};
  c.measured_names[1] = {"a", "b", "c", "d", "e", "f", "g"};
  c.commanded_names[1] = c.measured_names[1];
  c.diagnostics_hz = 100.0;  // diagnostics at every cycle too
  ros2::RosTopics topics;
  const Status opened = topics.open(c, frames, run);
  CHECK_TEXT(opened.is_ok(), opened.message().c_str());
  const int cycles = static_cast<int>(ros2::RosTopics::kWarmupCycles) + 300;
  for (int i = 0; i < cycles; ++i) {
    ros2::RosFrame f = known_frame(monotonic_now());
    f.arm[1] = f.arm[0];
    f.exo[0] = f.exo[1];
    f.arm[0].measured[0] = 0.001 * i;
    f.exo[1].hand_stamp = f.stamp;  // a new camera frame every cycle
    frames.write(f);
    topics.publish_cycle(monotonic_now() + i * 10 * kNanosPerMilli);
  }
  CHECK_EQUAL(static_cast<std::uint64_t>(cycles), topics.cycles());
  CHECK(topics.writes() >= static_cast<std::uint64_t>(cycles) * 9);
  CHECK_EQUAL(0u, topics.refused());
  CHECK_EQUAL(0u, topics.pool_misses());
  CHECK_EQUAL(0u, topics.allocations());
}

TEST(RosTopics, BadConfigurationsAreRefusedClearly) {
  ros2::RosFrameChannel frames;
  FakeRun run;
  ros2::RosTopics topics;
  ros2::RosTopicsConfig c = config_for_test();
  c.ros_namespace = "ace";
  Status s = topics.open(c, frames, run);
  CHECK_FALSE(s.is_ok());
  CHECK_TEXT(s.message().find("must start with '/'") != std::string::npos, s.message().c_str());
  c = config_for_test();
  c.rate_hz = 0.0;
  s = topics.open(c, frames, run);
  CHECK_TEXT(s.message().find("rate_hz") != std::string::npos, s.message().c_str());
  if (!dds::available()) return;
  c = config_for_test();
  c.measured_names[0].clear();
  s = topics.open(c, frames, run);
  CHECK_FALSE(s.is_ok());
  CHECK_TEXT(s.message().find("0 joint names") != std::string::npos, s.message().c_str());
}

TEST(RosTopics, TheParticipantNamesAnEnclaveAsRos2Does) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
#ifdef ACE_HAVE_CYCLONEDDS
  ros2::RosFrameChannel frames;
  FakeRun run;
  ros2::RosTopics topics;
  CHECK(topics.open(config_for_test(), frames, run).is_ok());
  // Another participant reads the built-in participant topic: discovery's view of ours.
  dds::Participant peer;
  CHECK(peer.open(own_loopback()).is_ok());
  const dds_entity_t reader =
      dds_create_reader(peer.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr);
  CHECK(reader > 0);
  bool found = false;
  const Nanos end = monotonic_now() + 3 * kNanosPerSecond;
  while (!found && monotonic_now() < end) {
    void* samples[8] = {};
    dds_sample_info_t infos[8];
    const dds_return_t n = dds_read(reader, samples, infos, 8, 8);
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* p = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      void* data = nullptr;
      size_t size = 0;
      if (infos[i].valid_data && dds_qget_userdata(p->qos, &data, &size) && size > 0) {
        found = std::string(static_cast<const char*>(data), size) == "enclave=/;";
      }
      dds_free(data);
      if (found) break;
    }
    if (n > 0) (void)dds_return_loan(reader, samples, n);
    if (!found) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  CHECK_TEXT(found, "a participant with USER_DATA enclave=/;");
#endif
}
