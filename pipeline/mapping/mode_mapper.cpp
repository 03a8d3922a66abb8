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

Status ModeMapper::configure(const MappingConfig& config) {
  if (Status s = validate(config); !s) return s;
  config_ = config;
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
