// The ROS 2 messages on the wire: Cyclone's serialisation of them is the one ROS 2 readers
// decode (XCDR1, 8-byte doubles aligned to 8), checked byte for byte against the JointState
// example probed between Cyclone and Fast DDS (docs: the DDS fact sheet, section 4.4), and our
// size function (used to size the writer's reusable samples) against Cyclone's own count for
// every message ace-rt publishes.

#include <unistd.h>

#include <cstring>
#include <vector>

#include "hal/dds/cdr_size.hpp"
#include "hal/dds/dds.hpp"
#include "hal/dds/ros2_types.hpp"
#include "pipeline/ros2/ros_messages.hpp"
#include "test/common/skip.hpp"

#ifdef ACE_HAVE_CYCLONEDDS
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "hal/dds/idl/ros2_msgs.h"
#endif

#include <CppUTest/TestHarness.h>

using namespace ace;
namespace ros = ace::dds::ros;

namespace {

char base[] = "base";
char j1[] = "j1";
char j2[] = "j2";
char* names[] = {j1, j2};
double positions[] = {0.5, -1.25};

ros::JointState fact_sheet_joint_state() {
  ros::JointState m{};
  m.header.stamp = {1, 2};
  m.header.frame_id = base;
  m.name = {2, 2, names, false};
  m.position = {2, 2, positions, false};
  m.velocity = {0, 0, nullptr, false};
  m.effort = {0, 0, nullptr, false};
  return m;
}

#ifdef ACE_HAVE_CYCLONEDDS
const dds_topic_descriptor_t* descriptor_of(dds::TypeId t) {
  switch (t) {
    case dds::TypeId::RosJointState:
      return &sensor_msgs_msg_dds__JointState__desc;
    case dds::TypeId::RosPoseStamped:
      return &geometry_msgs_msg_dds__PoseStamped__desc;
    case dds::TypeId::RosPoseArray:
      return &geometry_msgs_msg_dds__PoseArray__desc;
    case dds::TypeId::RosTFMessage:
      return &tf2_msgs_msg_dds__TFMessage__desc;
    case dds::TypeId::RosDiagnosticArray:
      return &diagnostic_msgs_msg_dds__DiagnosticArray__desc;
    default:
      return &std_msgs_msg_dds__Bool__desc;
  }
}

// Cyclone's serialized form of `sample` (4-byte encapsulation header first), through a writer
// and a reader of this process on a loopback domain of its own.
std::vector<unsigned char> cyclone_bytes(dds::TypeId type, const void* sample) {
  std::vector<unsigned char> out;
  dds::ParticipantConfig config;
  config.domain = 40 + static_cast<int>(::getpid() % 180);
  config.loopback_only = true;
  dds::Participant participant;
  if (!participant.open(config)) return out;
  const dds_entity_t p = participant.handle();
  const dds_entity_t topic =
      dds_create_topic(p, descriptor_of(type), "ace_wire_probe", nullptr, nullptr);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t reader = dds_create_reader(p, topic, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(p, topic, qos, nullptr);
  dds_delete_qos(qos);
  if (topic > 0 && reader > 0 && writer > 0 && dds_write(writer, sample) >= 0) {
    struct ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(reader, &sd, 1, &info, 0) == 1) {
      out.resize(ddsi_serdata_size(sd));
      ddsi_serdata_to_ser(sd, 0, out.size(), out.data());
      ddsi_serdata_unref(sd);
    }
  }
  (void)dds_delete(writer);
  (void)dds_delete(reader);
  (void)dds_delete(topic);
  return out;
}
#endif

}  // namespace

TEST_GROUP(RosWire){};

TEST(RosWire, TypeNamesAreRos2sManglingOfTheMsgNames) {
  STRCMP_EQUAL("sensor_msgs::msg::dds_::JointState_", dds::type_name(dds::TypeId::RosJointState));
  STRCMP_EQUAL("geometry_msgs::msg::dds_::PoseStamped_",
               dds::type_name(dds::TypeId::RosPoseStamped));
  STRCMP_EQUAL("geometry_msgs::msg::dds_::PoseArray_", dds::type_name(dds::TypeId::RosPoseArray));
  STRCMP_EQUAL("tf2_msgs::msg::dds_::TFMessage_", dds::type_name(dds::TypeId::RosTFMessage));
  STRCMP_EQUAL("diagnostic_msgs::msg::dds_::DiagnosticArray_",
               dds::type_name(dds::TypeId::RosDiagnosticArray));
  STRCMP_EQUAL("std_msgs::msg::dds_::Bool_", dds::type_name(dds::TypeId::RosBool));
}

TEST(RosWire, SizesByHand) {
  // The fact sheet's JointState: 76 bytes with the 4-byte header, so 72 of payload.
  const ros::JointState js = fact_sheet_joint_state();
  CHECK_EQUAL(72u, dds::cdr_size(dds::TypeId::RosJointState, &js));
  // PoseStamped with frame "base": sec, nanosec (8), the string 4 + 5 = 17, padded to 24 for
  // the first double, then 7 doubles (56): 80.
  ros::PoseStamped ps{};
  ps.header.frame_id = base;
  CHECK_EQUAL(80u, dds::cdr_size(dds::TypeId::RosPoseStamped, &ps));
  // A DiagnosticArray with no status: header 17, then the count at 20: 24.
  ros::DiagnosticArray da{};
  da.header.frame_id = base;
  CHECK_EQUAL(24u, dds::cdr_size(dds::TypeId::RosDiagnosticArray, &da));
}

TEST(RosWire, JointStateBytesAreTheProbedExample) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
#ifdef ACE_HAVE_CYCLONEDDS
  const ros::JointState js = fact_sheet_joint_state();
  const std::vector<unsigned char> got = cyclone_bytes(dds::TypeId::RosJointState, &js);
  // 00 01 00 00 | sec 1 | nanosec 2 | "base" | 2 names "j1" "j2" | 2 positions after 4 pad
  // bytes (XCDR1 aligns doubles to 8) | empty velocity | empty effort.
  std::vector<unsigned char> want = {0x00, 0x01, 0x00, 0x00, 1,   0,   0,   0,   2, 0, 0, 0, 5,
                                     0,    0,    0,    'b',  'a', 's', 'e', 0,   0, 0, 0, 2, 0,
                                     0,    0,    3,    0,    0,   0,   'j', '1', 0, 0, 3, 0, 0,
                                     0,    'j',  '2',  0,    0,   2,   0,   0,   0, 0, 0, 0, 0};
  const double half = 0.5, minus = -1.25;
  const auto* h = reinterpret_cast<const unsigned char*>(&half);
  const auto* m = reinterpret_cast<const unsigned char*>(&minus);
  want.insert(want.end(), h, h + 8);
  want.insert(want.end(), m, m + 8);
  for (int i = 0; i < 8; ++i) want.push_back(0);  // velocity and effort: length 0 each
  CHECK_EQUAL(76u, want.size());
  CHECK_EQUAL(want.size(), got.size());
  // Padding bytes are unspecified in CDR: compare everything but them.
  for (std::size_t i : {21u, 22u, 23u, 35u, 43u, 48u, 49u, 50u, 51u}) want[i] = got[i];
  MEMCMP_EQUAL(want.data(), got.data(), want.size());
#endif
}

TEST(RosWire, OurSizesAreCyclonesForEveryPublishedMessage) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
#ifdef ACE_HAVE_CYCLONEDDS
  // Odd string lengths and counts exercise every alignment case.
  ros2::JointStateMessage joints;
  joints.configure("ace/robot_left_base", {"joint1", "joint22", "joint333", "j", "thumb_q1"});
  const double q[5] = {0.1, 0.2, 0.3, 0.4, 0.5};
  ros2::PoseStampedMessage pose;
  pose.configure("ace/operator");
  ros2::KeypointsMessage keypoints;
  keypoints.configure("ace/exo_right_hand");
  ros2::TransformsMessage tf;
  tf.add("ace/operator", "ace/exo_left_wrist");
  tf.add("ace/robot_left_base", "ace/robot_left_target_x");
  tf.begin();
  tf.put(0, {5, 6}, ros2::RosPose{});
  tf.put(1, {5, 6}, ros2::RosPose{});
  ros2::DiagnosticsMessage diagnostics;
  diagnostics.begin({7, 8});
  diagnostics.status(dds::ros::kWarn, "ace: run", "tracking", "xarm7_ability");
  diagnostics.value("state", "tracking");
  diagnostics.value("active_faults", "exo_bus,sphere_clamped");
  diagnostics.status(dds::ros::kOk, "ace: robot left arm", "link up", "xarm");
  ros2::DiagnosticsMessage largest;
  largest.fill_largest();
  const std::array<std::array<float, 3>, 21> points{};
  const struct {
    dds::TypeId type;
    const void* sample;
  } cases[] = {
      {dds::TypeId::RosJointState, &joints.fill({1, 2}, q)},
      {dds::TypeId::RosPoseStamped, &pose.fill({1, 2}, ros2::RosPose{})},
      {dds::TypeId::RosPoseArray, &keypoints.fill({1, 2}, points)},
      {dds::TypeId::RosTFMessage, &tf.message()},
      {dds::TypeId::RosDiagnosticArray, &diagnostics.message()},
      {dds::TypeId::RosDiagnosticArray, &largest.message()},
  };
  for (const auto& c : cases) {
    const std::vector<unsigned char> bytes = cyclone_bytes(c.type, c.sample);
    CHECK_TEXT(bytes.size() > 4, dds::type_name(c.type));
    CHECK_EQUAL_TEXT(bytes.size() - 4, dds::cdr_size(c.type, c.sample), dds::type_name(c.type));
  }
#endif
}
