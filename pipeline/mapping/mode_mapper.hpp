#pragma once
// Both arms of the mapping: routes each exoskeleton arm to its robot arm by mode (mirror swaps
// left and right), runs the flat-hand start gesture, and maps each hand's pinch to its robot
// arm's gripper. configure() may allocate; step() is allocation-free, non-blocking and O(1).

#include "firmware_like/status.hpp"
#include "pipeline/mapping/arm_mapper.hpp"
#include "pipeline/mapping/gripper.hpp"
#include "pipeline/mapping/mapping_config.hpp"
#include "pipeline/mapping/start_gesture.hpp"

namespace ace::mapping {

// One exoskeleton arm's measurements this cycle.
struct ExoArmInput {
  bool wrist_valid = false;               // wrist pose (exoskeleton FK) is fresh
  Pose wrist;                             // operator frame: the arm's exoskeleton base
  bool hand_valid = false;                // hand keypoints detected this frame
  HandKeypoints hand = zero_keypoints();  // wrist-local MediaPipe landmarks [m]
};

struct MappingInput {
  double dt = 0.0;     // [s] since the previous cycle (One-Euro filter)
  ExoArmInput exo[2];  // indexed by Side: exoskeleton left, right
};

struct MappingOutput {
  ArmTarget arm[2];                // indexed by Side: robot left, right
  double gripper[2] = {0.0, 0.0};  // robot left, right: 0 closed .. 1 open
  bool started = false;
  double start_progress = 0.0;  // 0..1 while the start gesture is held
};

// The robot arm an exoskeleton arm drives.
Side robot_side(Mode mode, Side exo);

// The configuration a runtime switch from `configured` into `mode` uses. The robot-side values
// of an arm (initial pose, safety sphere, position box, bimanual contact target) belong to the
// robot arm it drives, so an exoskeleton arm that changes robot arm (mirror) takes those of the
// arm that drove that robot arm before, turned into the new mode's frame; the operator-side
// values (scales, rotation limits and offset, filter, gripper, locks) stay with the arm.
MappingConfig mode_config(const MappingConfig& configured, Mode mode);

class ModeMapper {
 public:
  Status configure(const MappingConfig& config);
  // Algorithm 1/2 result for one exoskeleton arm; call after configure(), before the start.
  void use_workspace(Side exo, const WorkspaceMapping& workspace);

  // Operator commands, applied to both arms at the next step (the reference's keys).
  void request_start();  // skip the gesture
  void request_recenter();
  void request_clutch_release();
  void request_remap_rotation();
  void request_remap_position();
  void request_axis_lock(int axis, bool locked);
  // Checks that mode_config(configuration, mode) is valid (initial poses inside the safety
  // sphere, bimanual contact points, both arms for bimanual). May allocate: not from the loop.
  Status check_mode(Mode mode) const;
  // Runtime switch at the next step (after check_mode): each arm holds where its new robot
  // slot was, re-anchors in the new mode and ramps onto it (ArmMapper::request_mode).
  void request_mode(Mode mode);
  Mode mode() const { return config_.mode; }

  void step(const MappingInput& in, MappingOutput& out) noexcept;

  const MappingConfig& config() const { return config_; }

 private:
  MappingConfig config_;
  bool configured_ = false;
  bool started_ = false;
  bool start_requested_ = false;
  bool mode_requested_ = false;
  Mode requested_mode_ = Mode::normal;
  MappingConfig base_;             // as configured
  MappingConfig mode_configs_[3];  // mode_config(base_, mode), by Mode
  ArmMapper arms_[2];              // indexed by exoskeleton side
  GripperMapper grippers_[2];
  StartGesture gesture_;
};

}  // namespace ace::mapping
