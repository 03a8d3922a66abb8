// Both arms: mode routing (mirror swaps sides), the start gesture gating the start, grippers
// following their arm, and an allocation-free cycle.

#include "pipeline/mapping/mode_mapper.hpp"
#include "firmware_like/alloc_guard.hpp"
#include "test/mapping/mapping_test_util.hpp"

#include <numbers>

using namespace ace::mapping;
using namespace ace::mapping::test;

namespace {

constexpr int kLeft = 0;
constexpr int kRight = 1;

// A flat hand (mean tip/base angle well under 15 deg), thumb and index tips 6.5 cm apart.
HandKeypoints flat_hand() {
  HandKeypoints h = zero_keypoints();
  const int tips[5] = {4, 8, 12, 16, 20};
  const int bases[5] = {1, 5, 9, 13, 17};
  for (int f = 0; f < 5; ++f) {
    const double spread = (f - 2) * 0.0125;
    h[bases[f]] = Eigen::Vector3d(0.05, spread, 0);
    h[tips[f]] = Eigen::Vector3d(0.15, 3 * spread, 0) +
                 Eigen::Vector3d(0, 0, 0.15 * std::tan(5.0 * std::numbers::pi / 180.0));
  }
  h[4].y() = -0.0325;
  h[8].y() = 0.0325;  // |tip4 - tip8| = 0.065 m (same x and z)
  return h;
}

MappingInput input(const Eigen::Vector3d& left, const Eigen::Vector3d& right, bool hands) {
  MappingInput in;
  in.dt = 1.0 / 30.0;
  in.exo[kLeft].wrist_valid = in.exo[kRight].wrist_valid = true;
  in.exo[kLeft].wrist = pose(left);
  in.exo[kRight].wrist = pose(right);
  in.exo[kLeft].hand_valid = in.exo[kRight].hand_valid = hands;
  if (hands) in.exo[kLeft].hand = in.exo[kRight].hand = flat_hand();
  return in;
}

MappingConfig plain(ReferenceRobot robot, Mode mode) {
  MappingConfig c = reference_config(robot, mode);
  c.hold_cycles = 0;
  c.ramp_cycles = 1;
  c.left.filter.kind = c.right.filter.kind = FilterKind::none;
  return c;
}

}  // namespace

TEST_GROUP(ModeMapper){};

TEST(ModeMapper, RobotSideByMode) {
  CHECK_TRUE(robot_side(Mode::normal, Side::left) == Side::left);
  CHECK_TRUE(robot_side(Mode::bimanual, Side::right) == Side::right);
  CHECK_TRUE(robot_side(Mode::mirror, Side::left) == Side::right);
  CHECK_TRUE(robot_side(Mode::mirror, Side::right) == Side::left);
}

TEST(ModeMapper, MirrorRoutesTheLeftExoskeletonToTheRobotsRightArm) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::mirror);
  c.start.required = false;
  ModeMapper m;
  CHECK_TRUE(m.configure(c).is_ok());
  MappingOutput out;
  const Eigen::Vector3d l0(0.03, 0.45, 0.25);
  const Eigen::Vector3d r0(-0.03, 0.45, 0.25);
  m.step(input(l0, r0, false), out);
  // Left exo moves +2 cm in x only: the robot's right arm (slot 1) moves -3 cm in x.
  m.step(input(l0 + Eigen::Vector3d(0.02, 0, 0), r0, false), out);
  check_vec({0.29, 0.1, 0.145}, out.arm[kRight].target.position, 1e-12);
  check_vec({-0.32, 0.1, 0.145}, out.arm[kLeft].target.position, 1e-12);
  // Robot frame: the right arm is on the robot's -y side.
  CHECK_TRUE(out.arm[kRight].robot.position.y() < 0.0);
  CHECK_TRUE(out.arm[kLeft].robot.position.y() > 0.0);
}

TEST(ModeMapper, StartWaitsForTheFlatHandGesture) {
  const MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  ModeMapper m;
  CHECK_TRUE(m.configure(c).is_ok());
  MappingOutput out;
  const Eigen::Vector3d l(0.03, 0.45, 0.25);
  const Eigen::Vector3d r(-0.03, 0.45, 0.25);
  for (int i = 0; i < 5; ++i) m.step(input(l, r, false), out);  // no hands: nothing happens
  CHECK_FALSE(out.started);
  for (int i = 1; i < 50; ++i) {
    m.step(input(l, r, true), out);
    CHECK_FALSE(out.started);
    CHECK_TRUE(out.arm[kLeft].phase == ArmPhase::waiting);
    DOUBLES_EQUAL(i / 50.0, out.start_progress, 1e-12);
  }
  m.step(input(l, r, true), out);  // 50th accepted frame
  CHECK_TRUE(out.started);
  CHECK_TRUE(out.arm[kLeft].phase == ArmPhase::tracking);
  CHECK_TRUE(out.arm[kRight].phase == ArmPhase::tracking);
}

TEST(ModeMapper, SingleArmAlsoWaitsForTheGesture) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.left.enabled = false;
  c.start.frames = 2;
  ModeMapper m;
  CHECK_TRUE(m.configure(c).is_ok());
  MappingOutput out;
  m.step(input({0, 0, 0}, {-0.03, 0.45, 0.25}, false), out);
  CHECK_FALSE(out.started);
  CHECK_FALSE(out.arm[kLeft].active);
  CHECK_TRUE(out.arm[kRight].active);
  m.step(input({0, 0, 0}, {-0.03, 0.45, 0.25}, true), out);
  m.step(input({0, 0, 0}, {-0.03, 0.45, 0.25}, true), out);
  CHECK_TRUE(out.started);
}

TEST(ModeMapper, GripperFollowsItsRobotArm) {
  MappingConfig c = plain(ReferenceRobot::gr1_gripper, Mode::mirror);
  c.start.required = false;
  ModeMapper m;
  CHECK_TRUE(m.configure(c).is_ok());
  MappingInput in = input({0, 0, 0}, {0, 0, 0}, true);
  in.exo[kRight].hand[8].y() = 0.0475;  // right hand: 8 cm pinch -> open
  MappingOutput out;
  m.step(in, out);
  DOUBLES_EQUAL(0.5, out.gripper[kRight], 1e-12);  // driven by the left hand (6.5 cm)
  DOUBLES_EQUAL(1.0, out.gripper[kLeft], 1e-12);
  in.exo[kLeft].hand_valid = false;  // hand lost: the gripper keeps its value
  m.step(in, out);
  DOUBLES_EQUAL(0.5, out.gripper[kRight], 1e-12);
}

TEST(ModeMapper, StaleWristHoldsTheArm) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.start.required = false;
  ModeMapper m;
  CHECK_TRUE(m.configure(c).is_ok());
  MappingOutput out;
  m.step(input({0.03, 0.45, 0.25}, {-0.03, 0.45, 0.25}, false), out);
  m.step(input({0.05, 0.45, 0.25}, {-0.03, 0.45, 0.25}, false), out);
  const Eigen::Vector3d held = out.arm[kLeft].target.position;
  MappingInput in = input({0.5, 0.5, 0.5}, {-0.03, 0.45, 0.25}, false);
  in.exo[kLeft].wrist_valid = false;
  m.step(in, out);
  CHECK_TRUE(out.arm[kLeft].input_rejected);
  check_vec(held, out.arm[kLeft].target.position, 0.0);
}

TEST(ModeMapper, ConfigureRejectsInvalidConfiguration) {
  MappingConfig c;
  c.right.workspace_radius = 0.0;
  ModeMapper m;
  const ace::Status s = m.configure(c);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("right.radius") != std::string::npos);
}

TEST(ModeMapper, FullCycleDoesNotAllocate) {
  MappingConfig c = reference_config(ReferenceRobot::xarm_ability, Mode::mirror);
  c.left.filter.kind = FilterKind::one_euro;
  c.start.frames = 5;
  ModeMapper m;
  CHECK_TRUE(m.configure(c).is_ok());
  MappingOutput out;
  MappingInput in = input({0.03, 0.45, 0.25}, {-0.03, 0.45, 0.25}, true);
  const ace::alloc::Scope scope;
  for (int i = 0; i < 300; ++i) {
    if (i == 120) m.request_clutch_release();
    if (i == 140) m.request_recenter();
    if (i == 160) m.request_remap_rotation();
    if (i == 180) m.request_remap_position();
    if (i == 200) m.request_axis_lock(0, true);
    if (i == 220) m.request_axis_lock(0, false);
    in.exo[kLeft].wrist.position.x() = 0.03 + 0.0005 * (i > 10 ? i - 10 : 0);
    in.exo[kLeft].hand_valid = (i % 7) != 0;
    m.step(in, out);
  }
  CHECK_TRUE(out.started);
  CHECK_EQUAL(0u, scope.allocations());
}
