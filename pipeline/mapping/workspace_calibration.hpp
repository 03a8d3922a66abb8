#pragma once
// Workspace calibration from the operator's range of motion (ACE paper, Appendix A).
// The calibrator keeps running per-axis extrema of the wrist position, and of the static-XYZ
// Euler angles of the wrist rotation relative to the first sample, in O(1) memory; add() is
// allocation-free. The compute_* calls turn the extrema into the paper's mappings.

#include "firmware_like/status.hpp"
#include "pipeline/mapping/pose.hpp"

#include <Eigen/Dense>

#include <cstdint>

namespace ace::mapping {

// Position mapping mapped = control_scale * p + offset (Algorithms 1 and 2), which is Eq. 1
// with c_h = human_center and c_t = offset + control_scale * human_center.
struct WorkspaceMapping {
  Eigen::Vector3d human_center = Eigen::Vector3d::Zero();  // [m] operator frame
  double human_radius = 0.0;                               // [m]
  double control_scale = 1.0;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();         // [m]
  Eigen::Vector3d target_center = Eigen::Vector3d::Zero();  // [m] robot or task centre
  Eigen::Vector3d map(const Eigen::Vector3d& p) const { return control_scale * p + offset; }
};

// Rotation mapping mapped = scale * angle + offset per axis (roll, pitch, yaw) (Algorithm 3).
struct RotationMapping {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // [rad]
  Eigen::Vector3d map(const Eigen::Vector3d& rpy) const { return scale.cwiseProduct(rpy) + offset; }
};

class WorkspaceCalibrator {
 public:
  void reset();
  // Non-finite samples are ignored.
  void add(const Pose& wrist);
  std::uint64_t samples() const { return samples_; }
  const Eigen::Vector3d& position_min() const { return pos_min_; }
  const Eigen::Vector3d& position_max() const { return pos_max_; }
  const Eigen::Vector3d& rotation_min() const { return rot_min_; }  // [rad] roll, pitch, yaw
  const Eigen::Vector3d& rotation_max() const { return rot_max_; }

  // Algorithm 1: control_scale = robot_radius / human_radius, offset = robot_center -
  // control_scale * human_center, human_radius = the smallest half-extent over x, y, z.
  Status compute_workspace(const Eigen::Vector3d& robot_center, double robot_radius,
                           WorkspaceMapping& out) const;
  // Algorithm 2: the task's own control scale, centred on the task centre.
  Status compute_task(const Eigen::Vector3d& task_center, double task_control_scale,
                      WorkspaceMapping& out) const;
  // Algorithm 3 (as intended; docs/mapping.md): the operator's range on each axis maps onto
  // the task range centred on zero: scale = task_range / human_range, offset = -scale * mid.
  Status compute_rotation(const Eigen::Vector3d& task_range, RotationMapping& out) const;

 private:
  Status human_extent(Eigen::Vector3d& center, double& radius) const;

  std::uint64_t samples_ = 0;
  Eigen::Matrix3d first_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d pos_min_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos_max_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rot_min_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rot_max_ = Eigen::Vector3d::Zero();
};

}  // namespace ace::mapping
