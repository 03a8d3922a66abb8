#include "pipeline/mapping/mode_mapper.hpp"

namespace ace::mapping {

namespace {
int index(Side s) {
  return static_cast<int>(s);
}
const ArmMappingConfig& arm_config(const MappingConfig& c, int i) {
  return i == 0 ? c.left : c.right;
}
}  // namespace

Side robot_side(Mode mode, Side exo) {
  if (mode != Mode::mirror) return exo;
  return exo == Side::left ? Side::right : Side::left;
}

MappingConfig mode_config(const MappingConfig& configured, Mode mode) {
  MappingConfig out = configured;
  out.mode = mode;
  if (mode == configured.mode) return out;
  const bool enabled[2] = {configured.left.enabled, configured.right.enabled};
  for (int i = 0; i < 2; ++i) {
    if (!enabled[i]) continue;
    const Side slot = robot_side(mode, static_cast<Side>(i));
    int source = -1;
    for (int j = 0; j < 2; ++j) {
      if (enabled[j] && robot_side(configured.mode, static_cast<Side>(j)) == slot) source = j;
    }
    if (source < 0) continue;  // that robot arm was not driven: nothing to inherit
    const ArmMappingConfig& from = arm_config(configured, source);
    ArmMappingConfig& to = i == 0 ? out.left : out.right;
    // The initial pose in the target frame, then back into the new mode's pre-mirror frame.
    Pose initial;
    initial.position = from.initial_position;
    initial.rotation = from.initial_rotation;
    if (configured.mode == Mode::mirror) initial = mirror_pose(initial);
    if (mode == Mode::mirror) initial = mirror_pose(initial);
    to.initial_position = initial.position;
    to.initial_rotation = initial.rotation;
    to.workspace_center = from.workspace_center;
    to.workspace_radius = from.workspace_radius;
    to.position_min = from.position_min;
    to.position_max = from.position_max;
    to.contact_target_point = from.contact_target_point;
  }
  return out;
}

Status ModeMapper::configure(const MappingConfig& config) {
  if (Status s = validate(config); !s) return s;
  config_ = config;
  base_ = config;
  for (Mode m : {Mode::normal, Mode::mirror, Mode::bimanual})
    mode_configs_[static_cast<int>(m)] = mode_config(config, m);
  for (int i = 0; i < 2; ++i) {
    const ArmMappingConfig& arm = arm_config(config, i);
    if (!arm.enabled) continue;
    if (Status s = arms_[i].configure(arm, config); !s)
      return std::move(s).context(i == 0 ? "left" : "right");
    grippers_[i] = GripperMapper(arm.gripper);
  }
  gesture_ = StartGesture(config.start);
  started_ = false;
  start_requested_ = !config.start.required;
  configured_ = true;
  return Status::ok();
}

void ModeMapper::use_workspace(Side exo, const WorkspaceMapping& workspace) {
  arms_[index(exo)].use_workspace(workspace);
}

void ModeMapper::request_start() {
  start_requested_ = true;
}

Status ModeMapper::check_mode(Mode mode) const {
  if (!configured_) return Status::error("mode switch: the mapping is not configured");
  if (Status s = validate(mode_config(base_, mode)); !s)
    return std::move(s).context(std::string("mode ") + to_string(mode));
  return Status::ok();
}

void ModeMapper::request_mode(Mode mode) {
  requested_mode_ = mode;
  mode_requested_ = true;
}

void ModeMapper::request_recenter() {
  for (ArmMapper& a : arms_) a.request_recenter();
}
void ModeMapper::request_clutch_release() {
  for (ArmMapper& a : arms_) a.request_clutch_release();
}
void ModeMapper::request_remap_rotation() {
  for (ArmMapper& a : arms_) a.request_remap_rotation();
}
void ModeMapper::request_remap_position() {
  for (ArmMapper& a : arms_) a.request_remap_position();
}
void ModeMapper::request_axis_lock(int axis, bool locked) {
  for (ArmMapper& a : arms_) a.request_axis_lock(axis, locked);
}

void ModeMapper::step(const MappingInput& in, MappingOutput& out) noexcept {
  out = MappingOutput{};
  if (!configured_) return;
  const bool enabled[2] = {config_.left.enabled, config_.right.enabled};
  if (mode_requested_) {
    mode_requested_ = false;
    if (requested_mode_ != config_.mode) {
      // Each exoskeleton arm takes over the pose of the robot slot it drives from now on.
      Pose from[2];
      for (int i = 0; i < 2; ++i) {
        if (!enabled[i]) continue;
        const Side slot = robot_side(requested_mode_, static_cast<Side>(i));
        int previous = i;
        for (int j = 0; j < 2; ++j) {
          if (enabled[j] && robot_side(config_.mode, static_cast<Side>(j)) == slot) previous = j;
        }
        from[i] = arms_[previous].published();
      }
      for (int i = 0; i < 2; ++i) {
        if (enabled[i])
          arms_[i].request_mode(requested_mode_,
                                arm_config(mode_configs_[static_cast<int>(requested_mode_)], i),
                                from[i]);
      }
      config_.mode = requested_mode_;
    }
  }

  if (!started_) {
    GestureArm g[2];
    for (int i = 0; i < 2; ++i) {
      g[i].enabled = enabled[i];
      g[i].present = in.exo[i].wrist_valid && in.exo[i].hand_valid;
      g[i].wrist = in.exo[i].wrist;
      g[i].hand = in.exo[i].hand_valid ? &in.exo[i].hand : nullptr;
    }
    if (gesture_.update(g[0], g[1])) start_requested_ = true;
    if (start_requested_) {
      for (int i = 0; i < 2; ++i) {
        if (enabled[i]) arms_[i].request_start();
      }
      started_ = true;
    }
  }

  for (int i = 0; i < 2; ++i) {
    if (!enabled[i]) continue;
    const int slot = index(robot_side(config_.mode, static_cast<Side>(i)));
    if (in.exo[i].wrist_valid) {
      arms_[i].step(in.exo[i].wrist, in.dt, out.arm[slot]);
    } else {
      arms_[i].hold(out.arm[slot]);
    }
    if (in.exo[i].hand_valid) grippers_[i].update(in.exo[i].hand);
    out.gripper[slot] = grippers_[i].value();
  }
  out.started = started_;
  out.start_progress = started_ ? 1.0 : gesture_.progress();
}

}  // namespace ace::mapping
