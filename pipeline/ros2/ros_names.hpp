#pragma once
// ROS 2 names of ace-rt's topics and frames. A ROS topic /a/b travels as the DDS topic "rt/a/b"
// (ROS 2 design article 140, the rmw implementations); ros2 topic list shows only DDS topics
// with that prefix. The namespace is a fully qualified ROS name ("/ace", "/lab/rig_1"): tokens
// of letters, digits and underscores, none starting with a digit, joined by single slashes.

#include <string>

#include "firmware_like/status.hpp"

namespace ace::ros2 {

// A clear error naming the rule a namespace breaks.
Status check_namespace(const std::string& ns);
// "/ace" + "robot/left/joint_states" -> "/ace/robot/left/joint_states" ("/" + name at the root).
std::string ros_topic(const std::string& ns, const std::string& name);
// The DDS topic of a ROS topic: "rt" + ros topic.
std::string dds_topic(const std::string& ros_name);
// The tf frame of `name` in the namespace: "/ace" + "operator" -> "ace/operator" (tf2 frame ids
// carry no leading slash); "operator" at the root namespace.
std::string frame_id(const std::string& ns, const std::string& name);

}  // namespace ace::ros2
