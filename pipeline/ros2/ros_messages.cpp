#include "pipeline/ros2/ros_messages.hpp"

#include <cstring>

namespace ace::ros2 {
namespace {

template <std::size_t N>
void copy_text(std::array<char, N>& to, const char* from) noexcept {
  std::size_t n = from != nullptr ? std::strlen(from) : 0;
  if (n > N - 1) n = N - 1;
  if (n > 0) std::memcpy(to.data(), from, n);
  to[n] = '\0';
}

template <std::size_t N>
void fill_text(std::array<char, N>& to) noexcept {
  std::memset(to.data(), 'x', N - 1);
  to[N - 1] = '\0';
}

template <class T>
dds::ros::Sequence<T> view(T* buffer, std::uint32_t length) noexcept {
  return {length, length, buffer, false};
}

}  // namespace

dds::ros::Time ros_time(Nanos monotonic, Nanos realtime_minus_monotonic) noexcept {
  Nanos t = monotonic + realtime_minus_monotonic;
  if (t < 0) t = 0;
  return {static_cast<std::int32_t>(t / kNanosPerSecond),
          static_cast<std::uint32_t>(t % kNanosPerSecond)};
}

void JointStateMessage::configure(const std::string& frame, const std::vector<std::string>& names) {
  frame_ = frame;
  names_ = names;
  name_ptrs_.clear();
  for (std::string& n : names_) name_ptrs_.push_back(n.data());
  position_.assign(names_.size(), 0.0);
  msg_ = {};
  msg_.header.frame_id = frame_.data();
  const auto count = static_cast<std::uint32_t>(names_.size());
  msg_.name = view(name_ptrs_.data(), count);
  msg_.position = view(position_.data(), count);
  msg_.velocity = view<double>(nullptr, 0);
  msg_.effort = view<double>(nullptr, 0);
}

const dds::ros::JointState& JointStateMessage::fill(dds::ros::Time stamp,
                                                    const double* positions) noexcept {
  msg_.header.stamp = stamp;
  msg_.header.frame_id = frame_.data();  // the object may have moved since configure
  for (std::size_t i = 0; i < position_.size(); ++i) position_[i] = positions[i];
  return msg_;
}

void PoseStampedMessage::configure(const std::string& frame) {
  frame_ = frame;
  msg_ = {};
  msg_.header.frame_id = frame_.data();
  msg_.pose.orientation.w = 1.0;
}

const dds::ros::PoseStamped& PoseStampedMessage::fill(dds::ros::Time stamp,
                                                      const RosPose& pose) noexcept {
  msg_.header.stamp = stamp;
  msg_.header.frame_id = frame_.data();
  msg_.pose.position = {pose.position[0], pose.position[1], pose.position[2]};
  msg_.pose.orientation = {pose.rotation[0], pose.rotation[1], pose.rotation[2], pose.rotation[3]};
  return msg_;
}

void KeypointsMessage::configure(const std::string& frame) {
  frame_ = frame;
  for (dds::ros::Pose& p : poses_) p = {{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 1.0}};
  msg_ = {};
  msg_.header.frame_id = frame_.data();
  msg_.poses = view(poses_.data(), static_cast<std::uint32_t>(kKeypoints));
}

const dds::ros::PoseArray& KeypointsMessage::fill(
    dds::ros::Time stamp, const std::array<std::array<float, 3>, 21>& points) noexcept {
  msg_.header.stamp = stamp;
  msg_.header.frame_id = frame_.data();
  msg_.poses.buffer = poses_.data();
  for (std::size_t i = 0; i < kKeypoints; ++i) {
    poses_[i].position = {points[i][0], points[i][1], points[i][2]};
  }
  return msg_;
}

std::size_t TransformsMessage::add(const std::string& parent, const std::string& child) {
  const std::size_t slot = count_++;
  parent_[slot] = parent;
  child_[slot] = child;
  msg_.transforms = view(entries_.data(), 0);
  msg_.transforms.maximum = static_cast<std::uint32_t>(kMaxTransforms);
  return slot;
}

void TransformsMessage::put(std::size_t slot, dds::ros::Time stamp, const RosPose& pose) noexcept {
  if (slot >= count_) return;
  dds::ros::TransformStamped& t = entries_[msg_.transforms.length++];
  t.header.stamp = stamp;
  t.header.frame_id = parent_[slot].data();
  t.child_frame_id = child_[slot].data();
  t.transform.translation = {pose.position[0], pose.position[1], pose.position[2]};
  t.transform.rotation = {pose.rotation[0], pose.rotation[1], pose.rotation[2], pose.rotation[3]};
}

DiagnosticsMessage::DiagnosticsMessage() {
  msg_.header.frame_id = frame_.data();
  for (std::size_t i = 0; i < kMaxStatuses; ++i) {
    StatusText& t = text_[i];
    for (std::size_t k = 0; k < kMaxValues; ++k) {
      t.pairs[k] = {t.keys[k].data(), t.values[k].data()};
    }
    statuses_[i] = {dds::ros::kOk, t.name.data(), t.message.data(), t.hardware_id.data(),
                    view(t.pairs.data(), 0)};
    statuses_[i].values.maximum = static_cast<std::uint32_t>(kMaxValues);
  }
  msg_.status = view(statuses_.data(), 0);
  msg_.status.maximum = static_cast<std::uint32_t>(kMaxStatuses);
}

void DiagnosticsMessage::begin(dds::ros::Time stamp) noexcept {
  frame_[0] = '\0';  // diagnostics carry no frame
  msg_.header.stamp = stamp;
  msg_.status.length = 0;
}

bool DiagnosticsMessage::status(std::uint8_t level, const char* name, const char* message,
                                const char* hardware_id) noexcept {
  if (msg_.status.length >= kMaxStatuses) return false;
  const std::size_t i = msg_.status.length++;
  copy_text(text_[i].name, name);
  copy_text(text_[i].message, message);
  copy_text(text_[i].hardware_id, hardware_id);
  statuses_[i].level = level;
  statuses_[i].values.length = 0;
  return true;
}

bool DiagnosticsMessage::value(const char* key, const char* text) noexcept {
  if (msg_.status.length == 0) return false;
  const std::size_t i = msg_.status.length - 1;
  dds::ros::Sequence<dds::ros::KeyValue>& v = statuses_[i].values;
  if (v.length >= kMaxValues) return false;
  copy_text(text_[i].keys[v.length], key);
  copy_text(text_[i].values[v.length], text);
  ++v.length;
  return true;
}

void DiagnosticsMessage::fill_largest() noexcept {
  fill_text(frame_);
  msg_.status.length = static_cast<std::uint32_t>(kMaxStatuses);
  for (std::size_t i = 0; i < kMaxStatuses; ++i) {
    StatusText& t = text_[i];
    fill_text(t.name);
    fill_text(t.message);
    fill_text(t.hardware_id);
    for (std::size_t k = 0; k < kMaxValues; ++k) {
      fill_text(t.keys[k]);
      fill_text(t.values[k]);
    }
    statuses_[i].values.length = static_cast<std::uint32_t>(kMaxValues);
  }
}

}  // namespace ace::ros2
