#include "app/run/ros_tap_stage.hpp"

#include <Eigen/Geometry>

namespace ace::app {
namespace {

void set_rotation(const Eigen::Matrix3d& r, ros2::RosPose& out) noexcept {
  const Eigen::Quaterniond q(r);
  out.rotation = {q.x(), q.y(), q.z(), q.w()};
}

}  // namespace

void RosTapStage::step(const CycleInfo& cycle) noexcept {
  if (cycle.cycle % every_ != 0) return;
  frame_.stamp = cycle.start;
  const mapping::MappingOutput& mapped = in_.motion->last_output();
  for (std::size_t r = 0; r < 2; ++r) {
    ros2::RosArm& a = frame_.arm[r];
    const RobotStage* robot = in_.robots[r];
    a.enabled = robot != nullptr;
    if (robot == nullptr) continue;
    const robot::RobotState& m = robot->state();
    const robot::RobotCommand& c = robot->last_sent();
    a.arm_count = c.arm_count;
    a.hand_count = c.hand_count;
    a.measured_stamp = m.sequence > 0 ? m.stamp : 0;
    std::size_t k = 0;
    for (std::size_t j = 0; j < m.arm_count; ++j) a.measured[k++] = m.arm[j];
    if (in_.hand_measured[r]) {
      for (std::size_t j = 0; j < c.hand_count; ++j) a.measured[k++] = m.hand[j];
    }
    a.commanded_stamp = robot->sent() > 0 ? c.stamp : 0;
    k = 0;
    for (std::size_t j = 0; j < c.arm_count; ++j) a.commanded[k++] = c.arm[j];
    for (std::size_t j = 0; j < c.hand_count; ++j) a.commanded[k++] = c.hand[j];
    const mapping::ArmTarget& t = mapped.arm[r];
    a.target.valid = t.active && t.phase != mapping::ArmPhase::waiting;
    a.target.stamp = cycle.start;
    a.target.position = {t.robot.position.x(), t.robot.position.y(), t.robot.position.z()};
    set_rotation(t.robot.rotation, a.target);
  }
  for (std::size_t e = 0; e < 2; ++e) {
    ros2::RosExo& x = frame_.exo[e];
    if (!in_.exo[e]) continue;
    const WristMsg& w = in_.motion->wrist(static_cast<int>(e));
    x.wrist.valid = w.payload.valid;
    x.wrist.stamp = w.header.stamp_ns;
    x.wrist.position = w.payload.position;
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) r(i, k) = w.payload.rotation[static_cast<std::size_t>(3 * i + k)];
    set_rotation(r, x.wrist);
    const HandMsg& h = in_.motion->hand(static_cast<int>(e));
    x.hand_present = h.payload.present;
    x.hand_stamp = h.header.stamp_ns;
    x.keypoints = h.payload.keypoints;
  }
  out_.write(frame_);
  ++frames_;
}

}  // namespace ace::app
