#include "calib/workspace_recorder.hpp"

#include <cmath>
#include <cstdio>

namespace ace::calib {

namespace {
std::string cm(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f cm", metres * 100.0);
  return buf;
}
}  // namespace

Status WorkspacePlan::validate() const {
  if (!(seconds > 0.0) || !std::isfinite(seconds)) {
    return Status::error("workspace recording: the duration must be > 0 s");
  }
  if (!(min_half_extent > 0.0) || !std::isfinite(min_half_extent)) {
    return Status::error("workspace recording: the smallest half-extent must be > 0 m");
  }
  if (!robot_center.allFinite() || !(robot_radius > 0.0) || !std::isfinite(robot_radius)) {
    return Status::error(
        "workspace recording: the robot centre must be finite and its radius > 0 m");
  }
  return Status::ok();
}

Status WorkspaceRecorder::configure(const kinematics::ModelSpec& exo_model, const std::string& arm,
                                    const WorkspacePlan& plan) {
  if (Status s = plan.validate(); !s) return s;
  if (arm != "left" && arm != "right") {
    return Status::error("workspace recording: the arm must be left or right");
  }
  if (Status s = model_.build(exo_model); !s) return s;
  if (model_.dof() != static_cast<int>(dxl::kExoJoints)) {
    return Status::error("workspace recording: model '" + model_.name() + "' has " +
                         std::to_string(model_.dof()) + " joints; the exoskeleton arm has " +
                         std::to_string(dxl::kExoJoints));
  }
  plan_ = plan;
  arm_ = arm;
  calibrator_.reset();
  progress_ = WorkspaceProgress{};
  last_sequence_ = 0;
  first_stamp_ns_ = 0;
  configured_ = true;
  return Status::ok();
}

WorkspaceProgress WorkspaceRecorder::feed(const dxl::ExoSample& sample) noexcept {
  if (!configured_ || progress_.done || sample.sequence == 0 || sample.sequence == last_sequence_) {
    return progress_;
  }
  last_sequence_ = sample.sequence;
  Eigen::Matrix<double, 6, 1> q;
  for (std::size_t j = 0; j < dxl::kExoJoints; ++j) q[static_cast<int>(j)] = sample.q_rad[j];
  if (!kinematics::forward_kinematics(model_, data_, q)) return progress_;
  wrist_.position = data_.tip_position;
  wrist_.rotation = data_.tip_rotation;
  if (calibrator_.samples() == 0) first_stamp_ns_ = sample.stamp_ns;
  calibrator_.add(wrist_);
  progress_.samples = calibrator_.samples();
  progress_.extent = calibrator_.position_max() - calibrator_.position_min();
  progress_.fraction =
      std::fmin(1.0, static_cast<double>(sample.stamp_ns - first_stamp_ns_) * 1e-9 / plan_.seconds);
  progress_.done = progress_.fraction >= 1.0;
  return progress_;
}

Status WorkspaceRecorder::result(WorkspaceCalibration& out) const {
  if (!configured_) return Status::error("workspace recording: not configured");
  static const char* const kAxis[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    if (calibrator_.samples() < 2 || !(0.5 * progress_.extent[i] >= plan_.min_half_extent)) {
      return Status::error(std::string("workspace recording: the wrist moved only ") +
                           cm(progress_.extent[i]) + " along " + kAxis[i] + " (at least " +
                           cm(2.0 * plan_.min_half_extent) +
                           " needed); sweep the whole comfortable range and try again");
    }
  }
  WorkspaceCalibration c;
  c.arm = arm_;
  c.robot = plan_.robot;
  c.samples = calibrator_.samples();
  c.position_min = calibrator_.position_min();
  c.position_max = calibrator_.position_max();
  c.rotation_min = calibrator_.rotation_min();
  c.rotation_max = calibrator_.rotation_max();
  c.robot_center = plan_.robot_center;
  c.robot_radius = plan_.robot_radius;
  if (Status s = compute_mapping(c); !s) return s;
  out = c;
  return Status::ok();
}

}  // namespace ace::calib
