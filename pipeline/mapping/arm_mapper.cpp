#include "pipeline/mapping/arm_mapper.hpp"

#include "pipeline/mapping/euler.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ace::mapping {

namespace {

const Eigen::Matrix3d kHalfTurnZ = Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
const Eigen::Matrix3d kReflectX = Eigen::Vector3d(-1.0, 1.0, 1.0).asDiagonal();

Pose blend(const Pose& from, const Pose& to, double w) {
  Pose out;
  out.position = from.position + w * (to.position - from.position);
  const Eigen::Quaterniond a(from.rotation);
  const Eigen::Quaterniond b(to.rotation);
  out.rotation = a.slerp(w, b).normalized().toRotationMatrix();
  return out;
}

}  // namespace

Pose mirror_pose(const Pose& pose) {
  Pose out;
  out.position = kHalfTurnZ * pose.position;
  out.rotation = kHalfTurnZ * pose.rotation;
  return out;
}

Eigen::Matrix3d mirror_delta(const Eigen::Matrix3d& delta) {
  return kReflectX * delta * kReflectX;
}

Status ArmMapper::configure(const ArmMappingConfig& arm, const MappingConfig& shared) {
  if (Status s = validate(arm, "arm"); !s) return s;
  if (shared.ramp_cycles < 1 || shared.hold_cycles < 0)
    return Status::error("mapping: hold_cycles must be >= 0 and ramp_cycles >= 1");
  config_ = arm;
  mode_ = shared.mode;
  hold_cycles_ = shared.hold_cycles;
  ramp_cycles_ = shared.ramp_cycles;
  robot_from_target_ = shared.robot_from_target;

  Pose initial;
  initial.position = arm.initial_position;
  initial.rotation = arm.initial_rotation;
  // The reference gives the initial pose before its mirror; the target frame is after it.
  initial_ = mode_ == Mode::mirror ? mirror_pose(initial) : initial;

  scale_ = arm.position_scale;
  fixed_anchor_ = mode_ == Mode::bimanual;
  fixed_scale_ = arm.position_scale;
  fixed_operator_anchor_ = arm.contact_operator_point;
  fixed_target_anchor_ = arm.contact_target_point;
  locked_ = arm.axis_lock;

  smoother_ = ExponentialSmoother(arm.filter.alpha);
  euro_position_ = OneEuroPosition({arm.filter.min_cutoff, arm.filter.beta, arm.filter.d_cutoff});
  euro_rotation_ =
      OneEuroRotation({arm.filter.min_cutoff, arm.filter.beta_rotation, arm.filter.d_cutoff});

  workspace_used_ = false;
  hold_pose_ = initial_;
  phase_ = ArmPhase::waiting;
  pending_ = 0;
  pending_lock_ = {-1, -1, -1};
  ramping_ = false;
  published_ = initial_;
  configured_ = true;
  return Status::ok();
}

void ArmMapper::use_workspace(const WorkspaceMapping& w) {
  fixed_anchor_ = true;
  workspace_used_ = true;
  fixed_scale_.setConstant(w.control_scale);
  fixed_operator_anchor_ = w.human_center;
  fixed_target_anchor_ = w.target_center;
}

void ArmMapper::request_axis_lock(int axis, bool locked) {
  if (axis >= 0 && axis < 3) pending_lock_[axis] = locked ? 1 : 0;
}

void ArmMapper::anchor_position_at_start(const Eigen::Vector3d& p) {
  if (fixed_anchor_) {
    scale_ = fixed_scale_;
    operator_anchor_ = fixed_operator_anchor_;
    target_anchor_ = fixed_target_anchor_;
  } else {
    scale_ = config_.position_scale;
    operator_anchor_ = p;
    target_anchor_ = initial_.position;
  }
}

void ArmMapper::begin_ramp() {
  ramping_ = true;
  ramp_step_ = 0;
  ramp_from_ = published_;
}

void ArmMapper::anchor_start(const Pose& wrist, const Eigen::Vector3d& p) {
  for (int i = 0; i < 3; ++i) {
    if (locked_[i]) lock_value_[i] = wrist.position[i];
  }
  const Eigen::Vector3d p_start =
      Eigen::Vector3d(locked_[0] ? lock_value_[0] : p[0], locked_[1] ? lock_value_[1] : p[1],
                      locked_[2] ? lock_value_[2] : p[2]);
  anchor_position_at_start(p_start);
  operator_rotation_ = wrist.rotation;
  target_rotation_ = initial_.rotation;
  phase_ = ArmPhase::holding;
  hold_count_ = 0;
}

// The new mode changes the initial pose (mirrored or not), the motion's reflection and the
// anchoring (bimanual: the fixed contact points), so the old anchors mean nothing any more.
// Continuity comes from the hold: from now on the output stays exactly where the robot slot
// was (also while no wrist pose arrives), the filters restart there, and at the next wrist pose
// the new mapping is anchored as at a start; the hold's end ramps onto it.
void ArmMapper::request_mode(Mode mode, const ArmMappingConfig& arm, const Pose& from) {
  mode_ = mode;
  config_ = arm;
  if (!workspace_used_) {
    fixed_scale_ = arm.position_scale;
    fixed_operator_anchor_ = arm.contact_operator_point;
    fixed_target_anchor_ = arm.contact_target_point;
  }
  Pose initial;
  initial.position = config_.initial_position;
  initial.rotation = config_.initial_rotation;
  initial_ = mode_ == Mode::mirror ? mirror_pose(initial) : initial;
  fixed_anchor_ = workspace_used_ || mode_ == Mode::bimanual;
  published_ = from;
  hold_pose_ = from;
  smoother_.reset();
  euro_position_.reset();
  euro_rotation_.reset();
  ramping_ = false;
  if (phase_ != ArmPhase::waiting) phase_ = ArmPhase::clutched;  // held until anchored
  pending_ |= kSwitchMode;
}

void ArmMapper::switch_mode(const Pose& wrist, const Eigen::Vector3d& p) {
  if (phase_ == ArmPhase::waiting) {
    begin_ramp();  // onto the new mode's initial pose, still waiting for the start
    return;
  }
  anchor_start(wrist, p);
}

void ArmMapper::apply_requests(const Pose& wrist, const Eigen::Vector3d& p) {
  const std::uint32_t r = pending_;
  pending_ = 0;
  if (r & kSwitchMode) switch_mode(wrist, p);
  if ((r & kStart) && phase_ == ArmPhase::waiting) {
    hold_pose_ = initial_;
    anchor_start(wrist, p);
  }
  if ((r & kClutchRelease) && phase_ == ArmPhase::tracking) {
    phase_ = ArmPhase::clutched;
    ramping_ = false;
  }
  if ((r & kRecenter) && (phase_ == ArmPhase::tracking || phase_ == ArmPhase::clutched)) {
    // Choose c_t and R_0 so that this very pose maps onto the last output.
    target_anchor_ = published_.position;
    operator_anchor_ = p;
    operator_rotation_ = wrist.rotation;
    bool limited = false;
    target_rotation_ =
        remapped_delta(Eigen::Matrix3d::Identity(), limited).transpose() * published_.rotation;
    phase_ = ArmPhase::tracking;
    ramping_ = false;
  }
  if ((r & kRemapRotation) && phase_ == ArmPhase::tracking) {
    operator_rotation_ = wrist.rotation;
    target_rotation_ = initial_.rotation;
    begin_ramp();
  }
  if ((r & kRemapPosition) && phase_ == ArmPhase::tracking) {
    anchor_position_at_start(p);
    begin_ramp();
  }
}

Eigen::Matrix3d ArmMapper::remapped_delta(const Eigen::Matrix3d& delta, bool& limited) const {
  const Eigen::Vector3d rpy = euler_sxyz(delta);
  const Eigen::Vector3d offset = config_.rotation_offset_deg * (std::numbers::pi / 180.0);
  const Eigen::Vector3d scaled = config_.rotation_scale.cwiseProduct(rpy) + offset;
  const Eigen::Vector3d clipped =
      scaled.cwiseMax(config_.rotation_min).cwiseMin(config_.rotation_max);
  limited = clipped != scaled;
  const Eigen::Matrix3d e = rotation_sxyz(clipped);
  return mode_ == Mode::mirror ? mirror_delta(e) : e;
}

Pose ArmMapper::mapped(const Pose& wrist, const Eigen::Vector3d& p, bool& rotation_limited) const {
  Pose out;
  const Eigen::Vector3d motion = scale_.cwiseProduct(p - operator_anchor_);
  out.position = target_anchor_ + (mode_ == Mode::mirror ? kHalfTurnZ * motion : motion);
  const Eigen::Matrix3d delta = wrist.rotation * operator_rotation_.transpose();
  out.rotation = remapped_delta(delta, rotation_limited) * target_rotation_;
  return out;
}

Pose ArmMapper::smoothed(const Pose& raw, double dt) {
  switch (config_.filter.kind) {
    case FilterKind::none:
      return raw;
    case FilterKind::exponential: {
      Pose out;
      out.position = smoother_.filter_position(raw.position);
      out.rotation = smoother_.filter_rotation(Eigen::Quaterniond(raw.rotation)).toRotationMatrix();
      return out;
    }
    case FilterKind::one_euro: {
      Pose out;
      out.position = euro_position_.filter(raw.position, dt);
      out.rotation = euro_rotation_.filter(Eigen::Quaterniond(raw.rotation), dt).toRotationMatrix();
      return out;
    }
  }
  return raw;
}

void ArmMapper::publish(const Pose& pose, ArmTarget& out) const {
  out.target = pose;
  out.robot.position = robot_from_target_ * pose.position;
  out.robot.rotation = robot_from_target_ * pose.rotation;
  out.phase = phase_;
  out.active = configured_ && config_.enabled;
  out.ramp = ramping_ ? static_cast<double>(ramp_step_) / ramp_cycles_ : 1.0;
}

void ArmMapper::hold(ArmTarget& out) const noexcept {
  publish(published_, out);
  out.outside_sphere = out.position_limited = out.rotation_limited = false;
  out.input_rejected = true;
}

void ArmMapper::step(const Pose& wrist, double dt, ArmTarget& out) noexcept {
  // FK rotations are orthonormal to ~1e-12; anything far off is a corrupted sample.
  if (!configured_ || !all_finite(wrist) ||
      (wrist.rotation.transpose() * wrist.rotation - Eigen::Matrix3d::Identity())
              .cwiseAbs()
              .maxCoeff() > 1e-3) {
    hold(out);
    return;
  }
  for (int i = 0; i < 3; ++i) {
    if (pending_lock_[i] == 1 && !locked_[i]) {
      locked_[i] = true;
      lock_value_[i] = wrist.position[i];
    } else if (pending_lock_[i] == 0 && locked_[i]) {
      locked_[i] = false;
      // The hand has moved while locked: ramp back onto it rather than jump.
      if (phase_ == ArmPhase::tracking) begin_ramp();
    }
    pending_lock_[i] = -1;
  }
  Eigen::Vector3d p = wrist.position;
  for (int i = 0; i < 3; ++i) {
    if (locked_[i]) p[i] = lock_value_[i];
  }
  apply_requests(wrist, p);

  bool rotation_limited = false;
  Pose raw = initial_;
  switch (phase_) {
    case ArmPhase::waiting:
      break;
    case ArmPhase::holding:
      if (hold_count_ < hold_cycles_) {
        ++hold_count_;
        raw = hold_pose_;
        break;
      }
      // End of the hold: ramp from the held pose onto the mapped one instead of stepping.
      phase_ = ArmPhase::tracking;
      begin_ramp();
      raw = mapped(wrist, p, rotation_limited);
      break;
    case ArmPhase::tracking:
      raw = mapped(wrist, p, rotation_limited);
      break;
    case ArmPhase::clutched:
      raw = published_;
      break;
  }
  if (ramping_) {
    ++ramp_step_;
    raw = blend(ramp_from_, raw, static_cast<double>(ramp_step_) / ramp_cycles_);
  }

  // Box first, sphere last: with the centre inside the box (validated) the projection keeps
  // the point in the box, and nothing after the sphere can move it out (the filter output is a
  // convex combination of safe points).
  const Eigen::Vector3d unclamped = raw.position;
  const Eigen::Vector3d boxed =
      unclamped.cwiseMax(config_.position_min).cwiseMin(config_.position_max);
  out.position_limited = boxed != unclamped;
  out.outside_sphere = (unclamped - config_.workspace_center).norm() > config_.workspace_radius;
  const Eigen::Vector3d from_center = boxed - config_.workspace_center;
  const double distance = from_center.norm();
  raw.position = boxed;
  if (!std::isfinite(distance)) {
    // Overflow (unbounded limits and an absurd input): the only safe point known is the centre.
    raw.position = config_.workspace_center;
    out.outside_sphere = true;
  } else if (distance > config_.workspace_radius) {
    raw.position = config_.workspace_center + from_center * (config_.workspace_radius / distance);
  }
  out.rotation_limited = rotation_limited;
  out.input_rejected = false;

  published_ = smoothed(raw, dt);
  publish(published_, out);
  if (ramping_ && ramp_step_ >= ramp_cycles_) ramping_ = false;
}

}  // namespace ace::mapping
