// Forward kinematics of small chains against hand-derived poses.

#include "firmware_like/alloc_guard.hpp"
#include "test/kinematics/kinematics_test_util.hpp"

#include <cmath>
#include <limits>
#include <numbers>

using namespace ace::kinematics;
using namespace ace::kinematics::test;

namespace {

const char* const kPlanar2R = R"(
format: ace-model/1
name: planar
units: {length: m, angle: rad}
joints:
  - {name: j1, type: revolute, parent: base, child: l1, axis: [0, 0, 1],
     limits: {lower: -pi, upper: pi, velocity: 2}}
  - {name: j2, type: revolute, parent: l1, child: l2, origin: {xyz: [0.3, 0, 0]},
     axis: [0, 0, 1], limits: {lower: -pi/2, upper: pi/2, velocity: 3}}
  - {name: tool, type: fixed, parent: l2, child: tool, origin: {xyz: [0.2, 0, 0]}}
tips:
  - {name: tool, link: tool}
)";

}  // namespace

TEST_GROUP(ChainFk){};

TEST(ChainFk, PlanarTwoLinkMatchesHandDerivation) {
  const TestModel model = model_from_yaml(kPlanar2R);
  CHECK_EQUAL(2, model.dof());
  CHECK_EQUAL(2, model.joint_count());
  TestData data;
  const double q1 = 0.4, q2 = -0.9;
  CHECK_TRUE(forward_kinematics(model, data, Eigen::Vector2d(q1, q2)));
  DOUBLES_EQUAL(0.3 * std::cos(q1) + 0.2 * std::cos(q1 + q2), data.tip_position.x(), 1e-15);
  DOUBLES_EQUAL(0.3 * std::sin(q1) + 0.2 * std::sin(q1 + q2), data.tip_position.y(), 1e-15);
  DOUBLES_EQUAL(0.0, data.tip_position.z(), 1e-15);
  DOUBLES_EQUAL(std::cos(q1 + q2), data.tip_rotation(0, 0), 1e-15);
  DOUBLES_EQUAL(std::sin(q1 + q2), data.tip_rotation(1, 0), 1e-15);
  DOUBLES_EQUAL(1.0, data.tip_rotation(2, 2), 1e-15);
}

TEST(ChainFk, LimitsAndNamesComeFromTheFile) {
  const TestModel model = model_from_yaml(kPlanar2R);
  STRCMP_EQUAL("j1", model.variable_name(0).c_str());
  STRCMP_EQUAL("j2", model.variable_name(1).c_str());
  DOUBLES_EQUAL(-std::numbers::pi, model.lower()[0], 0);
  DOUBLES_EQUAL(std::numbers::pi / 2, model.upper()[1], 0);
  DOUBLES_EQUAL(3.0, model.velocity_limit()[1], 0);
  STRCMP_EQUAL("base", model.base_link().c_str());
  STRCMP_EQUAL("tool", model.tip_name().c_str());
}

TEST(ChainFk, FixedJointsFoldIntoNeighbours) {
  // base -fixed(z 0.1, yaw 90 deg)- a -rev z- b -fixed(x 0.5)- c -prismatic x- d
  const TestModel model = model_from_yaml(R"(
format: ace-model/1
name: folded
units: {length: m, angle: rad}
joints:
  - {name: mount, type: fixed, parent: base, child: a, origin: {xyz: [0, 0, 0.1], rpy: [0, 0, pi/2]}}
  - {name: turn, type: revolute, parent: a, child: b, axis: [0, 0, 1],
     limits: {lower: -3, upper: 3, velocity: 1}}
  - {name: arm, type: fixed, parent: b, child: c, origin: {xyz: [0.5, 0, 0]}}
  - {name: slide, type: prismatic, parent: c, child: d, axis: [1, 0, 0],
     limits: {lower: 0, upper: 0.2, velocity: 0.1}}
tips:
  - {name: d, link: d}
)");
  CHECK_EQUAL(2, model.joint_count());
  TestData data;
  const double q1 = 0.7, q2 = 0.15;
  CHECK_TRUE(forward_kinematics(model, data, Eigen::Vector2d(q1, q2)));
  // yaw = pi/2 + q1; position = (0, 0, 0.1) + Rz(yaw) (0.5 + q2, 0, 0)
  DOUBLES_EQUAL(-(0.5 + q2) * std::sin(q1), data.tip_position.x(), 1e-15);
  DOUBLES_EQUAL((0.5 + q2) * std::cos(q1), data.tip_position.y(), 1e-15);
  DOUBLES_EQUAL(0.1, data.tip_position.z(), 1e-15);
  DOUBLES_EQUAL(-std::sin(q1), data.tip_rotation(0, 0), 1e-15);
  DOUBLES_EQUAL(std::cos(q1), data.tip_rotation(1, 0), 1e-15);
}

TEST(ChainFk, NonZAxesRotateAboutTheGivenAxis) {
  const char* const text = R"(
format: ace-model/1
name: axes
units: {length: m, angle: rad}
joints:
  - {name: jx, type: revolute, parent: base, child: a, axis: [1, 0, 0],
     limits: {lower: -3, upper: 3, velocity: 1}}
  - {name: hop, type: fixed, parent: a, child: b, origin: {xyz: [0, 1, 0]}}
  - {name: jy, type: revolute, parent: base, child: c, axis: [0, -1, 0],
     limits: {lower: -3, upper: 3, velocity: 1}}
  - {name: hop2, type: fixed, parent: c, child: d, origin: {xyz: [1, 0, 0]}}
  - {name: jd, type: revolute, parent: base, child: e, axis: [2, 2, 0],
     limits: {lower: -3, upper: 3, velocity: 1}}
  - {name: hop3, type: fixed, parent: e, child: f, origin: {xyz: [0, 0, 1]}}
tips:
  - {name: on_x, link: b}
  - {name: on_minus_y, link: d}
  - {name: on_diagonal, link: f}
)";
  const double t = 0.8;
  const Eigen::Matrix<double, 1, 1> q(t);
  TestData data;

  BuildOptions x_tip;
  x_tip.tip = "on_x";
  CHECK_TRUE(forward_kinematics(model_from_yaml(text, x_tip), data, q));
  DOUBLES_EQUAL(0.0, data.tip_position.x(), 1e-15);
  DOUBLES_EQUAL(std::cos(t), data.tip_position.y(), 1e-15);
  DOUBLES_EQUAL(std::sin(t), data.tip_position.z(), 1e-15);

  BuildOptions y_tip;
  y_tip.tip = "on_minus_y";
  CHECK_TRUE(forward_kinematics(model_from_yaml(text, y_tip), data, q));
  DOUBLES_EQUAL(std::cos(t), data.tip_position.x(), 1e-15);
  DOUBLES_EQUAL(0.0, data.tip_position.y(), 1e-15);
  DOUBLES_EQUAL(std::sin(t), data.tip_position.z(), 1e-15);

  // Rodrigues for k = (1, 1, 0)/sqrt(2), v = (0, 0, 1): v cos t + (k x v) sin t.
  BuildOptions d_tip;
  d_tip.tip = "on_diagonal";
  CHECK_TRUE(forward_kinematics(model_from_yaml(text, d_tip), data, q));
  DOUBLES_EQUAL(std::sin(t) / std::sqrt(2.0), data.tip_position.x(), 1e-15);
  DOUBLES_EQUAL(-std::sin(t) / std::sqrt(2.0), data.tip_position.y(), 1e-15);
  DOUBLES_EQUAL(std::cos(t), data.tip_position.z(), 1e-15);
}

TEST(ChainFk, MimicJointOnTheChainFollowsItsLeader) {
  const TestModel model = model_from_yaml(R"(
format: ace-model/1
name: finger
units: {length: m, angle: rad}
joints:
  - {name: prox, type: revolute, parent: palm, child: p1, axis: [0, 0, 1],
     limits: {lower: 0, upper: 1.5, velocity: 5}}
  - {name: dist, type: revolute, parent: p1, child: p2, origin: {xyz: [0.04, 0, 0]},
     axis: [0, 0, 1], limits: {lower: 0, upper: 3, velocity: 5},
     mimic: {joint: prox, multiplier: 2, offset: 0.1}}
  - {name: nail, type: fixed, parent: p2, child: tip, origin: {xyz: [0.03, 0, 0]}}
tips:
  - {name: tip, link: tip}
)");
  CHECK_EQUAL(1, model.dof());
  CHECK_EQUAL(2, model.joint_count());
  DOUBLES_EQUAL(1.5, model.upper()[0], 0);
  TestData data;
  const double q = 0.3;
  CHECK_TRUE(forward_kinematics(model, data, Eigen::Matrix<double, 1, 1>(q)));
  const double a2 = q + (2 * q + 0.1);
  DOUBLES_EQUAL(0.04 * std::cos(q) + 0.03 * std::cos(a2), data.tip_position.x(), 1e-15);
  DOUBLES_EQUAL(0.04 * std::sin(q) + 0.03 * std::sin(a2), data.tip_position.y(), 1e-15);

  TestModel::Jacobian j;
  CHECK_TRUE(jacobian(model, data, Eigen::Matrix<double, 1, 1>(q), j));
  CHECK_EQUAL(1, j.cols());
  // d/dq of the position above.
  DOUBLES_EQUAL(-0.04 * std::sin(q) - 3 * 0.03 * std::sin(a2), j(0, 0), 1e-15);
  DOUBLES_EQUAL(0.04 * std::cos(q) + 3 * 0.03 * std::cos(a2), j(1, 0), 1e-15);
  DOUBLES_EQUAL(3.0, j(5, 0), 1e-15);
}

TEST(ChainFk, MimicLeaderOnAnotherBranchBecomesTheVariable) {
  // A parallel gripper: finger_2 mirrors finger_1, which lies on the other branch.
  const char* const text = R"(
format: ace-model/1
name: gripper
units: {length: m, angle: rad}
joints:
  - {name: finger_1, type: prismatic, parent: hand, child: f1, axis: [0, 1, 0],
     limits: {lower: 0, upper: 0.04, velocity: 0.2}}
  - {name: finger_2, type: prismatic, parent: hand, child: f2, axis: [0, -1, 0],
     limits: {lower: 0, upper: 0.04, velocity: 0.2}, mimic: {joint: finger_1}}
tips:
  - {name: left_pad, link: f1, offset: {xyz: [0, 0, 0.05]}}
  - {name: right_pad, link: f2, offset: {xyz: [0, 0, 0.05]}}
)";
  BuildOptions options;
  options.tip = "right_pad";
  const TestModel model = model_from_yaml(text, options);
  CHECK_EQUAL(1, model.dof());
  STRCMP_EQUAL("finger_1", model.variable_name(0).c_str());
  DOUBLES_EQUAL(0.04, model.upper()[0], 0);
  TestData data;
  CHECK_TRUE(forward_kinematics(model, data, Eigen::Matrix<double, 1, 1>(0.03)));
  DOUBLES_EQUAL(0.0, data.tip_position.x(), 1e-15);
  DOUBLES_EQUAL(-0.03, data.tip_position.y(), 1e-15);
  DOUBLES_EQUAL(0.05, data.tip_position.z(), 1e-15);
  TestModel::Jacobian j;
  CHECK_TRUE(jacobian(model, data, Eigen::Matrix<double, 1, 1>(0.03), j));
  DOUBLES_EQUAL(-1.0, j(1, 0), 0);
  DOUBLES_EQUAL(0.0, j.col(0).tail<3>().norm(), 0);
}

TEST(ChainFk, BaseAndExtraTipOffsetSelectTheSubChain) {
  BuildOptions options;
  options.base = "l1";  // only j2 remains
  options.tip_offset.translation() = Eigen::Vector3d(0, 0, 0.05);
  const TestModel model = model_from_yaml(kPlanar2R, options);
  CHECK_EQUAL(1, model.dof());
  STRCMP_EQUAL("j2", model.variable_name(0).c_str());
  TestData data;
  const double q2 = 0.5;
  CHECK_TRUE(forward_kinematics(model, data, Eigen::Matrix<double, 1, 1>(q2)));
  DOUBLES_EQUAL(0.3 + 0.2 * std::cos(q2), data.tip_position.x(), 1e-15);
  DOUBLES_EQUAL(0.2 * std::sin(q2), data.tip_position.y(), 1e-15);
  DOUBLES_EQUAL(0.05, data.tip_position.z(), 1e-15);
}

TEST(ChainFk, BaseOffThePathIsRefused) {
  ModelSpec spec;
  CHECK_TRUE(parse_model_yaml(kPlanar2R, "inline.yaml", spec).is_ok());
  BuildOptions options;
  options.base = "elsewhere";
  TestModel model;
  const ace::Status s = model.build(spec, options);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("base link 'elsewhere'") != std::string::npos);
}

TEST(ChainFk, UnknownTipIsRefused) {
  ModelSpec spec;
  CHECK_TRUE(parse_model_yaml(kPlanar2R, "inline.yaml", spec).is_ok());
  BuildOptions options;
  options.tip = "nope";
  TestModel model;
  CHECK_FALSE(model.build(spec, options).is_ok());
}

TEST(ChainFk, ChainLongerThanTheModelCapacityIsRefused) {
  ModelSpec spec;
  CHECK_TRUE(parse_model_yaml(kPlanar2R, "inline.yaml", spec).is_ok());
  Model<1> small;
  const ace::Status s = small.build(spec);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("at most 1") != std::string::npos);
}

TEST(ChainFk, ContinuousJointHasNoPositionLimits) {
  const TestModel model = model_from_yaml(R"(
format: ace-model/1
name: wheel
units: {length: m, angle: rad}
joints:
  - {name: spin, type: continuous, parent: base, child: wheel, axis: [0, 0, 1],
     limits: {velocity: 10}}
tips:
  - {name: wheel, link: wheel}
)");
  CHECK_TRUE(std::isinf(model.lower()[0]) && model.lower()[0] < 0);
  CHECK_TRUE(std::isinf(model.upper()[0]) && model.upper()[0] > 0);
}

TEST(ChainFk, MillimetresAndDegreesGiveTheSamePose) {
  const TestModel model = model_from_yaml(R"(
format: ace-model/1
name: planar_mm
units: {length: mm, angle: deg}
joints:
  - {name: j1, type: revolute, parent: base, child: l1, axis: [0, 0, 1],
     limits: {lower: -180, upper: 180, velocity: 114.59}}
  - {name: j2, type: revolute, parent: l1, child: l2, origin: {xyz: [300, 0, 0]},
     axis: [0, 0, 1], limits: {lower: -90, upper: 90, velocity: 171.89}}
  - {name: tool, type: fixed, parent: l2, child: tool, origin: {xyz: [200, 0, 0], rpy: [0, 0, 90]}}
tips:
  - {name: tool, link: tool}
)");
  DOUBLES_EQUAL(std::numbers::pi / 2, model.upper()[1], 1e-15);
  DOUBLES_EQUAL(2.0, model.velocity_limit()[0], 1e-4);
  TestData data;
  const double q1 = 0.4, q2 = -0.9;  // q is always in rad
  CHECK_TRUE(forward_kinematics(model, data, Eigen::Vector2d(q1, q2)));
  DOUBLES_EQUAL(0.3 * std::cos(q1) + 0.2 * std::cos(q1 + q2), data.tip_position.x(), 1e-15);
  DOUBLES_EQUAL(-std::sin(q1 + q2), data.tip_rotation(0, 0), 1e-15);  // extra 90 deg yaw
}

TEST(ChainFk, LengthParametersCanBeOverridden) {
  const char* const text = R"(
format: ace-model/1
name: adjustable
units: {length: m, angle: rad}
lengths: {upper: 0.3, lower: 0.25}
joints:
  - {name: j1, type: revolute, parent: base, child: l1, axis: [0, 0, 1],
     limits: {lower: -pi, upper: pi, velocity: 2}}
  - {name: j2, type: revolute, parent: l1, child: l2, origin: {xyz: [upper, 0, 0]},
     axis: [0, 0, 1], limits: {lower: -pi, upper: pi, velocity: 2}}
  - {name: tool, type: fixed, parent: l2, child: tool, origin: {xyz: [0, -lower, 0]}}
tips:
  - {name: tool, link: tool}
)";
  TestData data;
  CHECK_TRUE(forward_kinematics(model_from_yaml(text), data, Eigen::Vector2d::Zero()));
  DOUBLES_EQUAL(0.3, data.tip_position.x(), 0);
  DOUBLES_EQUAL(-0.25, data.tip_position.y(), 0);

  BuildOptions options;
  options.lengths = {{"upper", 0.35}, {"lower", 0.2}};
  CHECK_TRUE(forward_kinematics(model_from_yaml(text, options), data, Eigen::Vector2d::Zero()));
  DOUBLES_EQUAL(0.35, data.tip_position.x(), 0);
  DOUBLES_EQUAL(-0.2, data.tip_position.y(), 0);

  ModelSpec spec;
  CHECK_TRUE(parse_model_yaml(text, "inline.yaml", spec).is_ok());
  TestModel model;
  options.lengths = {{"elbow", 0.3}};
  const ace::Status unknown = model.build(spec, options);
  CHECK_FALSE(unknown.is_ok());
  CHECK_TRUE(unknown.message().find("unknown length parameter 'elbow'") != std::string::npos);
  options.lengths = {{"upper", -0.1}};
  CHECK_FALSE(model.build(spec, options).is_ok());
  options.lengths = {{"upper", std::numeric_limits<double>::quiet_NaN()}};
  CHECK_FALSE(model.build(spec, options).is_ok());
}

TEST(ChainFk, BadConfigurationIsRejectedWithoutTouchingData) {
  const TestModel model = model_from_yaml(kPlanar2R);
  TestData data;
  CHECK_TRUE(forward_kinematics(model, data, Eigen::Vector2d(0.1, 0.2)));
  const Eigen::Vector3d before = data.tip_position;
  CHECK_FALSE(forward_kinematics(model, data, Eigen::Vector3d(0.1, 0.2, 0.3)));
  CHECK_FALSE(forward_kinematics(model, data,
                                 Eigen::Vector2d(0.1, std::numeric_limits<double>::infinity())));
  CHECK_FALSE(forward_kinematics(model, data,
                                 Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0)));
  TestModel::Jacobian j;
  CHECK_FALSE(jacobian(model, data, Eigen::Vector3d(0.1, 0.2, 0.3), j));
  CHECK_TRUE(before == data.tip_position);
}

TEST(ChainFk, HotPathAllocatesNothing) {
  const TestModel model = model_from_yaml(kPlanar2R);
  TestData data;
  TestModel::Jacobian j;
  TestModel::Config q(2);
  q << 0.1, 0.2;
  ace::alloc::Scope scope;
  for (int i = 0; i < 100; ++i) {
    q[0] += 0.01;
    CHECK_TRUE(forward_kinematics(model, data, q));
    CHECK_TRUE(jacobian(model, data, q, j));
  }
  CHECK_EQUAL(0u, scope.allocations());
  CHECK_TRUE(ace::alloc::guard_active());
}
