// ROS 2 names: the namespace rules of ROS 2 design article 140 and the DDS mangling ("rt"
// prefix) that ros2 topic list undoes.

#include "pipeline/ros2/ros_names.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::ros2;

TEST_GROUP(RosNames){};

TEST(RosNames, NamespacesFollowRosRules) {
  for (const char* good : {"/", "/ace", "/lab/rig_1", "/_private", "/A9"}) {
    CHECK_TEXT(check_namespace(good).is_ok(), good);
  }
  const struct {
    const char* ns;
    const char* says;
  } bad[] = {
      {"", "must start with '/'"},
      {"ace", "must start with '/'"},
      {"/ace/", "must not end with '/'"},
      {"/a//b", "empty token"},
      {"/1rig", "must not start with a digit"},
      {"/rig-1", "'-' is not a letter"},
      {"/rig 1", "' ' is not a letter"},
  };
  for (const auto& b : bad) {
    const ace::Status s = check_namespace(b.ns);
    CHECK_FALSE_TEXT(s.is_ok(), b.ns);
    CHECK_TEXT(s.message().find(b.says) != std::string::npos, s.message().c_str());
  }
  CHECK_FALSE(check_namespace("/" + std::string(300, 'a')).is_ok());
}

TEST(RosNames, TopicsAndFrames) {
  STRCMP_EQUAL("/ace/robot/left/joint_states",
               ros_topic("/ace", "robot/left/joint_states").c_str());
  STRCMP_EQUAL("/estop", ros_topic("/", "estop").c_str());
  // The fact sheet's example: /ace/joint_states travels as rt/ace/joint_states.
  STRCMP_EQUAL("rt/ace/joint_states", dds_topic("/ace/joint_states").c_str());
  STRCMP_EQUAL("rt/tf", dds_topic("/tf").c_str());
  STRCMP_EQUAL("ace/operator", frame_id("/ace", "operator").c_str());
  STRCMP_EQUAL("lab/rig_1/operator", frame_id("/lab/rig_1", "operator").c_str());
  STRCMP_EQUAL("operator", frame_id("/", "operator").c_str());
}
