// The analytic Jacobian against central finite differences of the forward kinematics.

#include "test/kinematics/kinematics_test_util.hpp"

#include <Eigen/Geometry>

using namespace ace::kinematics;
using namespace ace::kinematics::test;

namespace {

// Seven movable joints: mixed axes, a prismatic joint, a mimic joint, fixed links, rpy origins.
const char* const kMixedChain = R"(
format: ace-model/1
name: mixed
units: {length: m, angle: rad}
joints:
  - {name: a, type: revolute, parent: base, child: l1, origin: {xyz: [0.01, -0.02, 0.1], rpy: [0.1, 0.2, 0.3]},
     axis: [0, 0, 1], limits: {lower: -3, upper: 3, velocity: 1}}
  - {name: b, type: revolute, parent: l1, child: l2, origin: {xyz: [0, 0.05, 0.2], rpy: [pi/2, 0, 0]},
     axis: [1, 0, 0], limits: {lower: -3, upper: 3, velocity: 1}}
  - {name: c, type: prismatic, parent: l2, child: l3, origin: {xyz: [0.1, 0, 0]},
     axis: [0.3, -0.4, 0.5], limits: {lower: -0.1, upper: 0.1, velocity: 1}}
  - {name: bend, type: fixed, parent: l3, child: l4, origin: {xyz: [0, 0.07, 0], rpy: [0, -pi/3, 0.4]}}
  - {name: d, type: revolute, parent: l4, child: l5, origin: {xyz: [0.15, 0, -0.03]},
     axis: [0, -1, 0], limits: {lower: -3, upper: 3, velocity: 1}}
  - {name: e, type: revolute, parent: l5, child: l6, origin: {xyz: [0, 0, 0.12], rpy: [0.5, -0.2, 1.1]},
     axis: [1, 1, 1], limits: {lower: -3, upper: 3, velocity: 1}, mimic: {joint: a, multiplier: -0.7, offset: 0.2}}
  - {name: f, type: revolute, parent: l6, child: l7, origin: {xyz: [0.02, 0.08, 0]},
     axis: [0, 0, -1], limits: {lower: -3, upper: 3, velocity: 1}}
  - {name: g, type: revolute, parent: l7, child: l8, origin: {xyz: [0, 0, 0.05], rpy: [0, pi/2, 0]},
     axis: [0, 1, 0], limits: {lower: -3, upper: 3, velocity: 1}}
tips:
  - {name: tool, link: l8, offset: {xyz: [0.03, -0.01, 0.09], rpy: [0.3, 0.2, -0.1]}}
)";

}  // namespace

TEST_GROUP(Jacobian){};

TEST(Jacobian, MatchesFiniteDifferences) {
  const TestModel model = model_from_yaml(kMixedChain);
  CHECK_EQUAL(6, model.dof());
  CHECK_EQUAL(7, model.joint_count());
  TestModel::Config q(6);
  q << 0.3, -0.8, 0.04, 1.2, -0.5, 0.9;
  TestData data;
  TestModel::Jacobian analytic;
  CHECK_TRUE(jacobian(model, data, q, analytic));
  CHECK_EQUAL(6, analytic.rows());
  CHECK_EQUAL(6, analytic.cols());

  const double h = 1e-6;
  for (int v = 0; v < model.dof(); ++v) {
    TestModel::Config plus = q, minus = q;
    plus[v] += h;
    minus[v] -= h;
    TestData dp, dm;
    CHECK_TRUE(forward_kinematics(model, dp, plus));
    CHECK_TRUE(forward_kinematics(model, dm, minus));
    const Eigen::Vector3d linear = (dp.tip_position - dm.tip_position) / (2 * h);
    // R(q+h) R(q-h)^T = exp([w] 2h): the rotation vector over 2h is the angular velocity.
    const Eigen::AngleAxisd turn(dp.tip_rotation * dm.tip_rotation.transpose());
    const Eigen::Vector3d angular = turn.axis() * turn.angle() / (2 * h);
    for (int r = 0; r < 3; ++r) {
      DOUBLES_EQUAL(linear[r], analytic(r, v), 1e-8);
      DOUBLES_EQUAL(angular[r], analytic(3 + r, v), 1e-8);
    }
  }
}

TEST(Jacobian, AtAnotherConfiguration) {
  const TestModel model = model_from_yaml(kMixedChain);
  TestModel::Config q(6);
  q << -1.7, 0.2, -0.09, -2.5, 2.1, -0.3;
  TestData data;
  TestModel::Jacobian analytic;
  CHECK_TRUE(jacobian(model, data, q, analytic));
  const double h = 1e-6;
  for (int v = 0; v < model.dof(); ++v) {
    TestModel::Config plus = q, minus = q;
    plus[v] += h;
    minus[v] -= h;
    TestData dp, dm;
    CHECK_TRUE(forward_kinematics(model, dp, plus));
    CHECK_TRUE(forward_kinematics(model, dm, minus));
    const Eigen::Vector3d linear = (dp.tip_position - dm.tip_position) / (2 * h);
    const Eigen::AngleAxisd turn(dp.tip_rotation * dm.tip_rotation.transpose());
    const Eigen::Vector3d angular = turn.axis() * turn.angle() / (2 * h);
    CHECK((linear - analytic.col(v).head<3>()).norm() < 1e-8);
    CHECK((angular - analytic.col(v).tail<3>()).norm() < 1e-8);
  }
}

namespace {

Eigen::Matrix4d rot_axis(const Eigen::Vector3d& axis, double angle) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.topLeftCorner<3, 3>() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return t;
}

Eigen::Matrix4d slide(const Eigen::Vector3d& axis, double d) {
  const Eigen::Vector3d s = axis.normalized() * d;
  return trans(s.x(), s.y(), s.z());
}

}  // namespace

TEST(Jacobian, MixedChainPoseMatchesExplicitComposition) {
  const TestModel model = model_from_yaml(kMixedChain);
  const double pi = 3.14159265358979323846;
  TestModel::Config q(6);
  q << 0.3, -0.8, 0.04, 1.2, -0.5, 0.9;
  // Variables in chain order: a, b, c, d, f, g (e mimics a).
  const Eigen::Matrix4d expected =
      urdf_origin(0.01, -0.02, 0.1, 0.1, 0.2, 0.3) * rot_z(q[0]) *
      urdf_origin(0, 0.05, 0.2, pi / 2, 0, 0) * rot_x(q[1]) * trans(0.1, 0, 0) *
      slide({0.3, -0.4, 0.5}, q[2]) * urdf_origin(0, 0.07, 0, 0, -pi / 3, 0.4) *
      trans(0.15, 0, -0.03) * rot_y(-q[3]) * urdf_origin(0, 0, 0.12, 0.5, -0.2, 1.1) *
      rot_axis({1, 1, 1}, -0.7 * q[0] + 0.2) * trans(0.02, 0.08, 0) * rot_z(-q[4]) *
      urdf_origin(0, 0, 0.05, 0, pi / 2, 0) * rot_y(q[5]) *
      urdf_origin(0.03, -0.01, 0.09, 0.3, 0.2, -0.1);
  TestData data;
  CHECK_TRUE(forward_kinematics(model, data, q));
  check_pose(expected, data, 1e-14);
}
