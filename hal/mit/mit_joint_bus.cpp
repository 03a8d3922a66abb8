#include "hal/mit/mit_joint_bus.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hal/mit/mit_motor_sim.hpp"

namespace ace::mit {

Status MitJointBus::configure(can::Transport& bus, std::span<const JointConfig> joints,
                              Nanos stale_after) {
  if (joints.empty() || joints.size() > kMaxJoints) {
    return Status::error("an MIT joint bus has 1 to " + std::to_string(kMaxJoints) + " joints");
  }
  if (stale_after <= 0) return Status::error("stale_after must be positive");
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointConfig& j = joints[i];
    const std::string where =
        "joint " + std::to_string(i) + " (motor id " + std::to_string(j.motor_id) + ")";
    if (Status s = j.ranges.validate(); !s) return std::move(s).context(where);
    if (j.sign != 1.0 && j.sign != -1.0) return Status::error(where + ": sign must be 1 or -1");
    if (!std::isfinite(j.offset) || !std::isfinite(j.kp) || !std::isfinite(j.kd) ||
        !std::isfinite(j.damping_kd) || j.kp < 0 || j.kd < 0 || j.damping_kd < 0) {
      return Status::error(where + ": offset and gains must be finite, gains >= 0");
    }
    if (j.motor_id == MitMotorBusSim::kReplyId) {
      // Replies name the motor in one data byte, so ids are 1..255; 0 is the host's own.
      return Status::error(where + ": motor ids are 1..255 (0 is the host's reply id)");
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (joints[k].motor_id == j.motor_id) return Status::error(where + ": duplicate motor id");
    }
  }
  const can::Filter replies[] = {{MitMotorBusSim::kReplyId, can::kStandardIdMask, false}};
  if (Status s = bus.set_filters(replies); !s) return s;
  bus_ = &bus;
  count_ = joints.size();
  std::copy(joints.begin(), joints.end(), joints_.begin());
  meas_ = {};
  stale_after_ = stale_after;
  return Status::ok();
}

int MitJointBus::send_payload(std::size_t joint, const Payload& payload) noexcept {
  can::Frame f;
  f.id = joints_[joint].motor_id;
  f.len = 8;
  std::copy(payload.begin(), payload.end(), f.data.begin());
  return bus_->send(f) == can::SendResult::Sent ? 0 : 1;
}

int MitJointBus::enter_motor_mode() noexcept {
  int refused = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    refused += send_payload(i, encode_special(Special::EnterMotorMode));
  }
  return refused;
}

int MitJointBus::exit_motor_mode() noexcept {
  int refused = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    refused += send_payload(i, encode_special(Special::ExitMotorMode));
  }
  return refused;
}

int MitJointBus::send_targets(std::span<const double> position, std::span<const double> velocity,
                              std::span<const double> torque) noexcept {
  if (position.size() < count_ || velocity.size() < count_ || torque.size() < count_) return -1;
  int refused = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    const JointConfig& j = joints_[i];
    const Command c{j.sign * position[i] + j.offset, j.sign * velocity[i], j.kp, j.kd,
                    j.sign * torque[i]};
    refused += send_payload(i, encode_command(j.ranges, c));
  }
  return refused;
}

int MitJointBus::send_damping() noexcept {
  int refused = 0;
  for (std::size_t i = 0; i < count_; ++i) {
    const Command c{0.0, 0.0, 0.0, joints_[i].damping_kd, 0.0};
    refused += send_payload(i, encode_command(joints_[i].ranges, c));
  }
  return refused;
}

void MitJointBus::poll(Nanos now) noexcept {
  can::Frame f;
  while (bus_ != nullptr && bus_->receive(f) == can::ReceiveResult::Frame) {
    if (f.id != MitMotorBusSim::kReplyId || f.extended || f.len < 6) continue;
    for (std::size_t i = 0; i < count_; ++i) {
      const JointConfig& j = joints_[i];
      if (f.data[0] != j.motor_id) continue;
      Reply r;
      if (!decode_reply(j.ranges, std::span<const std::uint8_t>(f.data.data(), f.len), r)) break;
      JointMeasurement& m = meas_[i];
      m.position = (r.position - j.offset) * j.sign;
      m.velocity = r.velocity * j.sign;
      m.torque = r.torque * j.sign;
      m.stamp = now;
      ++m.replies;
      break;
    }
  }
}

bool MitJointBus::stale(std::size_t joint, Nanos now) const noexcept {
  const JointMeasurement& m = meas_[joint];
  return m.replies == 0 || now - m.stamp > stale_after_;
}

bool MitJointBus::any_stale(Nanos now) const noexcept {
  for (std::size_t i = 0; i < count_; ++i) {
    if (stale(i, now)) return true;
  }
  return false;
}

}  // namespace ace::mit
