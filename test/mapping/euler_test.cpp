// Static-XYZ Euler angles against hand-written rotations.

#include "pipeline/mapping/euler.hpp"
#include "test/mapping/mapping_test_util.hpp"

#include <numbers>

using namespace ace::mapping;
using namespace ace::mapping::test;

TEST_GROUP(Euler){};

TEST(Euler, QuarterTurnsAboutEachAxis) {
  const double h = std::numbers::pi / 2;
  check_vec({h, 0, 0}, euler_sxyz(rows({1, 0, 0, 0, 0, -1, 0, 1, 0})));
  check_vec({0, h, 0}, euler_sxyz(rows({0, 0, 1, 0, 1, 0, -1, 0, 0})));
  check_vec({0, 0, h}, euler_sxyz(rows({0, -1, 0, 1, 0, 0, 0, 0, 1})));
}

TEST(Euler, ComposedOrderIsZThenYThenX) {
  const Eigen::Matrix3d r = rot_z(0.3) * rot_y(-0.2) * rot_x(0.1);
  check_vec({0.1, -0.2, 0.3}, euler_sxyz(r));
  check_mat(r, rotation_sxyz({0.1, -0.2, 0.3}));
}

TEST(Euler, GimbalLockPutsTheTurnIntoRoll) {
  // At pitch 90 deg only roll - yaw is determined; the convention sets yaw to 0, so
  // Ry(90) * Rx(0.4) reads back as roll 0.4.
  const Eigen::Matrix3d r = rot_y(std::numbers::pi / 2) * rot_x(0.4);
  const Eigen::Vector3d e = euler_sxyz(r);
  DOUBLES_EQUAL(0.4, e.x(), 1e-12);
  DOUBLES_EQUAL(std::numbers::pi / 2, e.y(), 1e-7);
  DOUBLES_EQUAL(0.0, e.z(), 1e-12);
  check_mat(r, rotation_sxyz(e), 1e-7);
}
