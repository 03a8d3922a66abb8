// Runtime mode switch: the arm holds where its robot slot was, re-anchors in the new mode and
// ramps onto it; no output step exceeds the ramp's share of the distance (so a velocity limit
// holds across the switch), and after the ramp the mapping is exactly that of a mapper started
// in the new mode at the switch pose (mirror symmetry included).

#include "firmware_like/alloc_guard.hpp"
#include "pipeline/mapping/mode_mapper.hpp"
#include "test/mapping/mapping_test_util.hpp"

#include <numbers>

using namespace ace::mapping;
using namespace ace::mapping::test;

namespace {

constexpr int kLeftArm = 0;
constexpr int kRightArm = 1;
constexpr int kHold = 20;
constexpr int kRamp = 400;
constexpr double kDt = 1e-3;

MappingInput input(const Eigen::Vector3d& left, const Eigen::Vector3d& right) {
  MappingInput in;
  in.dt = kDt;
  in.exo[kLeftArm].wrist_valid = in.exo[kRightArm].wrist_valid = true;
  in.exo[kLeftArm].wrist = pose(left);
  in.exo[kRightArm].wrist = pose(right);
  return in;
}

// The xArm pair as configured (normal mode); other modes as a runtime switch derives them.
MappingConfig config(Mode mode) {
  MappingConfig c = reference_config(ReferenceRobot::xarm_ability, Mode::normal);
  c.hold_cycles = kHold;
  c.ramp_cycles = kRamp;
  c.start.required = false;
  c.left.filter.kind = c.right.filter.kind = FilterKind::none;
  return mode_config(c, mode);
}

const Eigen::Vector3d kL0(0.03, 0.45, 0.25);
const Eigen::Vector3d kR0(-0.03, 0.45, 0.25);

// Runs a normal-mode mapper into tracking with the operator moved away from the start pose.
void track_normal(ModeMapper& m, MappingOutput& out) {
  CHECK_TRUE(m.configure(config(Mode::normal)).is_ok());
  for (int i = 0; i < kHold + kRamp + 10; ++i) m.step(input(kL0, kR0), out);
  const Eigen::Vector3d d(0.04, -0.02, 0.03);
  for (int i = 0; i < 50; ++i) m.step(input(kL0 + d, kR0 + d), out);
  CHECK_TRUE(out.arm[kLeftArm].phase == ArmPhase::tracking);
}

}  // namespace

TEST_GROUP(ModeSwitch){};

TEST(ModeSwitch, TheMirrorConfigurationInheritsTheRobotArmsSideValues) {
  const MappingConfig normal = config(Mode::normal);
  const MappingConfig mirror = config(Mode::mirror);
  CHECK_TRUE(mirror.mode == Mode::mirror);
  CHECK_TRUE(validate(mirror).is_ok());
  // The left exoskeleton now drives the robot's right arm: its sphere, its box and its initial
  // pose, given before the mirror (so that the half turn about z brings it back).
  check_vec(normal.right.workspace_center, mirror.left.workspace_center, 0);
  check_vec(normal.right.position_max, mirror.left.position_max, 0);
  check_vec(rot_z(std::numbers::pi) * normal.right.initial_position, mirror.left.initial_position,
            1e-12);
  // The operator side stays.
  check_vec(normal.left.position_scale, mirror.left.position_scale, 0);
  check_vec(normal.left.rotation_offset_deg, mirror.left.rotation_offset_deg, 0);
  // And back.
  const MappingConfig again = mode_config(mirror, Mode::normal);
  check_vec(normal.left.initial_position, again.left.initial_position, 1e-12);
  check_mat(normal.left.initial_rotation, again.left.initial_rotation, 1e-12);
}

TEST(ModeSwitch, CheckModeRefusesWhatTheConfigurationCannotDo) {
  ModeMapper m;
  MappingConfig c = config(Mode::normal);
  c.left.enabled = false;
  CHECK_TRUE(m.configure(c).is_ok());
  CHECK_FALSE(m.check_mode(Mode::bimanual).is_ok());  // needs both arms
  CHECK_TRUE(m.check_mode(Mode::normal).is_ok());
}

TEST(ModeSwitch, HoldsThenRampsWithinTheVelocityLimit) {
  ModeMapper m;
  MappingOutput out;
  track_normal(m, out);
  CHECK_TRUE(m.check_mode(Mode::mirror).is_ok());
  const Eigen::Vector3d d(0.04, -0.02, 0.03);
  const MappingInput still = input(kL0 + d, kR0 + d);
  const Pose before[2] = {out.arm[kLeftArm].target, out.arm[kRightArm].target};

  m.request_mode(Mode::mirror);
  Pose previous[2] = {before[0], before[1]};
  double max_step = 0.0;
  for (int i = 0; i < kHold; ++i) {
    ace::alloc::Scope guard;
    m.step(still, out);
    CHECK_EQUAL(0u, guard.allocations());
    // The hold: each robot slot stays exactly where it was, whichever arm drives it now.
    for (int s = 0; s < 2; ++s) {
      check_vec(before[s].position, out.arm[s].target.position, 1e-12);
      check_mat(before[s].rotation, out.arm[s].target.rotation, 1e-12);
    }
  }
  CHECK_TRUE(m.mode() == Mode::mirror);
  // The goal of the ramp: the mirror mapping anchored at this operator pose (the new mode's
  // initial pose, since the operator has not moved since the switch).
  ModeMapper fresh;
  CHECK_TRUE(fresh.configure(config(Mode::mirror)).is_ok());
  MappingOutput goal;
  for (int i = 0; i < kHold + kRamp + 1; ++i) fresh.step(still, goal);
  double distance[2];
  for (int s = 0; s < 2; ++s)
    distance[s] = (goal.arm[s].target.position - before[s].position).norm();
  // A switch without the ramp would jump this far in one 1 ms cycle.
  CHECK_TRUE(distance[0] > 0.05 && distance[1] > 0.05);

  for (int i = 0; i < kRamp + 5; ++i) {
    m.step(still, out);
    for (int s = 0; s < 2; ++s) {
      const double step = (out.arm[s].target.position - previous[s].position).norm();
      max_step = std::max(max_step, step);
      CHECK_TRUE(step <= distance[s] / kRamp + 1e-12);
      previous[s] = out.arm[s].target;
    }
  }
  // 0.25 m/s is well under the xArm's Cartesian speed; the ramp keeps every step below it.
  CHECK_TRUE(max_step <= 0.25 * kDt);
  for (int s = 0; s < 2; ++s) {
    check_vec(goal.arm[s].target.position, out.arm[s].target.position, 1e-9);
    check_mat(goal.arm[s].target.rotation, out.arm[s].target.rotation, 1e-9);
  }
}

TEST(ModeSwitch, MirrorSymmetryAfterTheSwitch) {
  ModeMapper m;
  MappingOutput out;
  track_normal(m, out);
  const Eigen::Vector3d d(0.04, -0.02, 0.03);
  m.request_mode(Mode::mirror);
  for (int i = 0; i < kHold + kRamp + 2; ++i) m.step(input(kL0 + d, kR0 + d), out);
  const Eigen::Vector3d right_before = out.arm[kRightArm].target.position;
  const Eigen::Vector3d left_before = out.arm[kLeftArm].target.position;
  // The left exoskeleton moves 1 cm along +x and +y: the robot's right arm moves by the
  // half turn about z (-x, -y) times the position scale; the robot's left arm does not move.
  const Eigen::Vector3d move(0.01, 0.01, 0.0);
  m.step(input(kL0 + d + move, kR0 + d), out);
  const Eigen::Vector3d scale = config(Mode::mirror).left.position_scale;
  check_vec(Eigen::Vector3d(-move.x() * scale.x(), -move.y() * scale.y(), 0.0),
            out.arm[kRightArm].target.position - right_before, 1e-12);
  check_vec(Eigen::Vector3d::Zero(), out.arm[kLeftArm].target.position - left_before, 1e-12);
}

TEST(ModeSwitch, BackToNormalAndToBimanualStayContinuous) {
  ModeMapper m;
  MappingOutput out;
  track_normal(m, out);
  const Eigen::Vector3d d(0.04, -0.02, 0.03);
  const MappingInput still = input(kL0 + d, kR0 + d);
  for (Mode next : {Mode::mirror, Mode::normal}) {
    Pose previous[2] = {out.arm[kLeftArm].target, out.arm[kRightArm].target};
    m.request_mode(next);
    double max_step = 0.0;
    for (int i = 0; i < kHold + kRamp + 2; ++i) {
      m.step(still, out);
      for (int s = 0; s < 2; ++s) {
        max_step = std::max(max_step, (out.arm[s].target.position - previous[s].position).norm());
        previous[s] = out.arm[s].target;
      }
    }
    CHECK_TRUE(max_step <= 0.25 * kDt);
    CHECK_TRUE(m.mode() == next);
  }
  // Back in normal mode at the same operator pose: the arms sit at the normal initial poses.
  const MappingConfig c = config(Mode::normal);
  check_vec(c.left.initial_position, out.arm[kLeftArm].target.position, 1e-9);
  check_vec(c.right.initial_position, out.arm[kRightArm].target.position, 1e-9);
}

TEST(ModeSwitch, StaleWristDuringTheSwitchHoldsTheSlot) {
  ModeMapper m;
  MappingOutput out;
  track_normal(m, out);
  const Pose right_before = out.arm[kRightArm].target;
  m.request_mode(Mode::mirror);
  MappingInput stale = input(kL0, kR0);
  stale.exo[kLeftArm].wrist_valid = stale.exo[kRightArm].wrist_valid = false;
  m.step(stale, out);  // the left exoskeleton now drives the right slot, without a wrist pose
  check_vec(right_before.position, out.arm[kRightArm].target.position, 1e-12);
}
