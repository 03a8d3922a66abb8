#pragma once
// Per-arm motion mapping: one exoskeleton wrist pose in, one robot end-effector target out,
// every cycle. Eq. 1 of the ACE paper in the target frame, with the mirror as a reflection of
// the motion:
//   p_t = c_t + M S (p - c_h)        S = diag(position_scale), M = I or Rz(pi) (mirror)
//   R_t = Phi(E(R R_e^T)) R_0        E = per-axis scaled, offset, clipped sxyz Euler angles
// followed by the ramp after a re-map, the per-axis position box, the projection onto the safety
// sphere, the smoothing filter and the turn into the robot frame. docs/mapping.md has the
// details. configure() may allocate; everything else is allocation-free and O(1).

#include "firmware_like/status.hpp"
#include "pipeline/mapping/filters.hpp"
#include "pipeline/mapping/mapping_config.hpp"
#include "pipeline/mapping/pose.hpp"
#include "pipeline/mapping/workspace_calibration.hpp"

#include <array>
#include <cstdint>

namespace ace::mapping {

enum class ArmPhase {
  waiting,   // before the start: held at the initial pose
  holding,   // start seen: still held for hold_cycles, then ramps onto the mapped pose
  tracking,  // following the operator
  clutched,  // clutch released: target frozen until recenter
};

struct ArmTarget {
  Pose robot;   // robot root frame: robot_from_target applied
  Pose target;  // target frame (the reference's config frame, after the mirror)
  ArmPhase phase = ArmPhase::waiting;
  bool active = false;            // arm enabled in the configuration
  bool outside_sphere = false;    // the mapped target lay outside the sphere and was projected
  bool position_limited = false;  // a per-axis position limit clipped the target
  bool rotation_limited = false;  // a roll/pitch/yaw limit clipped the rotation
  bool input_rejected = false;    // no usable wrist pose: the previous target is repeated
  double ramp = 1.0;              // blend weight of the ramp after a re-map; 1 = no ramp
};

// Reflection of a pose across the mirror, as the reference applies it (180 deg about z on the
// whole pose). Its own inverse.
Pose mirror_pose(const Pose& pose);
// Reflection of a rotation delta for mirror mode: conjugation by diag(-1, 1, 1), i.e. roll
// kept, pitch and yaw negated. Its own inverse.
Eigen::Matrix3d mirror_delta(const Eigen::Matrix3d& delta);

class ArmMapper {
 public:
  Status configure(const ArmMappingConfig& arm, const MappingConfig& shared);
  // Anchors Eq. 1 at a calibrated workspace (Algorithms 1 and 2) instead of at the engage
  // pose: c_h = human_center, c_t = target_center, S = control_scale on every axis.
  void use_workspace(const WorkspaceMapping& workspace);

  // Requests take effect at the next step(), which has the current wrist pose.
  void request_start() { pending_ |= kStart; }
  // Clutch engage / re-centre: the current operator pose maps to the current target, no jump.
  void request_recenter() { pending_ |= kRecenter; }
  void request_clutch_release() { pending_ |= kClutchRelease; }
  // The current wrist rotation maps to the initial rotation again (ramped).
  void request_remap_rotation() { pending_ |= kRemapRotation; }
  // The current wrist position maps to the initial position (or the fixed anchor), ramped.
  void request_remap_position() { pending_ |= kRemapPosition; }
  void request_axis_lock(int axis, bool locked);
  // Runtime mode switch with the arm's configuration in that mode (mode_config()): the arm
  // continues from `from` (target frame: the pose its new robot slot had), holds there, anchors
  // the new mode's mapping at its next wrist pose (as a start does) and ramps onto it.
  // Allocation-free.
  void request_mode(Mode mode, const ArmMappingConfig& arm, const Pose& from);

  void step(const Pose& wrist, double dt, ArmTarget& out) noexcept;
  // No wrist pose this cycle: repeats the previous target, flagged input_rejected.
  void hold(ArmTarget& out) const noexcept;

  ArmPhase phase() const { return phase_; }
  Mode mode() const { return mode_; }
  // Target frame: the last output.
  const Pose& published() const { return published_; }

 private:
  enum : std::uint32_t {
    kStart = 1u << 0,
    kRecenter = 1u << 1,
    kClutchRelease = 1u << 2,
    kRemapRotation = 1u << 3,
    kRemapPosition = 1u << 4,
    kSwitchMode = 1u << 5,
  };
  void switch_mode(const Pose& wrist, const Eigen::Vector3d& p);
  void anchor_start(const Pose& wrist, const Eigen::Vector3d& p);
  void apply_requests(const Pose& wrist, const Eigen::Vector3d& p);
  void anchor_position_at_start(const Eigen::Vector3d& p);
  void begin_ramp();
  Eigen::Matrix3d remapped_delta(const Eigen::Matrix3d& delta, bool& limited) const;
  Pose mapped(const Pose& wrist, const Eigen::Vector3d& p, bool& rotation_limited) const;
  Pose smoothed(const Pose& raw, double dt);
  void publish(const Pose& pose, ArmTarget& out) const;

  ArmMappingConfig config_;
  Mode mode_ = Mode::normal;
  int hold_cycles_ = 0;
  int ramp_cycles_ = 1;
  Eigen::Matrix3d robot_from_target_ = Eigen::Matrix3d::Identity();
  bool configured_ = false;

  ArmPhase phase_ = ArmPhase::waiting;
  std::uint32_t pending_ = 0;
  std::array<int, 3> pending_lock_ = {-1, -1, -1};  // -1 none, 0 unlock, 1 lock
  int hold_count_ = 0;
  Pose hold_pose_;  // target frame: where the holding phase holds
  Pose switch_from_;
  bool workspace_used_ = false;

  Pose initial_;  // target frame
  Eigen::Vector3d scale_ = Eigen::Vector3d::Ones();
  Eigen::Vector3d operator_anchor_ = Eigen::Vector3d::Zero();        // c_h
  Eigen::Vector3d target_anchor_ = Eigen::Vector3d::Zero();          // c_t
  Eigen::Matrix3d operator_rotation_ = Eigen::Matrix3d::Identity();  // R_e
  Eigen::Matrix3d target_rotation_ = Eigen::Matrix3d::Identity();    // R_0
  bool fixed_anchor_ = false;
  Eigen::Vector3d fixed_scale_ = Eigen::Vector3d::Ones();
  Eigen::Vector3d fixed_operator_anchor_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d fixed_target_anchor_ = Eigen::Vector3d::Zero();

  std::array<bool, 3> locked_ = {false, false, false};
  Eigen::Vector3d lock_value_ = Eigen::Vector3d::Zero();

  bool ramping_ = false;
  int ramp_step_ = 0;
  Pose ramp_from_;

  Pose published_;  // target frame, the last output
  ExponentialSmoother smoother_;
  OneEuroPosition euro_position_;
  OneEuroRotation euro_rotation_;
};

}  // namespace ace::mapping
