#include "pipeline/app/sim_arm.hpp"

#include <algorithm>

namespace ace::app {

using robot::RobotError;

Status SimArm::on_configure() {
  if (config_.arm_count > robot::kMaxArmJoints || config_.hand_count > robot::kMaxHandJoints) {
    return Status::error("sim arm: too many joints");
  }
  if (cut_.load(std::memory_order_relaxed)) {
    note_error(RobotError::ConnectRefused);
    return Status::error("sim arm: link is cut");
  }
  state_ = robot::RobotState{};
  state_.arm_count = config_.arm_count;
  state_.hand_count = config_.hand_count;
  state_.arm = config_.initial;
  target_.arm_count = config_.arm_count;
  target_.hand_count = config_.hand_count;
  target_.arm = config_.initial;
  last_integrated_ = monotonic_now();
  state_.stamp = last_integrated_;
  state_.sequence = 1;
  return Status::ok();
}

void SimArm::integrate(Nanos now) noexcept {
  const double dt = static_cast<double>(now - last_integrated_) * 1e-9;
  last_integrated_ = now;
  if (dt <= 0) return;
  const double step = config_.joint_speed * dt;
  for (std::size_t i = 0; i < config_.arm_count; ++i) {
    const double d = target_.arm[i] - state_.arm[i];
    state_.arm[i] += std::clamp(d, -step, step);
  }
  for (std::size_t i = 0; i < config_.hand_count; ++i) state_.hand[i] = target_.hand[i];
}

RobotError SimArm::on_send(const robot::RobotCommand& command) noexcept {
  if (cut_.load(std::memory_order_relaxed)) return RobotError::PeerClosed;
  if (command.arm_count != config_.arm_count) return RobotError::BadCommand;
  const Nanos now = monotonic_now();
  integrate(now);
  target_.arm = command.arm;
  target_.hand = command.hand;
  log_[commands_ % kLog] = Logged{now, command};
  ++commands_;
  return RobotError::None;
}

RobotError SimArm::on_poll(robot::RobotState& out) noexcept {
  if (cut_.load(std::memory_order_relaxed)) return RobotError::PeerClosed;
  const Nanos now = monotonic_now();
  integrate(now);
  state_.stamp = now;
  ++state_.sequence;
  out = state_;
  return RobotError::None;
}

RobotError SimArm::on_safe_stop() noexcept {
  integrate(monotonic_now());
  target_.arm = state_.arm;  // stop where it is
  ++stops_;
  return RobotError::None;
}

}  // namespace ace::app
