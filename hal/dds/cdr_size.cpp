// XCDR1 sizes of the ROS 2 messages (hal/dds/ros2_types.hpp), member by member in IDL order.

#include "hal/dds/cdr_size.hpp"

#include <cstring>

#include "hal/dds/ros2_types.hpp"

namespace ace::dds {
namespace {

class CdrSizer {
 public:
  std::size_t size() const noexcept { return n_; }
  void primitive(std::size_t bytes) noexcept { n_ = (n_ + bytes - 1) / bytes * bytes + bytes; }
  void u32() noexcept { primitive(4); }
  void f64() noexcept { primitive(8); }
  void u8() noexcept { primitive(1); }
  void string(const char* s) noexcept {
    u32();  // length, the terminating NUL included
    n_ += (s != nullptr ? std::strlen(s) : 0) + 1;
  }
  void header(const ros::Header& h) noexcept {
    u32();  // stamp.sec
    u32();  // stamp.nanosec
    string(h.frame_id);
  }
  void doubles(const ros::Sequence<double>& s) noexcept {
    u32();
    for (std::uint32_t i = 0; i < s.length; ++i) f64();
  }
  void doubles(int n) noexcept {
    for (int i = 0; i < n; ++i) f64();
  }
  // A Pose or a Transform: three doubles (position or translation), then a quaternion.
  void pose() noexcept { doubles(3 + 4); }

 private:
  std::size_t n_ = 0;
};

std::size_t joint_state(const ros::JointState& m) noexcept {
  CdrSizer z;
  z.header(m.header);
  z.u32();
  for (std::uint32_t i = 0; i < m.name.length; ++i) z.string(m.name.buffer[i]);
  z.doubles(m.position);
  z.doubles(m.velocity);
  z.doubles(m.effort);
  return z.size();
}

std::size_t pose_stamped(const ros::PoseStamped& m) noexcept {
  CdrSizer z;
  z.header(m.header);
  z.pose();
  return z.size();
}

std::size_t pose_array(const ros::PoseArray& m) noexcept {
  CdrSizer z;
  z.header(m.header);
  z.u32();
  for (std::uint32_t i = 0; i < m.poses.length; ++i) z.pose();
  return z.size();
}

std::size_t tf_message(const ros::TFMessage& m) noexcept {
  CdrSizer z;
  z.u32();
  for (std::uint32_t i = 0; i < m.transforms.length; ++i) {
    const ros::TransformStamped& t = m.transforms.buffer[i];
    z.header(t.header);
    z.string(t.child_frame_id);
    z.pose();
  }
  return z.size();
}

std::size_t diagnostic_array(const ros::DiagnosticArray& m) noexcept {
  CdrSizer z;
  z.header(m.header);
  z.u32();
  for (std::uint32_t i = 0; i < m.status.length; ++i) {
    const ros::DiagnosticStatus& s = m.status.buffer[i];
    z.u8();
    z.string(s.name);
    z.string(s.message);
    z.string(s.hardware_id);
    z.u32();
    for (std::uint32_t k = 0; k < s.values.length; ++k) {
      z.string(s.values.buffer[k].key);
      z.string(s.values.buffer[k].value);
    }
  }
  return z.size();
}

}  // namespace

std::size_t cdr_size(TypeId type, const void* sample) noexcept {
  switch (type) {
    case TypeId::RosBool:
      return 1;
    case TypeId::RosJointState:
      return joint_state(*static_cast<const ros::JointState*>(sample));
    case TypeId::RosPoseStamped:
      return pose_stamped(*static_cast<const ros::PoseStamped*>(sample));
    case TypeId::RosPoseArray:
      return pose_array(*static_cast<const ros::PoseArray*>(sample));
    case TypeId::RosTFMessage:
      return tf_message(*static_cast<const ros::TFMessage*>(sample));
    case TypeId::RosDiagnosticArray:
      return diagnostic_array(*static_cast<const ros::DiagnosticArray*>(sample));
    default:
      return 0;
  }
}

}  // namespace ace::dds
