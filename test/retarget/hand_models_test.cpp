// The four hand models against independently derived fingertip positions: the fact sheet's
// table (computed from the hand descriptions with a separate implementation of the URDF
// convention, 4 decimals), and one chain per hand multiplied out here from its joint list with
// explicit elementary rotations. Also the mimic joints: expansion, and the narrowed boxes.

#include "test/retarget/retarget_test_util.hpp"

#include <cmath>
#include <numbers>

// CppUTest last.
#include <CppUTest/TestHarness.h>

using namespace ace;
using namespace ace::retarget;
using namespace ace::retarget::test;

namespace {

// yaml-cpp builds its tables on first use; doing it before the runner keeps the leak check on
// the code under test.
[[maybe_unused]] const bool kYamlWarmedUp = [] {
  kinematics::ModelSpec spec;
  (void)kinematics::load_model_file(source_path("robots/ability_hand/right_hand.yaml"), spec);
  (void)kinematics::parse_model_yaml("a: [unclosed\n", "warm-up", spec);
  (void)kinematics::parse_model_yaml("{a: [1, {b: c}]}\n", "warm-up", spec);
  return true;
}();

using Tips = double[5][3];  // thumb, index, middle, ring, pinky [m]

struct Case {
  Hand hand;
  const char* pose;
  double q[6];  // target_joints order of the preset
  Tips tips;
};

constexpr double kA = 2.0943951;  // Ability range
// Fact sheet §2.4 (dex-urdf hand descriptions, mimics unclamped).
const Case kCases[] = {
    {Hand::kAbilityRight,
     "zero",
     {0, 0, 0, 0, 0, 0},
     {{-0.0097, 0.1130, 0.0705},
      {-0.0123, 0.0303, 0.1731},
      {-0.0145, 0.0074, 0.1764},
      {-0.0133, -0.0159, 0.1739},
      {-0.0102, -0.0343, 0.1680}}},
    {Hand::kAbilityRight,
     "mid",
     {-kA / 2, kA / 2, kA / 2, kA / 2, kA / 2, kA / 2},
     {{0.0498, 0.0350, 0.1105},
      {0.0510, 0.0206, 0.0962},
      {0.0491, 0.0058, 0.0991},
      {0.0503, -0.0095, 0.0969},
      {0.0532, -0.0247, 0.0911}}},
    {Hand::kAbilityRight,
     "upper",
     {0, kA, kA, kA, kA, kA},
     {{0.0196, 0.0029, 0.0921},
      {-0.0105, 0.0274, 0.0700},
      {-0.0128, 0.0088, 0.0732},
      {-0.0117, -0.0104, 0.0709},
      {-0.0084, -0.0299, 0.0649}}},
    {Hand::kAbilityLeft,
     "zero",
     {0, 0, 0, 0, 0, 0},
     {{-0.0097, -0.1130, 0.0705},
      {-0.0123, -0.0303, 0.1731},
      {-0.0145, -0.0074, 0.1764},
      {-0.0134, 0.0159, 0.1739},
      {-0.0102, 0.0343, 0.1680}}},
    {Hand::kAbilityLeft,
     "mid",
     {-kA / 2, kA / 2, kA / 2, kA / 2, kA / 2, kA / 2},
     {{0.0498, -0.0350, 0.1105},
      {0.0510, -0.0206, 0.0962},
      {0.0491, -0.0058, 0.0991},
      {0.0503, 0.0095, 0.0969},
      {0.0532, 0.0247, 0.0911}}},
    {Hand::kAbilityLeft,
     "upper",
     {0, kA, kA, kA, kA, kA},
     {{0.0196, -0.0029, 0.0921},
      {-0.0105, -0.0274, 0.0700},
      {-0.0128, -0.0088, 0.0732},
      {-0.0117, 0.0104, 0.0709},
      {-0.0084, 0.0299, 0.0649}}},
    {Hand::kInspireRight,
     "zero",
     {0, 0, 0, 0, 0, 0},
     {{0.0438, 0.1127, 0.1186},
      {0.0011, 0.0290, 0.2137},
      {0.0010, 0.0070, 0.2171},
      {0.0009, -0.0163, 0.2135},
      {0.0013, -0.0387, 0.2037}}},
    {Hand::kInspireRight,
     "mid",
     {0.654, 0.3, 0.735, 0.735, 0.735, 0.735},
     {{0.0604, 0.0524, 0.1512},
      {0.0680, 0.0272, 0.1624},
      {0.0709, 0.0070, 0.1630},
      {0.0679, -0.0136, 0.1624},
      {0.0599, -0.0341, 0.1600}}},
    {Hand::kInspireRight,
     "upper",
     {1.308, 0.6, 1.47, 1.47, 1.47, 1.47},
     {{0.0205, 0.0204, 0.1514},
      {0.0379, 0.0247, 0.0928},
      {0.0382, 0.0070, 0.0903},
      {0.0379, -0.0100, 0.0929},
      {0.0367, -0.0277, 0.0994}}},
    {Hand::kInspireLeft,
     "zero",
     {0, 0, 0, 0, 0, 0},
     {{0.0331, -0.1151, 0.1189},
      {0.0011, -0.0290, 0.2137},
      {0.0010, -0.0069, 0.2171},
      {0.0009, 0.0163, 0.2135},
      {0.0013, 0.0387, 0.2037}}},
    {Hand::kInspireLeft,
     "mid",
     {0.654, 0.3, 0.735, 0.735, 0.735, 0.735},
     {{0.0565, -0.0571, 0.1516},
      {0.0680, -0.0272, 0.1624},
      {0.0709, -0.0070, 0.1630},
      {0.0679, 0.0136, 0.1624},
      {0.0599, 0.0341, 0.1600}}},
    {Hand::kInspireLeft,
     "upper",
     {1.308, 0.6, 1.47, 1.47, 1.47, 1.47},
     {{0.0205, -0.0208, 0.1518},
      {0.0379, -0.0247, 0.0928},
      {0.0382, -0.0070, 0.0903},
      {0.0379, 0.0100, 0.0929},
      {0.0367, 0.0277, 0.0994}}},
};

// Homogeneous transform of a URDF origin, written out: Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix4d origin(double x, double y, double z, double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch),
               cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix4d t;
  t << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr, x,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr, y,   //
      -sp, cp * sr, cp * cr, z,                                     //
      0, 0, 0, 1;
  return t;
}

// Rotation about the joint axis (0, 0, s), s = +-1.
Eigen::Matrix4d about_z(double q, double s = 1.0) {
  return origin(0, 0, 0, 0, 0, s * q);
}

Eigen::Vector3d tip_of(HandKinematics& k, const HandConfig& q, int tip) {
  std::array<Eigen::Vector3d, kMaxHandPoints> p{};
  CHECK_TRUE(k.evaluate(q, p.data(), nullptr));
  return p[static_cast<std::size_t>(tip + 1)] - p[0];
}

}  // namespace

TEST_GROUP(HandModels){};

TEST(HandModels, FingertipsMatchTheFactSheetTable) {
  int checked = 0;
  for (const Case& c : kCases) {
    auto k = tip_kinematics(hand_config(c.hand));
    HandConfig q(6);
    for (int j = 0; j < 6; ++j) q[j] = c.q[j];
    for (int f = 0; f < 5; ++f) {
      const Eigen::Vector3d p = tip_of(*k, q, f);
      for (int a = 0; a < 3; ++a) {
        // The table has 4 decimals; its own implementation agrees to about 1e-4 m.
        if (std::abs(p[a] - c.tips[f][a]) > 1.2e-4) {
          FAIL((std::string(hand_name(c.hand)) + " " + c.pose + " tip " + kFrames[f + 1] +
                " axis " + std::to_string(a) + ": got " + std::to_string(p[a]) + ", table " +
                std::to_string(c.tips[f][a]))
                   .c_str());
        }
        ++checked;
      }
    }
  }
  CHECK_EQUAL(12 * 15, checked);
}

TEST(HandModels, AbilityRightIndexTipMultipliedOut) {
  auto k = tip_kinematics(hand_config(Hand::kAbilityRight));
  const double q1 = 0.8;
  const double q2 = 1.05851325 * q1 + 0.72349796;  // mimic
  const Eigen::Matrix4d t =
      origin(0, 0, 0, 0, 0, -1.57079) *
      origin(-0.0240476665, 0.00378124745, 0.03232964923, 3.14148426, -0.08848813, -3.14036612) *
      origin(0.00949, -0.01304, -0.06295, -1.15954265359, 1.284473, -1.05100165359) * about_z(q1) *
      origin(0.038472723, 0.003257695, 0, 0, 0, 0.084474) * about_z(q2) *
      origin(0.035, -0.018, 0, 0, 0, 0);
  HandConfig q = HandConfig::Zero(6);
  q[2] = q1;
  const Eigen::Vector3d p = tip_of(*k, q, 1);
  CHECK_TRUE((p - t.block<3, 1>(0, 3)).norm() < 1e-12);
}

TEST(HandModels, InspireRightThumbTipMultipliedOut) {
  auto k = tip_kinematics(hand_config(Hand::kInspireRight));
  const double yaw = 0.9, pitch = 0.4;
  const Eigen::Matrix4d t = origin(0, 0, 0, -1.57079, 0, 3.14159) *
                            origin(-0.01696, -0.0691, -0.02045, 1.5708, -1.5708, 0) *
                            about_z(yaw, -1.0) *
                            origin(-0.0088099, 0.010892, -0.00925, 1.5708, 0, 2.8587) *
                            about_z(pitch) * origin(0.04407, 0.034553, -0.0008, 0, 0, 0) *
                            about_z(1.334 * pitch) * origin(0.020248, 0.010156, -0.0012, 0, 0, 0) *
                            about_z(0.667 * pitch) * origin(0.0202, 0.014, -0.006, 0, 0, 0);
  HandConfig q = HandConfig::Zero(6);
  q[0] = yaw;
  q[1] = pitch;
  const Eigen::Vector3d p = tip_of(*k, q, 0);
  CHECK_TRUE((p - t.block<3, 1>(0, 3)).norm() < 1e-12);
}

TEST(HandModels, InspireLeftPinkyTipMultipliedOut) {
  auto k = tip_kinematics(hand_config(Hand::kInspireLeft));
  const double q5 = 1.1;
  const Eigen::Matrix4d t = origin(0, 0, 0, -1.5707963, 0, 3.14159) *
                            origin(0.00028533, -0.13571, -0.025488, 0.10472, 0, 0) *
                            about_z(q5, -1.0) * origin(-0.0024229, -0.032041, -0.001, 0, 0, 0) *
                            about_z(1.06399 * q5 - 0.04545, -1.0) *
                            origin(-0.0008, -0.037, -0.005, 0, 0, 0);
  HandConfig q = HandConfig::Zero(6);
  q[5] = q5;
  const Eigen::Vector3d p = tip_of(*k, q, 4);
  CHECK_TRUE((p - t.block<3, 1>(0, 3)).norm() < 1e-12);
}

TEST(HandModels, LeftAndRightAbilityAreMirrorImages) {
  auto left = tip_kinematics(hand_config(Hand::kAbilityLeft));
  auto right = tip_kinematics(hand_config(Hand::kAbilityRight));
  std::mt19937 rng(3);
  for (int n = 0; n < 20; ++n) {
    HandConfig q(6);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int j = 0; j < 6; ++j) {
      q[j] = left->lower()[j] + u(rng) * (left->upper()[j] - left->lower()[j]);
    }
    for (int f = 0; f < 5; ++f) {
      const Eigen::Vector3d l = tip_of(*left, q, f);
      const Eigen::Vector3d r = tip_of(*right, q, f);
      // The two files are parameterised independently (rounded angles): 0.2 mm.
      CHECK_TRUE((l - Eigen::Vector3d(r.x(), -r.y(), r.z())).norm() < 2e-4);
    }
  }
}

TEST(HandModels, MimicLimitsNarrowTheLeaderBoxes) {
  auto ability = tip_kinematics(hand_config(Hand::kAbilityRight));
  // q2 = 1.05851325 q1 + 0.72349796 <= 2.6586  =>  q1 <= 1.828216...
  const double q1_max = (2.6586 - 0.72349796) / 1.05851325;
  for (int j = 2; j < 6; ++j) {
    DOUBLES_EQUAL(q1_max, ability->upper()[j], 1e-12);
    DOUBLES_EQUAL(0.0, ability->lower()[j], 1e-12);
  }
  DOUBLES_EQUAL(-2.0943951, ability->lower()[0], 1e-12);
  DOUBLES_EQUAL(2.0943951, ability->upper()[1], 1e-12);

  auto inspire = tip_kinematics(hand_config(Hand::kInspireLeft));
  // Thumb: intermediate 1.334 p <= 0.8 and distal 0.667 p <= 0.4; fingers stay at 1.47.
  DOUBLES_EQUAL(std::min(0.8 / 1.334, 0.4 / 0.667), inspire->upper()[1], 1e-12);
  DOUBLES_EQUAL(1.308, inspire->upper()[0], 1e-12);
  for (int j = 2; j < 6; ++j) DOUBLES_EQUAL(1.47, inspire->upper()[j], 1e-12);

  auto unclamped = tip_kinematics(hand_config(Hand::kAbilityRight), false);
  DOUBLES_EQUAL(2.0943951, unclamped->upper()[2], 1e-12);
}

TEST(HandModels, ExpandGivesEveryJointInFileOrder) {
  auto k = tip_kinematics(hand_config(Hand::kInspireRight));
  CHECK_EQUAL(12, k->driven_count());
  STRCMP_EQUAL("thumb_proximal_yaw_joint", k->driven(0).name.c_str());
  STRCMP_EQUAL("thumb_distal_joint", k->driven(3).name.c_str());
  STRCMP_EQUAL("pinky_intermediate_joint", k->driven(11).name.c_str());
  HandConfig q(6);
  q << 0.5, 0.4, 0.3, 0.2, 0.1, 1.0;
  FullConfig all;
  k->expand(q, all);
  CHECK_EQUAL(12, all.size());
  DOUBLES_EQUAL(0.5, all[0], 1e-15);
  DOUBLES_EQUAL(0.4, all[1], 1e-15);
  DOUBLES_EQUAL(1.334 * 0.4, all[2], 1e-15);
  DOUBLES_EQUAL(0.667 * 0.4, all[3], 1e-15);
  DOUBLES_EQUAL(0.3, all[4], 1e-15);                      // index proximal
  DOUBLES_EQUAL(1.06399 * 0.3 - 0.04545, all[5], 1e-15);  // index intermediate
  DOUBLES_EQUAL(1.06399 * 1.0 - 0.04545, all[11], 1e-15);
  CHECK_TRUE(k->driven(5).mimic);
  CHECK_FALSE(k->driven(4).mimic);
}

TEST(HandModels, MimicJointAsTargetIsRefused) {
  RetargetConfig c = hand_config(Hand::kAbilityRight);
  c.target_joints[2] = "index_q2";
  VectorRetargeter r;
  const Status s = r.configure(c);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("index_q1") != std::string::npos);
}

TEST(HandModels, UnknownFrameIsRefused) {
  RetargetConfig c = hand_config(Hand::kInspireRight);
  c.vectors[1].robot_task = "index_tipp";
  VectorRetargeter r;
  const Status s = r.configure(c);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("index_tipp") != std::string::npos);
}
