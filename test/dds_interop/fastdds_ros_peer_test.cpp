// The Fast DDS ROS 2 peer (test/fixtures/fastdds/ros_peer.cpp) against itself: `play` writes
// every topic with the values its header documents and `listen` must print each of them as
// written there, and listen's e-stop must reach play. The expected lines are those values put by
// hand into the line format (doubles as %.9g), not the peer's output replayed, so a peer that
// misnames a topic, a type or a QoS, or misreads a field, fails here before it is trusted as the
// far end of ace-rt's ROS 2 interoperability tests.

#include <map>
#include <sstream>
#include <string>

#include "test/common/skip.hpp"
#include "test/dds_interop/peer_child.hpp"
#include "test/h1_dds/h1_dds_world.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;

namespace {

// The first "sample" line of each topic, keyed by topic name.
std::map<std::string, std::string> ros_peer_first_lines(const std::string& out) {
  std::map<std::string, std::string> first;
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    if (line.rfind("sample topic=", 0) != 0) continue;
    const std::string topic = line.substr(13, line.find(' ', 13) - 13);
    first.emplace(topic, line);
  }
  return first;
}

std::string ros_peer_expected(const std::string& topic, const std::string& type,
                              const std::string& body) {
  return "sample topic=" + topic + " type=" + type + " " + body;
}

unsigned ros_peer_occurrences(const std::string& out, const std::string& what) {
  unsigned n = 0;
  for (std::size_t at = out.find(what); at != std::string::npos; at = out.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_GROUP(FastDdsRosPeer){};

TEST(FastDdsRosPeer, PlayedTopicsDecodeAsDocumentedAndTheEstopCrosses) {
  const std::string peer = interop_test::beside_suite("peers/fastdds_ros_peer");
  if (peer.empty()) {
    test_support::report_skip(
        "no Fast DDS ROS 2 peer (libfastrtps-dev and fastddsgen, host builds)");
    return;
  }
  const std::string domain = std::to_string(test::test_domain());
  interop_test::PeerChild player;
  interop_test::PeerChild listener;
  CHECK(player.start({peer, "play", "--domain", domain, "--namespace", "/ace", "--seconds", "4"}));
  CHECK(listener.start({peer, "listen", "--domain", domain, "--namespace", "/ace", "--seconds", "3",
                        "--estop-at", "1"}));
  const std::string heard = listener.wait_output();
  const std::string played = player.wait_output();

  const std::string js = "sensor_msgs::msg::dds_::JointState_";
  const std::string ps = "geometry_msgs::msg::dds_::PoseStamped_";
  const std::string pa = "geometry_msgs::msg::dds_::PoseArray_";
  const std::string head = "sec=1 nanosec=2 ";
  std::map<std::string, std::string> expected;
  for (const std::string side : {"left", "right"}) {
    const std::string robot = "rt/ace/robot/" + side, exo = "rt/ace/exo/" + side;
    expected[robot + "/joint_states"] =
        ros_peer_expected(robot + "/joint_states", js,
                          head + "frame=base names=j1,j2 position=0.5,-1.25 velocity= effort=");
    expected[robot + "/joint_commands"] = ros_peer_expected(
        robot + "/joint_commands", js,
        head + "frame=base names=j1,j2 position=0.5,-1.25 velocity=0.25,-0.125 effort=1.5,-3");
    expected[exo + "/wrist_pose"] = ros_peer_expected(
        exo + "/wrist_pose", ps, head + "frame=world p=0.1,0.2,0.3 q=0,0,0.6,0.8");
    expected[robot + "/target_pose"] = ros_peer_expected(
        robot + "/target_pose", ps, head + "frame=world p=0.4,-0.5,0.6 q=0,0,0,1");
    // 21 keypoints, pose i at (0.01 i, 0.02 i, -0.03 i): the last is i = 20.
    expected[exo + "/hand_keypoints"] = ros_peer_expected(
        exo + "/hand_keypoints", pa, head + "frame=camera poses=21 first=0,0,0 last=0.2,0.4,-0.6");
  }
  expected["rt/tf"] = ros_peer_expected(
      "rt/tf", "tf2_msgs::msg::dds_::TFMessage_",
      "transforms=2 frames=world>robot_left_base,world>robot_right_base first=0.1,0.2,0.3");
  expected["rt/diagnostics"] =
      ros_peer_expected("rt/diagnostics", "diagnostic_msgs::msg::dds_::DiagnosticArray_",
                        head +
                            "frame= statuses=2 status0=0|ace:_left_arm|tracking|rate_hz:50 "
                            "status1=2|ace:_estop|external_e-stop|");

  const auto first = ros_peer_first_lines(heard);
  CHECK_EQUAL(expected.size(), first.size());
  for (const auto& [topic, line] : expected) {
    const auto got = first.find(topic);
    if (got == first.end()) FAIL(("nothing decoded on " + topic).c_str());
    STRCMP_EQUAL(line.c_str(), got->second.c_str());
  }
  // Every topic is counted at the end, and at 50 Hz over ~3 s each saw far more than a few.
  CHECK(heard.find("\ncounts rt/ace/robot/left/joint_states=") != std::string::npos);
  for (const auto& [topic, line] : expected) {
    CHECK(ros_peer_occurrences(heard, "sample topic=" + topic + " ") > 20);
  }
  CHECK_EQUAL(1u, ros_peer_occurrences(heard, "estop sent\n"));
  // Five e-stops, 100 ms apart, from 1 s on: long after discovery, so all arrive (RELIABLE).
  CHECK_EQUAL(5u, ros_peer_occurrences(played, "estop received data=1\n"));
  CHECK_EQUAL(0u, ros_peer_occurrences(played, "estop received data=0"));
  CHECK(played.find("played ticks=") != std::string::npos);
}
