// The exoskeleton model files against an independent derivation: the URDF joint origins of the
// reference design, written out below as numbers and composed as explicit 4x4 matrices.

#include "test/kinematics/kinematics_test_util.hpp"

#include <cstdlib>
#include <numbers>
#include <string>

using namespace ace::kinematics;
using namespace ace::kinematics::test;

namespace {

struct Origin {
  double x, y, z, roll, pitch, yaw;
};

// Reference URDF origins (base to ee_c), at the files' full precision.
// left_arm.urdf, joints 1, 2, 3, 4, 5, 6, ee
const Origin kLeftArm[7] = {
    {-0.0153000000000001, -2.77555756156289e-17, 0.054999999999999, -1.5707963267949,
     3.19189119579731e-16, -1.5707963267949},
    {-1.03944630680531e-15, -0.299999999999998, 5.91887650003287e-15, -3.14159265358979,
     -2.59754500539932e-15, -1.49395351091517e-14},
    {-0.00740000000000395, 0.0177500000000017, -0.0152999999999997, 1.57079632679493,
     -1.57079632679487, 0},
    {2.63866561045195e-16, 0.0255000000000001, 0.0205, 1.5707963267949, -0.0112531977918222,
     -1.02828393597717e-14},
    {-0.0185000000000116, -0.00740000000000396, -0.311200000000017, -3.73398086472034e-14,
     1.5707963267948, 0},
    {0.00760000000005728, 0.0177500000000477, -0.0152999999999636, 1.57079632679498,
     -1.57079632679486, 0},
    {1.17961196366423e-15, -0.123999999999999, -0.0744999999999954, -1.57079632679491,
     -2.88131465394543e-17, -1.5707963267949},
};
// right_arm.urdf, joints 1, 2, 3, 4, 5, 6, ee
const Origin kRightArm[7] = {
    {0.0153, -1.21430643318376e-16, 0.0549999999999989, -1.5707963267949, -3.19189119579724e-16,
     1.5707963267949},
    {-1.58692503582359e-15, -0.299999999999999, -3.38271077815477e-16, -3.14159265358979,
     6.6613381477544e-16, -5.75112534116134e-15},
    {0.00759999999999463, 0.0177499999999971, -0.0153000000000152, 1.57079632679479,
     1.57079632679489, 0},
    {2.62528691048287e-16, 0.0255000000000001, 0.0204999999999999, 1.5707963267949,
     -0.0112531977918372, -4.57614423271246e-15},
    {0.0184999999999984, -0.00759999999999783, -0.311200000000005, -1.42754589220475e-14,
     -1.57079632679482, 0},
    {-0.00739999999996621, 0.0177500000000618, -0.0153000000000863, 1.57079632679485,
     1.57079632679488, 0},
    {1.16573417585641e-15, -0.124, -0.0744999999999955, 1.57079632679491, 2.62355118613939e-17,
     1.5707963267949},
};
// left_arm_m.urdf, joints 1, 2, 3, 4, 5, 6, ee
const Origin kLeftArmM[7] = {
    {-0.00395993139007153, -0.0550000000000027, -0.0147786651422079, -2.83649829549445e-13,
     0.261799387799077, -1.41099973898387e-13},
    {-1.62458449839923e-13, -0.300000000000242, -1.10866177349678e-14, 3.14159265358951,
     -7.28451935254016e-14, -9.2134271856747e-14},
    {-0.00740000000000204, 0.017750000000001, -0.0153000000000094, 1.57079632679491,
     -1.57079632679485, 0},
    {2.68557331720475e-16, 0.0255000000000001, 0.0204999999999999, 1.5707963267949,
     -0.0112531977918372, -1.06751772819812e-14},
    {-0.0185000000000001, -0.00739999999999641, -0.311200000000035, -1.57079632679492,
     1.56564868497754, -1.57079632679365},
    {0.00760000000007816, 0.0177500000000721, -0.0152999999999935, 1.57079632239082,
     -1.5707878466135, 3.56890702878895e-09},
    {1.18655085756814e-15, -0.124, -0.0744999999999954, -1.57079632679491, -2.63473574757036e-17,
     -1.5707963267949},
};
// right_arm_m.urdf, joints 1, 2, 3, 4, 5, 6, ee
const Origin kRightArmM[7] = {
    {0.00395993139006859, -0.054999999999999, -0.0147786651422227, -1.5149872090954e-15,
     -0.261799387799151, 1.06529458326039e-15},
    {3.72954789373289e-16, -0.299999999999999, -1.36696209906972e-15, -3.14159265358979,
     1.90125255406065e-15, -2.80535238997717e-15},
    {0.00760000000000759, 0.0177499999999985, -0.0153000000000581, 1.57079632679479,
     1.57079632679449, 0},
    {2.63985424278156e-16, 0.0255000000000001, 0.0205, 1.5707963267949, -0.0112531977918371,
     -1.00102301554536e-14},
    {0.0184999999999944, -0.00760000000000943, -0.311200000000028, -5.48411954824226e-14,
     -1.57079632679483, 0},
    {-0.00739999999996349, 0.0177500000000639, -0.0153000000000947, 1.57079632679484,
     1.57079632679489, 0},
    {1.1067535776732e-15, -0.124, -0.0744999999999955, 1.57079632679491, 2.9290282597286e-17,
     1.5707963267949},
};

std::string model_path(const std::string& file) {
  const char* root = std::getenv("ACE_SOURCE_ROOT");  // tests normally run from the checkout
  return (root != nullptr ? std::string(root) + "/" : std::string()) + "robots/exo/" + file;
}

struct Lengths {
  double upper_arm = 0.300, forearm = 0.3112, hand_reach = 0.124, hand_drop = 0.0745;
};

// Six revolute joints about z, then the fixed ee joint. The adjustable links replace the
// upper-arm (joint 2 y), forearm (joint 5 z) and wrist module (ee y and z) offsets.
Eigen::Matrix4d derive(const Origin (&o)[7], const double (&q)[6], const Lengths& l = {}) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 7; ++i) {
    Origin oi = o[i];
    if (i == 1) oi.y = -l.upper_arm;
    if (i == 4) oi.z = -l.forearm;
    if (i == 6) {
      oi.y = -l.hand_reach;
      oi.z = -l.hand_drop;
    }
    t = t * urdf_origin(oi.x, oi.y, oi.z, oi.roll, oi.pitch, oi.yaw);
    if (i < 6) t = t * rot_z(q[i]);
  }
  return t;
}

void check_arm(const char* file, const Origin (&o)[7], double tol) {
  const TestModel model = model_from_file(model_path(file));
  CHECK_EQUAL(6, model.dof());
  STRCMP_EQUAL("ee_c", model.tip_name().c_str());
  STRCMP_EQUAL("base", model.base_link().c_str());
  const double poses[5][6] = {
      {0, 0, 0, 0, 0, 0},
      {0.3, -0.5, 0.7, -0.2, 0.4, -0.6},
      {-1.2, 1.0, -0.4, 1.4, -1.1, 0.9},
      {1.5, 0.2, 1.3, -1.5, 0.05, 1.5},
      {0, 1.571, 0, 0, 0, 0},
  };
  for (const auto& q : poses) {
    TestData data;
    CHECK_TRUE(forward_kinematics(model, data, Eigen::Map<const Eigen::Matrix<double, 6, 1>>(q)));
    check_pose(derive(o, q), data, tol);
  }
}

TestData fk(const TestModel& model, const double (&q)[6]) {
  TestData data;
  CHECK_TRUE(forward_kinematics(model, data, Eigen::Map<const Eigen::Matrix<double, 6, 1>>(q)));
  return data;
}

}  // namespace

TEST_GROUP(ExoModels){};

// Design values replace CAD noise of about 1e-13 in the desktop arms.
TEST(ExoModels, RightArmMatchesTheUrdfDerivation) {
  check_arm("right_arm.yaml", kRightArm, 1e-9);
}
TEST(ExoModels, LeftArmMatchesTheUrdfDerivation) {
  check_arm("left_arm.yaml", kLeftArm, 1e-9);
}

// The mobile-mount files round joint 6's 8.5e-6 rad CAD deviation to the design pi/2.
TEST(ExoModels, RightArmMobileMatchesTheUrdfDerivation) {
  check_arm("right_arm_m.yaml", kRightArmM, 1e-5);
}
TEST(ExoModels, LeftArmMobileMatchesTheUrdfDerivation) {
  check_arm("left_arm_m.yaml", kLeftArmM, 1e-5);
}

TEST(ExoModels, ZeroAndCalibrationPosesMatchThePublishedNumbers) {
  // ace-reference: q = 0 puts ee_c at (0.035, 0.476, 0.268) m (left) and (-0.033, 0.476,
  // 0.267) m (right); the calibration pose (joint 2 at -+1.571) at about (+-0.03, 0.087, 0.831).
  const TestModel left = model_from_file(model_path("left_arm.yaml"));
  const TestModel right = model_from_file(model_path("right_arm.yaml"));
  const Eigen::Vector3d l0 = fk(left, {0, 0, 0, 0, 0, 0}).tip_position;
  const Eigen::Vector3d r0 = fk(right, {0, 0, 0, 0, 0, 0}).tip_position;
  CHECK((l0 - Eigen::Vector3d(0.035, 0.476, 0.268)).norm() < 1e-3);
  CHECK((r0 - Eigen::Vector3d(-0.033, 0.476, 0.267)).norm() < 1e-3);
  const Eigen::Vector3d lc = fk(left, {0, -1.571, 0, 0, 0, 0}).tip_position;
  const Eigen::Vector3d rc = fk(right, {0, 1.571, 0, 0, 0, 0}).tip_position;
  CHECK((lc - Eigen::Vector3d(0.03, 0.087, 0.831)).norm() < 5e-3);
  CHECK((rc - Eigen::Vector3d(-0.03, 0.087, 0.831)).norm() < 5e-3);
}

TEST(ExoModels, LimitsMatchTheDesign) {
  const double pi = std::numbers::pi, deg70 = 70 * pi / 180;
  const TestModel right = model_from_file(model_path("right_arm.yaml"));
  const double right_lower[6] = {-pi / 2, -deg70, -pi / 2, -pi / 2, -deg70, -pi / 2};
  const double right_upper[6] = {pi / 2, pi / 2, pi / 4, pi / 2, deg70, pi / 2};
  const TestModel left = model_from_file(model_path("left_arm.yaml"));
  const double left_lower[6] = {-pi / 2, -pi / 2, -pi / 4, -pi / 2, -deg70, -pi / 2};
  const double left_upper[6] = {pi / 2, deg70, pi / 2, pi / 2, deg70, pi / 2};
  for (int i = 0; i < 6; ++i) {
    DOUBLES_EQUAL(right_lower[i], right.lower()[i], 1e-15);
    DOUBLES_EQUAL(right_upper[i], right.upper()[i], 1e-15);
    DOUBLES_EQUAL(left_lower[i], left.lower()[i], 1e-15);
    DOUBLES_EQUAL(left_upper[i], left.upper()[i], 1e-15);
  }
  const TestModel right_m = model_from_file(model_path("right_arm_m.yaml"));
  DOUBLES_EQUAL(pi, right_m.upper()[0], 1e-15);
  DOUBLES_EQUAL(3 * pi / 2, right_m.upper()[3], 1e-15);
  const TestModel left_m = model_from_file(model_path("left_arm_m.yaml"));
  DOUBLES_EQUAL(-pi, left_m.lower()[0], 1e-15);
  DOUBLES_EQUAL(-3 * pi / 2, left_m.lower()[3], 1e-15);
}

TEST(ExoModels, AdjustedLinkLengthsMoveTheTip) {
  BuildOptions options;
  options.lengths = {
      {"upper_arm", 0.33}, {"forearm", 0.29}, {"hand_reach", 0.13}, {"hand_drop", 0.07}};
  const TestModel right = model_from_file(model_path("right_arm.yaml"), options);
  Lengths l;
  l.upper_arm = 0.33;
  l.forearm = 0.29;
  l.hand_reach = 0.13;
  l.hand_drop = 0.07;
  const double q[6] = {0.3, -0.5, 0.7, -0.2, 0.4, -0.6};
  check_pose(derive(kRightArm, q, l), fk(right, q), 1e-9);
  // Straight arm (calibration pose): longer links raise the wrist by about the extra length.
  const TestModel base = model_from_file(model_path("right_arm.yaml"));
  BuildOptions longer;
  longer.lengths = {{"upper_arm", 0.35}};
  const TestModel stretched = model_from_file(model_path("right_arm.yaml"), longer);
  const double up[6] = {0, std::numbers::pi / 2, 0, 0, 0, 0};
  DOUBLES_EQUAL(0.05, fk(stretched, up).tip_position.z() - fk(base, up).tip_position.z(), 1e-3);
}

TEST(ExoModels, RightArmIsTheMirrorImageOfTheLeft) {
  // Mirror in x with every joint angle negated; each tip axis is the negated mirror image.
  // Not exact: joint 4's 0.645 deg CAD tilt has the same sign on both sides (about 3.5 mm at
  // the wrist) and some offsets differ by 0.2 mm (7.4 vs 7.6 mm).
  const TestModel left = model_from_file(model_path("left_arm.yaml"));
  const TestModel right = model_from_file(model_path("right_arm.yaml"));
  const Eigen::Matrix3d mirror = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const double poses[3][6] = {
      {0, 0, 0, 0, 0, 0}, {0.3, -0.5, 0.7, -0.2, 0.4, -0.6}, {-1.0, 0.9, -0.6, 1.2, -1.1, 0.8}};
  for (const auto& q : poses) {
    const double negated[6] = {-q[0], -q[1], -q[2], -q[3], -q[4], -q[5]};
    const TestData r = fk(right, q);
    const TestData l = fk(left, negated);
    CHECK((r.tip_position - mirror * l.tip_position).norm() < 5e-3);
    CHECK((r.tip_rotation + mirror * l.tip_rotation).norm() < 0.05);
  }
}
