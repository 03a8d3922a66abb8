#include "pipeline/mapping/workspace_calibration.hpp"

#include "pipeline/mapping/euler.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace ace::mapping {

namespace {
std::string number_text(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
}  // namespace

void WorkspaceCalibrator::reset() {
  samples_ = 0;
}

void WorkspaceCalibrator::add(const Pose& wrist) {
  if (!all_finite(wrist)) return;
  if (samples_ == 0) {
    first_rotation_ = wrist.rotation;
    pos_min_ = pos_max_ = wrist.position;
    rot_min_ = rot_max_ = Eigen::Vector3d::Zero();
    samples_ = 1;
    return;
  }
  // Same world-frame delta as the mapper's rotation mapping.
  const Eigen::Vector3d rpy = euler_sxyz(wrist.rotation * first_rotation_.transpose());
  pos_min_ = pos_min_.cwiseMin(wrist.position);
  pos_max_ = pos_max_.cwiseMax(wrist.position);
  rot_min_ = rot_min_.cwiseMin(rpy);
  rot_max_ = rot_max_.cwiseMax(rpy);
  ++samples_;
}

Status WorkspaceCalibrator::human_extent(Eigen::Vector3d& center, double& radius) const {
  if (samples_ < 2)
    return Status::error("workspace calibration needs at least 2 wrist samples (got " +
                         number_text(static_cast<double>(samples_)) + ")");
  center = 0.5 * (pos_max_ + pos_min_);
  radius = (pos_max_ - center).minCoeff();
  if (!(radius > 0.0))
    return Status::error(
        "workspace calibration: the operator did not move along every axis "
        "(smallest half-extent " +
        number_text(radius) + " m)");
  return Status::ok();
}

Status WorkspaceCalibrator::compute_workspace(const Eigen::Vector3d& robot_center,
                                              double robot_radius, WorkspaceMapping& out) const {
  if (!(robot_radius > 0.0 && std::isfinite(robot_radius)) || !robot_center.allFinite())
    return Status::error("workspace calibration: robot radius must be > 0 m (got " +
                         number_text(robot_radius) + ") and the centre finite");
  WorkspaceMapping m;
  if (Status s = human_extent(m.human_center, m.human_radius); !s) return s;
  m.control_scale = robot_radius / m.human_radius;
  m.offset = robot_center - m.control_scale * m.human_center;
  m.target_center = robot_center;
  out = m;
  return Status::ok();
}

Status WorkspaceCalibrator::compute_task(const Eigen::Vector3d& task_center,
                                         double task_control_scale, WorkspaceMapping& out) const {
  if (!(task_control_scale > 0.0 && std::isfinite(task_control_scale)) || !task_center.allFinite())
    return Status::error("workspace calibration: task control scale must be > 0 (got " +
                         number_text(task_control_scale) + ") and the task centre finite");
  WorkspaceMapping m;
  if (Status s = human_extent(m.human_center, m.human_radius); !s) return s;
  m.control_scale = task_control_scale;
  m.offset = task_center - m.control_scale * m.human_center;
  m.target_center = task_center;
  out = m;
  return Status::ok();
}

Status WorkspaceCalibrator::compute_rotation(const Eigen::Vector3d& task_range,
                                             RotationMapping& out) const {
  if (samples_ < 2) return Status::error("rotation calibration needs at least 2 wrist samples");
  if (!(task_range.allFinite() && (task_range.array() > 0.0).all()))
    return Status::error("rotation calibration: every task range must be > 0 rad");
  static const char* const kAxis[3] = {"roll", "pitch", "yaw"};
  RotationMapping m;
  for (int i = 0; i < 3; ++i) {
    const double human_range = rot_max_[i] - rot_min_[i];
    if (!(human_range > 0.0))
      return Status::error(std::string("rotation calibration: the operator did not turn in ") +
                           kAxis[i]);
    m.scale[i] = task_range[i] / human_range;
    m.offset[i] = -m.scale[i] * 0.5 * (rot_max_[i] + rot_min_[i]);
  }
  out = m;
  return Status::ok();
}

}  // namespace ace::mapping
