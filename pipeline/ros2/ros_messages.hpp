#pragma once
// The ROS 2 messages ace-rt publishes, each with the storage its strings and sequences point
// into, sized once at configure. fill() then only copies numbers and bounded text into that
// storage: it never allocates, so the topics' thread publishes without touching the heap.

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "hal/dds/ros2_types.hpp"
#include "pipeline/ros2/ros_frame.hpp"

namespace ace::ros2 {

// CLOCK_MONOTONIC stamps become ROS time (the system clock, as rclcpp's default clock) by the
// offset between the two clocks, measured once per publishing cycle.
dds::ros::Time ros_time(Nanos monotonic, Nanos realtime_minus_monotonic) noexcept;

// sensor_msgs/JointState: names fixed at configure, positions per fill (velocity and effort
// empty, which JointState allows).
class JointStateMessage {
 public:
  void configure(const std::string& frame, const std::vector<std::string>& names);
  const dds::ros::JointState& fill(dds::ros::Time stamp, const double* positions) noexcept;
  const dds::ros::JointState& message() const noexcept { return msg_; }
  std::size_t joints() const noexcept { return position_.size(); }

 private:
  std::string frame_;
  std::vector<std::string> names_;
  std::vector<char*> name_ptrs_;
  std::vector<double> position_;
  dds::ros::JointState msg_{};
};

// geometry_msgs/PoseStamped.
class PoseStampedMessage {
 public:
  void configure(const std::string& frame);
  const dds::ros::PoseStamped& fill(dds::ros::Time stamp, const RosPose& pose) noexcept;
  const dds::ros::PoseStamped& message() const noexcept { return msg_; }

 private:
  std::string frame_;
  dds::ros::PoseStamped msg_{};
};

// geometry_msgs/PoseArray of the 21 hand keypoints: positions in the hand's wrist frame, unit
// orientations (a keypoint has no orientation; identity is PoseArray's way to say so).
class KeypointsMessage {
 public:
  static constexpr std::size_t kKeypoints = 21;
  void configure(const std::string& frame);
  const dds::ros::PoseArray& fill(dds::ros::Time stamp,
                                  const std::array<std::array<float, 3>, 21>& points) noexcept;
  const dds::ros::PoseArray& message() const noexcept { return msg_; }

 private:
  std::string frame_;
  std::array<dds::ros::Pose, kKeypoints> poses_{};
  dds::ros::PoseArray msg_{};
};

// tf2_msgs/TFMessage: up to kMaxTransforms named parent -> child transforms; each fill sends
// the valid ones.
class TransformsMessage {
 public:
  static constexpr std::size_t kMaxTransforms = 4;
  // Returns the slot of a new transform (configure time).
  std::size_t add(const std::string& parent, const std::string& child);
  void begin() noexcept {
    msg_.transforms.buffer = entries_.data();  // the object may have moved since configure
    msg_.transforms.length = 0;
  }
  void put(std::size_t slot, dds::ros::Time stamp, const RosPose& pose) noexcept;
  const dds::ros::TFMessage& message() const noexcept { return msg_; }
  std::size_t slots() const noexcept { return count_; }

 private:
  std::array<std::string, kMaxTransforms> parent_;
  std::array<std::string, kMaxTransforms> child_;
  std::size_t count_ = 0;
  std::array<dds::ros::TransformStamped, kMaxTransforms> entries_{};
  dds::ros::TFMessage msg_{};
};

// diagnostic_msgs/DiagnosticArray with fixed-capacity text: longer text is cut, never grown.
class DiagnosticsMessage {
 public:
  static constexpr std::size_t kMaxStatuses = 4;
  static constexpr std::size_t kMaxValues = 8;
  static constexpr std::size_t kName = 64;
  static constexpr std::size_t kMessage = 256;
  static constexpr std::size_t kKey = 32;
  static constexpr std::size_t kValue = 128;

  DiagnosticsMessage();
  DiagnosticsMessage(const DiagnosticsMessage&) = delete;
  DiagnosticsMessage& operator=(const DiagnosticsMessage&) = delete;

  void begin(dds::ros::Time stamp) noexcept;
  // Adds a status (false when all kMaxStatuses are used).
  bool status(std::uint8_t level, const char* name, const char* message,
              const char* hardware_id) noexcept;
  // Adds a key/value to the last status (false when there is none or it is full).
  bool value(const char* key, const char* text) noexcept;
  const dds::ros::DiagnosticArray& message() const noexcept { return msg_; }
  // Every text at its capacity: the largest message this can send (the writer's pool is sized
  // from it).
  void fill_largest() noexcept;

 private:
  struct StatusText {
    std::array<char, kName> name{};
    std::array<char, kMessage> message{};
    std::array<char, kName> hardware_id{};
    std::array<std::array<char, kKey>, kMaxValues> keys{};
    std::array<std::array<char, kValue>, kMaxValues> values{};
    std::array<dds::ros::KeyValue, kMaxValues> pairs{};
  };
  std::array<char, kName> frame_{};
  std::array<StatusText, kMaxStatuses> text_{};
  std::array<dds::ros::DiagnosticStatus, kMaxStatuses> statuses_{};
  dds::ros::DiagnosticArray msg_{};
};

}  // namespace ace::ros2
