// The robot arm model files against independent derivations: (1) tip poses worked out by hand
// from the maker's URDF numbers (the derivation is in the comments), (2) at general poses, the
// URDF joint origins and axes written out below and composed as explicit 4x4 matrices (not
// through the model reader, the chain folding or the FK pass).

#include "test/ik/ik_test_util.hpp"

#include <vector>

using namespace ace;
using namespace ace::ik::test;

namespace {

struct UrdfJoint {
  double x, y, z, roll, pitch, yaw;  // <origin>
  double ax, ay, az;                 // <axis>
};

// Base -> tip: movable joints then the fixed tail (origin only).
struct UrdfArm {
  std::vector<UrdfJoint> joints;
  Eigen::Matrix4d tail = Eigen::Matrix4d::Identity();
};

// xarm7_ability__xarm7__xarm7.urdf, joint1..joint7 (joint_eef is the identity).
UrdfArm xarm7() {
  return {{{0, 0, 0.267, 0, 0, 0, 0, 0, 1},
           {0, 0, 0, -1.5708, 0, 0, 0, 0, 1},
           {0, -0.293, 0, 1.5708, 0, 0, 0, 0, 1},
           {0.0525, 0, 0, 1.5708, 0, 0, 0, 0, 1},
           {0.0775, -0.3425, 0, 1.5708, 0, 0, 0, 0, 1},
           {0, 0, 0, 1.5708, 0, 0, 0, 0, 1},
           {0.076, 0.097, 0, -1.5708, 0, 0, 0, 0, 1}},
          Eigen::Matrix4d::Identity()};
}

// franka__franka.urdf, panda_joint1..7, then panda_joint8 and panda_hand_joint.
UrdfArm panda() {
  const double h = 1.57079632679;
  return {{{0, 0, 0.333, 0, 0, 0, 0, 0, 1},
           {0, 0, 0, -h, 0, 0, 0, 0, 1},
           {0, -0.316, 0, h, 0, 0, 0, 0, 1},
           {0.0825, 0, 0, h, 0, 0, 0, 0, 1},
           {-0.0825, 0.384, 0, -h, 0, 0, 0, 0, 1},
           {0, 0, 0, h, 0, 0, 0, 0, 1},
           {0.088, 0, 0, h, 0, 0, 0, 0, 1}},
          origin(0, 0, 0.107, 0, 0, 0) * origin(0, 0, 0, 0, 0, -0.785398163397)};
}

// gr1__GR1T1__GR1T1.urdf, l_shoulder_pitch .. l_wrist_pitch (axes as exported, with CAD noise).
UrdfArm gr1_left() {
  return {{{0, 0.12662, 0.059054, 0.4364, 0, 0, 0, 1, 0},
           {0, 0.067, 0, -0.4364, 0, 0, 1, 0, -1.221e-05},
           {0, 0.040004, -0.057502, 0, 0, 0, 1.221e-05, 6.8349e-05, 1},
           {0, 1.2887e-05, -0.18855, 0, 0, 0, 0, 1, 6.8349e-05},
           {0, 0, -0.040504, 0, 0, 0, 1.221e-05, 6.8349e-05, 1},
           {0, 1.3775e-05, -0.20155, 0, 0, 0, 1, 0, -1.2211e-05},
           {0, 0, 0, 0, 0, 0, 0, 1, 6.8349e-05}},
          Eigen::Matrix4d::Identity()};
}

UrdfArm gr1_right() {
  return {{{0, -0.12663, 0.059037, -0.43627, 0, 0, 0, 1, 0},
           {0, -0.067, 0, 0.43627, 0, 0, 1, 0, -1.221e-05},
           {0, -0.039996, -0.057473, 0, 0, 0, 1.221e-05, 6.8349e-05, 1},
           {0, 1.2886e-05, -0.18853, 0, 0, 0, 0, 1, -6.835e-05},
           {0, 0, -0.0405, 0, 0, 0, 1.221e-05, 6.835e-05, 1},
           {0, 1.3775e-05, -0.20153, 0, 0, 0, 1, 0, 1.221e-05},
           {0, 0, 0, 0, 0, 0, 0, 1, -6.835e-05}},
          Eigen::Matrix4d::Identity()};
}

// h1__h1.urdf, left_shoulder_pitch_joint .. left_elbow_joint, then left_hand_keypoint_joint.
UrdfArm h1_left() {
  return {{{0.0055, 0.15535, 0.42999, 0.43633, 0, 0, 0, 1, 0},
           {-0.0055, 0.0565, -0.0165, -0.43633, 0, 0, 1, 0, 0},
           {0, 0, -0.1343, 0, 0, 0, 0, 0, 1},
           {0.0185, 0, -0.198, 0, 0, 0, 0, 1, 0}},
          origin(0.3, 0, 0, 0, 0, 1.57)};
}

UrdfArm h1_right() {
  return {{{0.0055, -0.15535, 0.42999, -0.43633, 0, 0, 0, 1, 0},
           {-0.0055, -0.0565, -0.0165, 0.43633, 0, 0, 1, 0, 0},
           {0, 0, -0.1343, 0, 0, 0, 0, 0, 1},
           {0.0185, 0, -0.198, 0, 0, 0, 0, 1, 0}},
          origin(0.3, 0, 0, 3.14, 0, -1.57)};
}

// z1.urdf, joint1..joint6.
UrdfArm z1() {
  return {{{0, 0, 0.0585, 0, 0, 0, 0, 0, 1},
           {0, 0, 0.045, 0, 0, 0, 0, 1, 0},
           {-0.35, 0, 0, 0, 0, 0, 0, 1, 0},
           {0.218, 0, 0.057, 0, 0, 0, 0, 1, 0},
           {0.07, 0, 0, 0, 0, 0, 0, 0, 1},
           {0.0492, 0, 0, 0, 0, 0, 1, 0, 0}},
          Eigen::Matrix4d::Identity()};
}

template <int D>
Eigen::Matrix4d compose(const UrdfArm& arm, const Eigen::Matrix<double, D, 1>& q) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int i = 0; i < D; ++i) {
    const UrdfJoint& j = arm.joints[static_cast<std::size_t>(i)];
    t = t * origin(j.x, j.y, j.z, j.roll, j.pitch, j.yaw) * rot(j.ax, j.ay, j.az, q[i]);
  }
  return t * arm.tail;
}

template <int D>
void check_against_urdf(const kinematics::Model<D>& model, const UrdfArm& arm, std::uint64_t seed) {
  LONGS_EQUAL(D, static_cast<int>(arm.joints.size()));
  Uniform u(seed);
  for (int n = 0; n < 5; ++n) {
    const Eigen::Matrix<double, D, 1> q = random_config(model, u);
    // 1e-9: the axes above carry 5 significant digits; the files hold the full export.
    check_pose(compose<D>(arm, q), fk(model, q), 1e-9 + 1e-4 * 1e-4);
  }
}

Eigen::Matrix4d pose(const Eigen::Matrix3d& r, double x, double y, double z) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = r;
  t(0, 3) = x, t(1, 3) = y, t(2, 3) = z;
  return t;
}

Eigen::Matrix3d rows(double a, double b, double c, double d, double e, double f, double g, double h,
                     double i) {
  Eigen::Matrix3d r;
  r << a, b, c, d, e, f, g, h, i;
  return r;
}

// The xArm file says 1.5708 for pi/2 (3.7e-6 rad off); hand values use pi/2 exactly.
constexpr double kRoundedHalfPi = 2e-5;

}  // namespace

TEST_GROUP(ArmFk){};

// q = 0: joint1 lifts 0.267; joint2 turns the frame by Rx(-90), so joint3's y offset -0.293
// points up (+0.293 z) and Rx(+90) restores the base axes; joint4 +0.0525 x, frame Rx(90) (its y
// is base z); joint5 offset (0.0775, -0.3425) is +0.0775 x and -0.3425 z, frame Rx(180); joint6
// Rx(270), whose y is -z: joint7's (0.076, 0.097) is +0.076 x, -0.097 z; frame Rx(180).
// Tip: (0.0525 + 0.0775 + 0.076, 0, 0.267 + 0.293 - 0.3425 - 0.097) = (0.206, 0, 0.1205).
TEST(ArmFk, Xarm7ZeroPoseByHand) {
  const auto q = Eigen::Matrix<double, 7, 1>::Zero().eval();
  check_pose(pose(rows(1, 0, 0, 0, -1, 0, 0, 0, -1), 0.206, 0, 0.1205), fk(arms().xarm7, q),
             kRoundedHalfPi);
}

// joint1 = 90 deg turns the whole zero pose about base z: x -> y, y -> -x.
TEST(ArmFk, Xarm7BaseTurnByHand) {
  Eigen::Matrix<double, 7, 1> q = Eigen::Matrix<double, 7, 1>::Zero();
  q[0] = M_PI / 2;
  check_pose(pose(rows(0, 1, 0, 1, 0, 0, 0, 0, -1), 0, 0.206, 0.1205), fk(arms().xarm7, q),
             kRoundedHalfPi);
}

// joint4 = 90 deg: joint4 sits at (0.0525, 0, 0.560) with frame Rx(90)Rz(90), whose axes are
// x = +z, y = -x, z = -y. joint5's offset (0.0775, -0.3425, 0) becomes +0.0775 z, +0.3425 x:
// (0.395, 0, 0.6375); after Rx(90) the frame's y is -y, z is +x; after joint6's Rx(90): y = +x,
// z = +y; joint7's (0.076, 0.097) becomes +0.097 x, +0.076 z: (0.492, 0, 0.7135); after Rx(-90)
// the tip axes are x = +z, y = -y, z = +x.
TEST(ArmFk, Xarm7ElbowByHand) {
  Eigen::Matrix<double, 7, 1> q = Eigen::Matrix<double, 7, 1>::Zero();
  q[3] = M_PI / 2;
  check_pose(pose(rows(0, 0, 1, 0, -1, 0, 1, 0, 0), 0.492, 0, 0.7135), fk(arms().xarm7, q),
             kRoundedHalfPi);
}

// q = 0 (joint4 = 0 lies outside its limits, FK does not care): up 0.333, joint3's -0.316 y in
// the Rx(-90) frame is +0.316 z (0.649), frame back to base axes; joint4 +0.0825 x, frame
// Rx(90); joint5's (-0.0825, 0.384) is -0.0825 x, +0.384 z (1.033), frame back to base axes;
// joint6 Rx(90); joint7 +0.088 x, frame Rx(180) (z down); link8 0.107 along -z (0.926); hand
// Rz(-45): x = (c, s, 0), y = (s, -c, 0), z = (0, 0, -1), c = s = sqrt(2)/2.
TEST(ArmFk, PandaZeroPoseByHand) {
  const double c = std::sqrt(0.5);
  const auto q = Eigen::Matrix<double, 7, 1>::Zero().eval();
  check_pose(pose(rows(c, c, 0, c, -c, 0, 0, 0, -1), 0.088, 0, 0.926), fk(arms().panda, q), 1e-10);
}

TEST(ArmFk, PandaBaseTurnByHand) {
  const double c = std::sqrt(0.5);
  Eigen::Matrix<double, 7, 1> q = Eigen::Matrix<double, 7, 1>::Zero();
  q[0] = -M_PI / 2;  // x -> -y, y -> x
  check_pose(pose(rows(c, -c, 0, -c, -c, 0, 0, 0, -1), 0, -0.088, 0.926), fk(arms().panda, q),
             1e-10);
}

// q = 0: the shoulder origin (0, 0.12662, 0.059054) with Rx(0.4364); the roll joint 0.067 along
// that frame's y, i.e. (0, 0.067 cos a, 0.067 sin a); Rx(-a) restores the base axes; then the
// straight offsets y 0.040004 + 1.2887e-5 + 1.3775e-5, z -0.057502 - 0.18855 - 0.040504 - 0.20155.
TEST(ArmFk, Gr1LeftZeroPoseByHand) {
  const double a = 0.4364;
  const double y = 0.12662 + 0.067 * std::cos(a) + 0.040004 + 1.2887e-5 + 1.3775e-5;
  const double z = 0.059054 + 0.067 * std::sin(a) - 0.057502 - 0.18855 - 0.040504 - 0.20155;
  const auto q = Eigen::Matrix<double, 7, 1>::Zero().eval();
  check_pose(pose(Eigen::Matrix3d::Identity(), 0, y, z), fk(arms().gr1_left, q), 1e-12);
}

TEST(ArmFk, Gr1RightZeroPoseByHand) {
  const double a = -0.43627;
  const double y = -0.12663 - 0.067 * std::cos(a) - 0.039996 + 1.2886e-5 + 1.3775e-5;
  const double z = 0.059037 - 0.067 * std::sin(a) - 0.057473 - 0.18853 - 0.0405 - 0.20153;
  const auto q = Eigen::Matrix<double, 7, 1>::Zero().eval();
  check_pose(pose(Eigen::Matrix3d::Identity(), 0, y, z), fk(arms().gr1_right, q), 1e-12);
}

// q = 0: shoulder (0.0055, 0.15535, 0.42999) with Rx(a), a = 0.43633; the roll joint's offset
// (-0.0055, 0.0565, -0.0165) in that frame is (-0.0055, 0.0565 c + 0.0165 s, 0.0565 s - 0.0165 c);
// Rx(-a) restores the base axes; then z -0.1343, (0.0185, 0, -0.198), the hand point 0.3 along x
// with yaw 1.57.
TEST(ArmFk, H1LeftZeroPoseByHand) {
  const double c = std::cos(0.43633), s = std::sin(0.43633);
  const double x = 0.0055 - 0.0055 + 0.0185 + 0.3;
  const double y = 0.15535 + 0.0565 * c + 0.0165 * s;
  const double z = 0.42999 + 0.0565 * s - 0.0165 * c - 0.1343 - 0.198;
  const double cy = std::cos(1.57), sy = std::sin(1.57);
  const auto q = Eigen::Matrix<double, 4, 1>::Zero().eval();
  check_pose(pose(rows(cy, -sy, 0, sy, cy, 0, 0, 0, 1), x, y, z), fk(arms().h1_left, q), 1e-12);
}

// The right arm mirrors y; its hand point has rpy (3.14, 0, -1.57): Rz(-1.57) Rx(3.14).
TEST(ArmFk, H1RightZeroPoseByHand) {
  const double c = std::cos(0.43633), s = std::sin(0.43633);
  const double y = -0.15535 - 0.0565 * c - 0.0165 * s;
  const double z = 0.42999 + 0.0565 * s - 0.0165 * c - 0.1343 - 0.198;
  const double cz = std::cos(-1.57), sz = std::sin(-1.57), cx = std::cos(3.14), sx = std::sin(3.14);
  // Rz Rx = [cz, -sz cx, sz sx; sz, cz cx, -cz sx; 0, sx, cx].
  const auto q = Eigen::Matrix<double, 4, 1>::Zero().eval();
  check_pose(pose(rows(cz, -sz * cx, sz * sx, sz, cz * cx, -cz * sx, 0, sx, cx), 0.3185, y, z),
             fk(arms().h1_right, q), 1e-12);
}

// q = 0: up 0.0585 + 0.045 = 0.1035 to the shoulder; x -0.35 + 0.218 + 0.07 + 0.0492 = -0.0128,
// z +0.057: (-0.0128, 0, 0.1605), base axes (the folded rest pose).
TEST(ArmFk, Z1ZeroPoseByHand) {
  const auto q = Eigen::Matrix<double, 6, 1>::Zero().eval();
  check_pose(pose(Eigen::Matrix3d::Identity(), -0.0128, 0, 0.1605), fk(arms().z1, q), 1e-12);
}

// joint2 = 90 deg about y at (0, 0, 0.1035) maps the shoulder-relative (-0.0128, 0, 0.057) to
// (0.057, 0, 0.0128); Ry(90) = [0 0 1; 0 1 0; -1 0 0]. With joint3 = -90 deg as well, the
// forearm is level: joint3 at (0, 0, 0.1035 + 0.35), then (0.218 + 0.07 + 0.0492, 0, 0.057).
TEST(ArmFk, Z1ShoulderAndElbowByHand) {
  Eigen::Matrix<double, 6, 1> q = Eigen::Matrix<double, 6, 1>::Zero();
  q[1] = M_PI / 2;
  check_pose(pose(rows(0, 0, 1, 0, 1, 0, -1, 0, 0), 0.057, 0, 0.1163), fk(arms().z1, q), 1e-12);
  q[2] = -M_PI / 2;
  check_pose(pose(Eigen::Matrix3d::Identity(), 0.3372, 0, 0.5105), fk(arms().z1, q), 1e-12);
}

TEST(ArmFk, EveryArmMatchesItsUrdfAtGeneralPoses) {
  check_against_urdf(arms().xarm7, xarm7(), 1);
  check_against_urdf(arms().panda, panda(), 2);
  check_against_urdf(arms().gr1_left, gr1_left(), 3);
  check_against_urdf(arms().gr1_right, gr1_right(), 4);
  check_against_urdf(arms().h1_left, h1_left(), 5);
  check_against_urdf(arms().h1_right, h1_right(), 6);
  check_against_urdf(arms().z1, z1(), 7);
}
