#pragma once
// Configuration of the motion mapping: one ArmMappingConfig per exoskeleton arm plus the
// settings shared by both arms. Defaults are the reference's values (docs/mapping.md lists the
// reference YAML key behind every field). Frames: "operator" = the arm's exoskeleton base frame;
// "target" = the robot-side frame the reference calls the config frame (x right, y forward,
// z up, after the mirror); "robot" = the robot's root frame, reached by robot_from_target.

#include "firmware_like/status.hpp"
#include "pipeline/mapping/pose.hpp"

#include <Eigen/Dense>

#include <array>

namespace ace::mapping {

enum class Mode {
  normal,    // exo left drives robot left, motion copied
  mirror,    // face to face: exo left drives robot right, reflected (docs/mapping.md)
  bimanual,  // normal, anchored at the two arms' contact points so the robot hands meet
};

enum class FilterKind { none, exponential, one_euro };

// Each field's comment names its configuration key (docs/mapping.md maps them to the reference's
// YAML keys). Per-arm keys live under "left." / "right.".

struct FilterConfig {
  FilterKind kind = FilterKind::exponential;  // filter.kind: none | exponential | one_euro
  double alpha = 0.5;                         // filter.alpha, exponential smoothing factor (0, 1]
  double min_cutoff = 1.0;     // filter.min_cutoff [Hz], One-Euro cutoff at zero speed
  double beta = 0.0;           // filter.beta [s/m], One-Euro cutoff gain per position speed
  double beta_rotation = 0.0;  // filter.beta_rotation [s/rad], same per angular speed
  double d_cutoff = 1.0;       // filter.d_cutoff [Hz], cutoff of the speed estimate
};

struct GripperConfig {
  double closed_distance = 0.05;  // gripper.closed_distance [m]: tip distance that maps to 0
  double open_distance = 0.08;    // gripper.open_distance [m]: distance that maps to 1 (open)
  double hysteresis = 0.0;        // gripper.hysteresis [m]: play width, 0 = none
};

struct ArmMappingConfig {
  bool enabled = true;  // enabled: the arm is driven (a single-arm rig disables one)
  // Pose held before the start and the pose the operator's engage pose maps to, given in the
  // reference's pre-mirror frame; in mirror mode the mapper turns it 180 deg about z.
  Eigen::Vector3d initial_position = Eigen::Vector3d(0.5, 0.3, 0.3);  // wrist_init_pos [m]
  Eigen::Matrix3d initial_rotation =                                  // wrist_init_rot
      (Eigen::Matrix3d() << 0, 0, -1, -1, 0, 0, 0, 1, 0).finished();
  Eigen::Vector3d position_scale = Eigen::Vector3d::Constant(1.5);  // pos_scale, per axis
  Eigen::Vector3d rotation_scale = Eigen::Vector3d::Constant(2.0);  // roll/pitch/yaw_scale
  Eigen::Vector3d rotation_min = Eigen::Vector3d::Constant(-3.0);   // roll/pitch/yaw_limit [rad]
  Eigen::Vector3d rotation_max = Eigen::Vector3d::Constant(3.0);
  Eigen::Vector3d rotation_offset_deg = Eigen::Vector3d(20.0, 0.0, 0.0);  // roll/pitch/yaw_offset
  // position_limit.x/y/z [m], target frame: the reference hard-coded z to [0, 0.3].
  Eigen::Vector3d position_min = Eigen::Vector3d(-1e9, -1e9, 0.0);
  Eigen::Vector3d position_max = Eigen::Vector3d(1e9, 1e9, 0.3);
  // Safety sphere, target frame.
  Eigen::Vector3d workspace_center = Eigen::Vector3d(0.5, 0.3, 0.3);  // center [m]
  double workspace_radius = 0.3;                                      // radius [m]
  std::array<bool, 3> axis_lock = {false, false, false};  // axis_lock: x, y, z locked at start
  // Bimanual mode only: the operator wrist position (operator frame) where the camera mounts
  // touch, and the target position (target frame) where the robot hands touch.
  Eigen::Vector3d contact_operator_point = Eigen::Vector3d::Zero();  // contact_operator_point
  Eigen::Vector3d contact_target_point = Eigen::Vector3d::Zero();    // contact_target_point
  FilterConfig filter;
  GripperConfig gripper;
};

struct StartGestureConfig {
  bool required = true;                // start.required: false starts on the first cycle
  int frames = 50;                     // start.frames: consecutive accepted frames
  double max_step_position = 0.02;     // start.max_step_position [m] between frames
  double max_step_rotation_deg = 5.0;  // start.max_step_rotation_deg [deg] between frames
  double flat_min_rad = 0.01;          // start.flat_min_rad: mean tip/base angle lower bound
  double flat_max_deg = 15.0;          // start.flat_max_deg: and upper bound
};

enum class ReferenceRobot { xarm_ability, franka_gripper, h1_inspire, gr1_gripper };

// One arm of the reference's shipped server configuration server__<robot>[_mirror].yml, as
// ours. The mode picks the file (bimanual uses the normal file's values).
ArmMappingConfig reference_arm(ReferenceRobot robot, Mode mode, Side side);

struct MappingConfig {
  Mode mode = Mode::normal;  // mode: normal | mirror | bimanual
  // Defaults: the reference's franka_gripper (normal) arms, the one shipped robot whose
  // workspace sphere is consistent with the reference's z limit.
  ArmMappingConfig left = reference_arm(ReferenceRobot::franka_gripper, Mode::normal, Side::left);
  ArmMappingConfig right = reference_arm(ReferenceRobot::franka_gripper, Mode::normal, Side::right);
  StartGestureConfig start;
  int hold_cycles = 50;  // hold_cycles: cycles held at the initial pose after the start
  int ramp_cycles = 50;  // ramp_cycles: cycles of the slerp/lerp blend after every re-map
  // robot_from_target: target frame -> robot root frame (the reference's is_ACE: Rz(-90 deg)).
  Eigen::Matrix3d robot_from_target = (Eigen::Matrix3d() << 0, 1, 0, -1, 0, 0, 0, 0, 1).finished();
};

// Every key is checked; the message names the first offending key and its value.
Status validate(const ArmMappingConfig& arm, const char* side);
Status validate(const StartGestureConfig& start);
Status validate(const MappingConfig& config);

const char* to_string(Mode mode);

// Both arms of a reference server configuration, in the given mode.
MappingConfig reference_config(ReferenceRobot robot, Mode mode);

}  // namespace ace::mapping
