// `ace run --ros2` against an independent DDS implementation: the Fast DDS ROS 2 peer
// (test/fixtures/fastdds/ros_peer.cpp, types from fastddsgen, ROS 2's reader QoS) subscribes to
// every topic of a running simulated rig and must decode them with ROS 2's type names, and its
// e-stop on /ace/estop must stop the robot: the commanded joints it sees freeze and the run's
// /diagnostics turns to ERROR, e-stopped.

#include <time.h>

#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "hal/dds/dds.hpp"
#include "test/common/own_ace.hpp"
#include "test/common/skip.hpp"
#include "test/dds_interop/peer_child.hpp"
#include "test/h1_dds/h1_dds_world.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;

namespace {

std::vector<std::string> ros_run_lines(const std::string& out) {
  std::vector<std::string> lines;
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The value of key=... in a peer line ("" when absent).
std::string ros_run_field(const std::string& line, const std::string& key) {
  const std::string k = " " + key + "=";
  const std::size_t at = line.find(k);
  if (at == std::string::npos) return {};
  const std::size_t from = at + k.size();
  return line.substr(from, line.find(' ', from) - from);
}

bool ros_run_is(const std::string& line, const std::string& topic) {
  return line.rfind("sample topic=" + topic + " ", 0) == 0;
}

std::size_t ros_run_count(const std::string& csv) {
  if (csv.empty()) return 0;
  std::size_t n = 1;
  for (char c : csv) n += c == ',' ? 1 : 0;
  return n;
}

long ros_run_now_s() {
  timespec t{};
  clock_gettime(CLOCK_REALTIME, &t);
  return static_cast<long>(t.tv_sec);
}

}  // namespace

TEST_GROUP(FastDdsRosRun){};

TEST(FastDdsRosRun, EveryTopicDecodesInFastDdsAndItsEstopStopsTheRobot) {
  if (!dds::available()) {
    test_support::report_skip("this build has no Cyclone DDS");
    return;
  }
  const std::string peer = interop_test::beside_suite("peers/fastdds_ros_peer");
  if (peer.empty()) {
    test_support::report_skip(
        "no Fast DDS ROS 2 peer (libfastrtps-dev and fastddsgen, host builds)");
    return;
  }
  const std::string ace = test_support::own_ace_binary();
  if (ace.empty()) {
    test_support::report_skip("no ace binary beside this suite to run");
    return;
  }
  const std::string domain = std::to_string(test::test_domain());
  const long started_s = ros_run_now_s();
  interop_test::PeerChild listener;
  interop_test::PeerChild run;
  CHECK(listener.start({peer, "listen", "--domain", domain, "--namespace", "/ace", "--seconds", "9",
                        "--estop-at", "5"}));
  CHECK(run.start({ace, "run", "--duration", "8", "--ros2", "--ros2-loopback", "--ros2-domain",
                   domain, "--no-keys", "--quiet", "--no-gesture", "--telemetry", "/dev/null"}));
  const std::vector<std::string> heard = ros_run_lines(listener.wait_output());
  const std::string summary = run.wait_output();
  const long ended_s = ros_run_now_s();

  // Every published topic arrived, many times (100 Hz; the hands at the camera rate).
  const std::string counts = heard.empty() ? "" : heard.back();
  CHECK_TEXT(counts.rfind("counts ", 0) == 0, counts.c_str());
  for (const std::string side : {"left", "right"}) {
    for (const std::string& topic :
         {"rt/ace/robot/" + side + "/joint_states", "rt/ace/robot/" + side + "/joint_commands",
          "rt/ace/robot/" + side + "/target_pose", "rt/ace/exo/" + side + "/wrist_pose",
          "rt/ace/exo/" + side + "/hand_keypoints"}) {
      const long n = std::atol(ros_run_field(counts, topic).c_str());
      CHECK_TEXT(n > 10, (topic + " " + counts).c_str());
    }
  }
  CHECK(std::atol(ros_run_field(counts, "rt/tf").c_str()) > 10);
  CHECK(std::atol(ros_run_field(counts, "rt/diagnostics").c_str()) > 3);

  bool joints = false, commands = false, keypoints = false, tf = false, diagnostics = false;
  bool estop_sent = false, estopped_seen = false;
  std::vector<std::string> commanded_after;
  for (const std::string& line : heard) {
    if (line == "estop sent") estop_sent = true;
    if (!joints && ros_run_is(line, "rt/ace/robot/left/joint_states")) {
      joints = true;
      CHECK_EQUAL(std::string("sensor_msgs::msg::dds_::JointState_"), ros_run_field(line, "type"));
      CHECK_EQUAL(std::string("ace/robot_left_base"), ros_run_field(line, "frame"));
      // The xArm7 model's joints; the xArm reports no Ability hand joints.
      CHECK_EQUAL(std::string("joint1,joint2,joint3,joint4,joint5,joint6,joint7"),
                  ros_run_field(line, "names"));
      CHECK_EQUAL(7u, ros_run_count(ros_run_field(line, "position")));
      const long sec = std::atol(ros_run_field(line, "sec").c_str());
      CHECK_TEXT(sec >= started_s - 2 && sec <= ended_s + 2, line.c_str());  // ROS (system) time
    }
    if (!commands && ros_run_is(line, "rt/ace/robot/right/joint_commands")) {
      commands = true;
      const std::string names = ros_run_field(line, "names");
      CHECK_TEXT(names.rfind("joint1,", 0) == 0 && ros_run_count(names) > 7, line.c_str());
      CHECK_EQUAL(ros_run_count(names), ros_run_count(ros_run_field(line, "position")));
    }
    if (!keypoints && ros_run_is(line, "rt/ace/exo/left/hand_keypoints")) {
      keypoints = true;
      CHECK_EQUAL(std::string("geometry_msgs::msg::dds_::PoseArray_"), ros_run_field(line, "type"));
      CHECK_EQUAL(std::string("ace/exo_left_hand"), ros_run_field(line, "frame"));
      CHECK_EQUAL(std::string("21"), ros_run_field(line, "poses"));
    }
    if (!tf && ros_run_is(line, "rt/tf") && ros_run_field(line, "transforms") == "4") {
      tf = true;
      const std::string frames = ros_run_field(line, "frames");
      CHECK_TEXT(frames.find("ace/robot_left_base>ace/robot_left_target") != std::string::npos,
                 frames.c_str());
      CHECK_TEXT(frames.find("ace/operator>ace/exo_right_wrist") != std::string::npos,
                 frames.c_str());
    }
    if (!diagnostics && ros_run_is(line, "rt/diagnostics")) {
      diagnostics = true;
      CHECK_TEXT(ros_run_field(line, "status0").find("|ace:_run|") != std::string::npos,
                 line.c_str());
      CHECK_TEXT(ros_run_field(line, "status1").find("|ace:_robot_left_arm|") != std::string::npos,
                 line.c_str());
    }
    if (estop_sent && ros_run_is(line, "rt/diagnostics") &&
        ros_run_field(line, "status0").rfind("2|ace:_run|e-stopped", 0) == 0) {
      estopped_seen = true;
    }
    if (estop_sent && ros_run_is(line, "rt/ace/robot/right/joint_commands")) {
      commanded_after.push_back(ros_run_field(line, "position"));
    }
  }
  CHECK(joints && commands && keypoints && tf && diagnostics);
  CHECK(estop_sent);
  CHECK_TEXT(estopped_seen, "/diagnostics reported the e-stop");
  // Nothing new was commanded once the stop had taken effect (the first 0.3 s allowed for it).
  CHECK_TEXT(commanded_after.size() > 60, std::to_string(commanded_after.size()).c_str());
  for (std::size_t i = 30; i < commanded_after.size(); ++i) {
    CHECK_EQUAL(commanded_after[30], commanded_after[i]);
  }
  // The run heard all five e-stops and stopped the robot. Every write took a preallocated
  // sample (under CPU contention Cyclone's own transmit path may still take a few allocations
  // when its free lists run short: docs/ros2.md; the test machine is shared).
  CHECK_TEXT(summary.find("5 external e-stops") != std::string::npos, summary.c_str());
  CHECK_TEXT(summary.find(" 0 without a free preallocated sample") != std::string::npos,
             summary.c_str());
  CHECK_TEXT(summary.find("estop: emergency stop") != std::string::npos, summary.c_str());
}
