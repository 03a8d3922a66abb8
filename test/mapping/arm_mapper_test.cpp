// Per-arm mapping against hand-computed numbers: Eq. 1, the rotation mapping, the mirror, the
// safety sphere and limits, clutch continuity, ramps and holds. Expected rotations were worked
// out from the equations in docs/mapping.md with explicit elementary rotations.

#include "pipeline/mapping/arm_mapper.hpp"
#include "firmware_like/alloc_guard.hpp"
#include "test/mapping/mapping_test_util.hpp"

#include <cmath>
#include <limits>
#include <numbers>

using namespace ace::mapping;
using namespace ace::mapping::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
const Eigen::Matrix3d kRobotFromTarget = rows({0, 1, 0, -1, 0, 0, 0, 0, 1});
// wrist_init_rot of the reference's right arm in normal mode.
const Eigen::Matrix3d kInitRight = rows({0, 0, -1, -1, 0, 0, 0, 1, 0});
const Eigen::Vector3d kEngage(0.03, 0.45, 0.25);  // operator wrist at the start
const Eigen::Vector3d kMoved(0.05, 0.43, 0.29);   // kEngage + (0.02, -0.02, 0.04)

MappingConfig plain(ReferenceRobot robot, Mode mode) {
  MappingConfig c = reference_config(robot, mode);
  c.hold_cycles = 0;
  c.ramp_cycles = 1;
  c.left.filter.kind = FilterKind::none;
  c.right.filter.kind = FilterKind::none;
  return c;
}

void configure(ArmMapper& m, const ArmMappingConfig& arm, const MappingConfig& shared) {
  const ace::Status s = m.configure(arm, shared);
  if (!s) FAIL(s.message().c_str());
}

ArmTarget step(ArmMapper& m, const Eigen::Vector3d& p,
               const Eigen::Matrix3d& r = Eigen::Matrix3d::Identity()) {
  ArmTarget out;
  m.step(pose(p, r), 0.01, out);
  return out;
}

double angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a * b.transpose()).angle();
}

}  // namespace

TEST_GROUP(ArmMapper){};

TEST(ArmMapper, WaitsAtTheInitialPoseInTheRobotFrame) {
  // h1 normal left: init (-0.32, 0.10, 0.145) in the config frame is (0.10, 0.32, 0.145) in
  // the robot frame (reference section 4.1).
  const MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  ArmMapper m;
  configure(m, c.left, c);
  const ArmTarget out = step(m, {0.3, 0.1, 0.2}, rot_x(1.0));
  CHECK_TRUE(out.phase == ArmPhase::waiting);
  check_vec({-0.32, 0.1, 0.145}, out.target.position);
  check_vec({0.1, 0.32, 0.145}, out.robot.position);
  check_mat(c.left.initial_rotation, out.target.rotation);
}

TEST(ArmMapper, EquationOneAndTheRotationMappingOnHandNumbers) {
  const MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  ArmTarget out = step(m, kEngage);
  CHECK_TRUE(out.phase == ArmPhase::tracking);
  // The engage pose maps to the initial position; the rotation carries the 20 deg roll offset:
  // Rx(20 deg) * init.
  check_vec({0.32, 0.1, 0.145}, out.target.position);
  check_mat(rot_x(20 * kDeg) * kInitRight, out.target.rotation);

  // x_e = 1.5 (x_h - c_h) + c_t = (0.32, 0.1, 0.145) + 1.5 (0.02, -0.02, 0.04).
  // Wrist yaw 0.1 rad -> scaled 0.2: R = Rz(0.2) Rx(20 deg) init.
  out = step(m, kMoved, rot_z(0.1));
  check_vec({0.35, 0.07, 0.205}, out.target.position);
  check_vec({0.07, -0.35, 0.205}, out.robot.position);
  const Eigen::Matrix3d expected =
      rows({0.186688104125, 0.067948912993, -0.980066577841, -0.920961331076, -0.335202511422,
            -0.198669330795, -0.342020143326, 0.939692620786, 0.0});
  check_mat(expected, out.target.rotation, 1e-11);
  check_mat(kRobotFromTarget * expected, out.robot.rotation, 1e-11);
  CHECK_FALSE(out.outside_sphere || out.position_limited || out.rotation_limited);
}

TEST(ArmMapper, PerAxisPositionScale) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.right.position_scale = {1.0, 2.0, 0.5};
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, kEngage);
  check_vec({0.34, 0.06, 0.165}, step(m, kMoved).target.position);
}

TEST(ArmMapper, YawScaleIsHonoured) {
  // The reference scaled yaw by pitch_scale; with yaw_scale 1 a 0.1 rad yaw stays 0.1 rad.
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.right.rotation_scale = {2.0, 2.0, 1.0};
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, kEngage);
  const Eigen::Matrix3d expected =
      rows({0.093812724931, 0.034145039470, -0.995004165278, -0.934998071763, -0.340311467218,
            -0.099833416647, -0.342020143326, 0.939692620786, 0.0});
  check_mat(expected, step(m, kEngage, rot_z(0.1)).target.rotation, 1e-11);
}

TEST(ArmMapper, RotationLimitsClipTheScaledAngle) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.right.rotation_offset_deg.setZero();
  c.right.rotation_max.z() = 0.15;
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, kEngage);
  const ArmTarget out = step(m, kEngage, rot_z(0.1));  // 0.2 clipped to 0.15
  CHECK_TRUE(out.rotation_limited);
  check_mat(rot_z(0.15) * kInitRight, out.target.rotation);
}

TEST(ArmMapper, MirrorModeOnHandNumbers) {
  // h1 mirror, left exoskeleton (drives the robot's right arm). Reference order: pre-mirror
  // target 1.5 (0.02, -0.02, 0.04) + (-0.32, -0.1, 0.145) = (-0.29, -0.13, 0.205), then the
  // 180 deg turn about z: (0.29, 0.13, 0.205).
  const MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::mirror);
  ArmMapper m;
  configure(m, c.left, c);
  m.request_start();
  step(m, kEngage);
  ArmTarget out = step(m, kMoved, rot_z(0.1));
  check_vec({0.29, 0.13, 0.205}, out.target.position);
  check_vec({0.13, -0.29, 0.205}, out.robot.position);
  // Reference procedure: Rz(pi) * [Rz(-0.2) Rx(-20 deg) * wrist_init_rot(mirror, left)].
  check_mat(rows({-0.186688104125, -0.067948912993, -0.980066577841, -0.920961331076,
                  -0.335202511422, 0.198669330795, -0.342020143326, 0.939692620786, 0.0}),
            out.target.rotation, 1e-11);
  // Pitch is not negated before the turn: Rz(pi) * [Ry(0.2) Rx(-20 deg) * init].
  out = step(m, kMoved, rot_y(0.1));
  check_mat(rows({0.067948912993, -0.186688104125, -0.980066577841, -0.939692620786,
                  -0.342020143326, 0.0, -0.335202511422, 0.920961331076, -0.198669330795}),
            out.target.rotation, 1e-11);
}

TEST(ArmMapper, MirrorIsAnInvolution) {
  const Pose p = pose({1, 2, 3}, rot_z(0.3) * rot_y(-0.2) * rot_x(0.7));
  const Pose once = mirror_pose(p);
  check_vec({-1, -2, 3}, once.position, 0.0);
  const Pose twice = mirror_pose(once);
  check_vec(p.position, twice.position, 0.0);
  check_mat(p.rotation, twice.rotation, 1e-15);
  check_mat(p.rotation, mirror_delta(mirror_delta(p.rotation)), 1e-15);
  // The delta reflection keeps roll and negates pitch and yaw.
  check_mat(rot_z(-0.3) * rot_y(0.2) * rot_x(0.7), mirror_delta(p.rotation), 1e-15);
}

TEST(ArmMapper, MirroredLeftEqualsTheRightArmFedTheReflectedMotion) {
  // Left exoskeleton in mirror mode and the right exoskeleton in normal mode both drive the
  // robot's right arm; fed reflected motions (position turned 180 deg about z, rotation delta
  // reflected) they command the same target.
  const MappingConfig cm = plain(ReferenceRobot::h1_inspire, Mode::mirror);
  const MappingConfig cn = plain(ReferenceRobot::h1_inspire, Mode::normal);
  ArmMapper left_mirror;
  ArmMapper right_normal;
  configure(left_mirror, cm.left, cm);
  configure(right_normal, cn.right, cn);
  left_mirror.request_start();
  right_normal.request_start();
  step(left_mirror, kEngage);
  step(right_normal, kEngage);
  const Eigen::Vector3d d(0.02, -0.02, 0.04);
  const Eigen::Matrix3d dr = rot_z(0.1) * rot_y(0.05) * rot_x(-0.07);
  const ArmTarget a = step(left_mirror, kEngage + d, dr);
  const ArmTarget b =
      step(right_normal, kEngage + Eigen::Vector3d(-d.x(), -d.y(), d.z()), mirror_delta(dr));
  check_vec({0.29, 0.13, 0.205}, a.target.position);
  check_vec(a.target.position, b.target.position);
  check_mat(a.target.rotation, b.target.rotation, 1e-12);
}

TEST(ArmMapper, SafetySphereProjectsAndFlags) {
  MappingConfig c = plain(ReferenceRobot::franka_gripper, Mode::normal);
  c.right.position_scale.setOnes();
  c.right.position_max.z() = 10.0;
  ArmMapper m;
  configure(m, c.right, c);  // centre = init = (0.5, 0.3, 0.3), radius 0.3
  m.request_start();
  step(m, {0, 0, 0});
  ArmTarget out = step(m, {0.1, 0, 0});
  check_vec({0.6, 0.3, 0.3}, out.target.position);
  CHECK_FALSE(out.outside_sphere);
  out = step(m, {0.4, 0, 0});
  check_vec({0.8, 0.3, 0.3}, out.target.position);
  CHECK_TRUE(out.outside_sphere);
  // 0.5 m out along (0.6, 0.8, 0): back to 0.3 m along the same direction.
  out = step(m, {0.3, 0.4, 0});
  check_vec({0.68, 0.54, 0.3}, out.target.position, 1e-12);
  CHECK_TRUE(out.outside_sphere);
  // Never passed through, whatever the motion.
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p(std::sin(0.37 * i), std::cos(0.11 * i), std::sin(0.05 * i) * 2);
    out = step(m, p);
    CHECK_TRUE((out.target.position - c.right.workspace_center).norm() <= 0.3 + 1e-12);
  }
}

TEST(ArmMapper, PositionLimitsClampBeforeTheSphere) {
  const MappingConfig c = plain(ReferenceRobot::franka_gripper, Mode::normal);  // z <= 0.3
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, {0, 0, 0});
  // raw (0.5, 0.3, 0.45): inside the sphere, above the z limit.
  ArmTarget out = step(m, {0, 0, 0.1});
  check_vec({0.5, 0.3, 0.3}, out.target.position);
  CHECK_TRUE(out.position_limited);
  CHECK_FALSE(out.outside_sphere);
  // raw (0.725, 0.3, 0.525): 0.318 m out, so flagged; the z clamp alone brings it inside.
  out = step(m, {0.15, 0, 0.15});
  check_vec({0.725, 0.3, 0.3}, out.target.position);
  CHECK_TRUE(out.position_limited);
  CHECK_TRUE(out.outside_sphere);
}

TEST(ArmMapper, ZLimitIsPerRobotConfiguration) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.right.position_min.z() = 0.1;
  c.right.position_max.z() = 0.5;
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, kEngage);
  // z: 0.145 + 1.5 * 0.3 = 0.595 -> 0.5; 0.145 - 0.15 = -0.005 -> 0.1; 0.145 + 0.015 = 0.16.
  DOUBLES_EQUAL(0.5, step(m, kEngage + Eigen::Vector3d(0, 0, 0.3)).target.position.z(), 0.0);
  DOUBLES_EQUAL(0.1, step(m, kEngage + Eigen::Vector3d(0, 0, -0.1)).target.position.z(), 0.0);
  DOUBLES_EQUAL(0.16, step(m, kEngage + Eigen::Vector3d(0, 0, 0.01)).target.position.z(), 1e-12);
}

TEST(ArmMapper, ClutchEngageContinuesWithoutAJump) {
  const MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, kEngage);
  const ArmTarget a = step(m, kMoved, rot_z(0.1));
  check_vec({0.35, 0.07, 0.205}, a.target.position);

  m.request_clutch_release();
  const Eigen::Vector3d away(0.2, 0.3, 0.1);
  ArmTarget out = step(m, away, rot_x(0.3));  // operator repositions: target frozen
  CHECK_TRUE(out.phase == ArmPhase::clutched);
  check_vec(a.target.position, out.target.position, 0.0);
  check_mat(a.target.rotation, out.target.rotation, 0.0);

  m.request_recenter();
  out = step(m, away, rot_x(0.3));
  CHECK_TRUE(out.phase == ArmPhase::tracking);
  check_vec(a.target.position, out.target.position, 1e-15);
  check_mat(a.target.rotation, out.target.rotation, 1e-12);  // roll offset cancelled

  // Motion after the engage: +1 cm in x -> +1.5 cm; yaw 0.05 -> 0.1 on top of the frozen pose.
  out = step(m, away + Eigen::Vector3d(0.01, 0, 0), rot_z(0.05) * rot_x(0.3));
  check_vec({0.365, 0.07, 0.205}, out.target.position, 1e-12);
  check_mat(rot_z(0.1) * a.target.rotation, out.target.rotation, 1e-12);
}

TEST(ArmMapper, RecenterUnderTheFilterHasNoJump) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.right.filter.kind = FilterKind::exponential;
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  ArmTarget out;
  for (int i = 0; i < 10; ++i) out = step(m, kEngage + Eigen::Vector3d(0.003 * i, 0, 0));
  const ArmTarget before = out;
  m.request_recenter();
  out = step(m, {0.0, 0.2, 0.1}, rot_y(0.4));  // a very different operator pose
  check_vec(before.target.position, out.target.position, 1e-15);
  check_mat(before.target.rotation, out.target.rotation, 1e-12);
}

TEST(ArmMapper, HoldThenRampAtTheStart) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.hold_cycles = 3;
  c.ramp_cycles = 2;
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  ArmTarget out = step(m, kEngage);
  for (int i = 0; i < 3; ++i) {
    CHECK_TRUE(out.phase == ArmPhase::holding);
    check_vec({0.32, 0.1, 0.145}, out.target.position);
    check_mat(kInitRight, out.target.rotation);  // the offset-free initial rotation
    if (i < 2) out = step(m, kMoved);            // the operator moves during the hold
  }
  // Halfway: position halfway to 1.5 * (0.02, -0.02, 0.04) + init, rotation Rx(10 deg) init.
  out = step(m, kMoved);
  CHECK_TRUE(out.phase == ArmPhase::tracking);
  DOUBLES_EQUAL(0.5, out.ramp, 0.0);
  check_vec({0.335, 0.085, 0.175}, out.target.position, 1e-12);
  check_mat(rot_x(10 * kDeg) * kInitRight, out.target.rotation, 1e-12);
  out = step(m, kMoved);
  DOUBLES_EQUAL(1.0, out.ramp, 0.0);
  check_vec({0.35, 0.07, 0.205}, out.target.position, 1e-12);
  check_mat(rot_x(20 * kDeg) * kInitRight, out.target.rotation, 1e-12);
}

TEST(ArmMapper, PositionRemapRampsLinearlyToTheInitialPosition) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.ramp_cycles = 4;
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  for (int i = 0; i < 4; ++i) step(m, kEngage);
  const ArmTarget a = step(m, kMoved);
  const Eigen::Vector3d from(0.35, 0.07, 0.205);
  const Eigen::Vector3d to(0.32, 0.1, 0.145);
  check_vec(from, a.target.position, 1e-12);
  m.request_remap_position();
  double previous = (from - to).norm();
  for (int k = 1; k <= 4; ++k) {
    const ArmTarget out = step(m, kMoved);
    DOUBLES_EQUAL(k / 4.0, out.ramp, 0.0);
    check_vec(from + (k / 4.0) * (to - from), out.target.position, 1e-12);
    const double distance = (out.target.position - to).norm();
    CHECK_TRUE(distance < previous);
    previous = distance;
  }
  check_vec(to, step(m, kMoved).target.position, 1e-12);
}

TEST(ArmMapper, RotationRemapSlerpsBackToTheInitialRotation) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.ramp_cycles = 4;
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  for (int i = 0; i < 4; ++i) step(m, kEngage);
  step(m, kEngage, rot_z(0.1));  // Rz(0.2) Rx(20 deg) init: 0.2 rad from the rest rotation
  m.request_remap_rotation();
  const Eigen::Matrix3d rest = rot_x(20 * kDeg) * kInitRight;
  const double expected[4] = {0.15, 0.1, 0.05, 0.0};
  for (double e : expected) {
    DOUBLES_EQUAL(e, angle_between(step(m, kEngage, rot_z(0.1)).target.rotation, rest), 1e-9);
  }
}

TEST(ArmMapper, AxisLockFreezesOneAxisAndUnlockRampsBack) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  c.ramp_cycles = 2;
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, kEngage);
  step(m, kEngage);
  m.request_axis_lock(2, true);
  step(m, kEngage);
  ArmTarget out = step(m, kEngage + Eigen::Vector3d(0.02, 0, 0.1));
  check_vec({0.35, 0.1, 0.145}, out.target.position, 1e-12);
  m.request_axis_lock(2, false);
  out = step(m, kEngage + Eigen::Vector3d(0.02, 0, 0.1));
  check_vec({0.35, 0.1, 0.22}, out.target.position, 1e-12);  // halfway to z 0.295
  out = step(m, kEngage + Eigen::Vector3d(0.02, 0, 0.1));
  check_vec({0.35, 0.1, 0.295}, out.target.position, 1e-12);
}

TEST(ArmMapper, BimanualAnchorsAtTheContactPoints) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::bimanual);
  c.left.contact_operator_point = {0.1, 0.4, 0.2};
  c.left.contact_target_point = {-0.05, 0.05, 0.45};
  c.right.contact_operator_point = {-0.1, 0.4, 0.2};
  c.right.contact_target_point = {0.05, 0.05, 0.45};
  ArmMapper left;
  ArmMapper right;
  configure(left, c.left, c);
  configure(right, c.right, c);
  left.request_start();
  right.request_start();
  // Away from contact: Eq. 1 about the contact points, 1.5 * (-0.1, 0, 0).
  check_vec({-0.2, 0.05, 0.45}, step(left, {0.0, 0.4, 0.2}).target.position, 1e-12);
  check_vec({0.2, 0.05, 0.45}, step(right, {0.0, 0.4, 0.2}).target.position, 1e-12);
  // Camera mounts touching: the robot hands touch.
  check_vec({-0.05, 0.05, 0.45}, step(left, {0.1, 0.4, 0.2}).target.position, 1e-12);
  check_vec({0.05, 0.05, 0.45}, step(right, {-0.1, 0.4, 0.2}).target.position, 1e-12);
}

TEST(ArmMapper, CalibratedWorkspaceAnchorsEquationOne) {
  const MappingConfig c = plain(ReferenceRobot::xarm_ability, Mode::normal);
  WorkspaceMapping w;  // Algorithm 1 worked example: centre (0.3, 0.4, 0.6), scale 2.5
  w.human_center = {0.3, 0.4, 0.6};
  w.control_scale = 2.5;
  w.target_center = {0.25, 0.35, 0.5};
  ArmMapper m;
  configure(m, c.right, c);
  m.use_workspace(w);
  m.request_start();
  check_vec({0.5, 0.35, 0.5}, step(m, {0.4, 0.4, 0.6}).target.position, 1e-12);
  check_vec({0.25, 0.35, 0.5}, step(m, {0.3, 0.4, 0.6}).target.position, 1e-12);
  const ArmTarget edge = step(m, {0.5, 0.4, 0.6});  // exactly one robot radius out
  check_vec({0.75, 0.35, 0.5}, edge.target.position, 1e-12);
}

TEST(ArmMapper, NonFiniteInputRepeatsThePreviousTarget) {
  const MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, kEngage);
  const ArmTarget a = step(m, kMoved);
  const ArmTarget b = step(m, {std::nan(""), 0, 0});
  CHECK_TRUE(b.input_rejected);
  check_vec(a.target.position, b.target.position, 0.0);
}

TEST(ArmMapper, CorruptedRotationIsRejected) {
  const MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, kEngage);
  const ArmTarget a = step(m, kMoved);
  const ArmTarget b = step(m, kMoved, 3.0 * rot_z(0.1));  // scaled: not a rotation
  CHECK_TRUE(b.input_rejected);
  check_vec(a.target.position, b.target.position, 0.0);
}

TEST(ArmMapper, OverflowingTargetLandsOnASafePoint) {
  MappingConfig c = plain(ReferenceRobot::h1_inspire, Mode::normal);
  const double inf = std::numeric_limits<double>::infinity();
  c.right.position_min = Eigen::Vector3d::Constant(-inf);
  c.right.position_max = Eigen::Vector3d::Constant(inf);
  ArmMapper m;
  configure(m, c.right, c);
  m.request_start();
  step(m, kEngage);
  const ArmTarget out = step(m, {1e308, -1e308, 1e308});
  CHECK_TRUE(out.target.position.allFinite());
  CHECK_TRUE(out.outside_sphere);
  CHECK_TRUE((out.target.position - c.right.workspace_center).norm() <= 0.5 + 1e-12);
}

TEST(ArmMapper, PerCycleCallsDoNotAllocate) {
  MappingConfig c = reference_config(ReferenceRobot::h1_inspire, Mode::mirror);
  c.right.filter.kind = FilterKind::one_euro;
  c.right.filter.beta = 0.5;
  ArmMapper m;
  configure(m, c.right, c);
  ArmTarget out;
  const ace::alloc::Scope scope;
  for (int i = 0; i < 400; ++i) {
    if (i == 1) m.request_start();
    if (i == 150) m.request_clutch_release();
    if (i == 170) m.request_recenter();
    if (i == 200) m.request_remap_rotation();
    if (i == 250) m.request_remap_position();
    if (i == 300) m.request_axis_lock(1, true);
    if (i == 350) m.request_axis_lock(1, false);
    m.step(pose(kEngage + Eigen::Vector3d(0.001 * i, 0, 0), rot_z(0.002 * i)), 0.01, out);
    if (i % 50 == 0) m.hold(out);
  }
  CHECK_EQUAL(0u, scope.allocations());
}
