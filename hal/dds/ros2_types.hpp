#pragma once
// The ROS 2 messages of hal/dds/idl/ros2_msgs.idl as plain C++ structs with exactly the memory
// layout of the C structs idlc generates (the Cyclone binding checks every size and offset at
// compile time), so that code building them compiles without Cyclone DDS. Strings and sequence
// buffers point at storage the caller owns (release false): Cyclone only reads them on write.

#include <cstddef>
#include <cstdint>

#include "hal/dds/unitree_types.hpp"

namespace ace::dds::ros {

template <class T>
using Sequence = go::Sequence<T>;

struct Time {
  std::int32_t sec;
  std::uint32_t nanosec;
};
struct Header {
  Time stamp;
  char* frame_id;
};
struct Bool {
  bool data;
};
struct JointState {
  Header header;
  Sequence<char*> name;
  Sequence<double> position;
  Sequence<double> velocity;
  Sequence<double> effort;
};
struct Point {
  double x, y, z;
};
struct Vector3 {
  double x, y, z;
};
struct Quaternion {
  double x, y, z, w;
};
struct Pose {
  Point position;
  Quaternion orientation;
};
struct PoseStamped {
  Header header;
  Pose pose;
};
struct PoseArray {
  Header header;
  Sequence<Pose> poses;
};
struct Transform {
  Vector3 translation;
  Quaternion rotation;
};
struct TransformStamped {
  Header header;
  char* child_frame_id;
  Transform transform;
};
struct TFMessage {
  Sequence<TransformStamped> transforms;
};
struct KeyValue {
  char* key;
  char* value;
};
// diagnostic_msgs/msg/DiagnosticStatus level constants.
enum DiagnosticLevel : std::uint8_t { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };
struct DiagnosticStatus {
  std::uint8_t level;
  char* name;
  char* message;
  char* hardware_id;
  Sequence<KeyValue> values;
};
struct DiagnosticArray {
  Header header;
  Sequence<DiagnosticStatus> status;
};

}  // namespace ace::dds::ros
