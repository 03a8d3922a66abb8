// Algorithms 1-3 of the ACE paper on hand-worked numbers.

#include "pipeline/mapping/workspace_calibration.hpp"
#include "firmware_like/alloc_guard.hpp"
#include "test/mapping/mapping_test_util.hpp"

#include <numbers>
#include <string>

using namespace ace::mapping;
using namespace ace::mapping::test;

namespace {
void add_three(WorkspaceCalibrator& c) {
  // Extremes: min (0.1, 0.2, 0.3), max (0.5, 0.6, 0.9).
  c.add(pose({0.1, 0.2, 0.3}));
  c.add(pose({0.5, 0.4, 0.9}));
  c.add(pose({0.3, 0.6, 0.5}));
}
}  // namespace

TEST_GROUP(WorkspaceCalibration){};

TEST(WorkspaceCalibration, AlgorithmOneCentreRadiusScaleOffset) {
  WorkspaceCalibrator c;
  add_three(c);
  WorkspaceMapping m;
  CHECK_TRUE(c.compute_workspace({0.25, 0.35, 0.5}, 0.5, m).is_ok());
  // centre (0.3, 0.4, 0.6); half-extents (0.2, 0.2, 0.3) -> radius 0.2; scale 0.5 / 0.2.
  check_vec({0.3, 0.4, 0.6}, m.human_center);
  DOUBLES_EQUAL(0.2, m.human_radius, 1e-12);
  DOUBLES_EQUAL(2.5, m.control_scale, 1e-12);
  // offset = robot_center - 2.5 * human_center.
  check_vec({-0.5, -0.65, -1.0}, m.offset, 1e-12);
  check_vec({0.25, 0.35, 0.5}, m.map(m.human_center), 1e-12);
  // One human radius along x lands one robot radius from the robot centre.
  check_vec({0.75, 0.35, 0.5}, m.map({0.5, 0.4, 0.6}), 1e-12);
}

TEST(WorkspaceCalibration, AlgorithmTwoUsesTheTaskScaleAndCentre) {
  WorkspaceCalibrator c;
  add_three(c);
  WorkspaceMapping m;
  CHECK_TRUE(c.compute_task({0.3, 0.3, 0.3}, 0.5, m).is_ok());
  DOUBLES_EQUAL(0.5, m.control_scale, 0.0);
  check_vec({0.15, 0.1, 0.0}, m.offset, 1e-12);
  check_vec({0.3, 0.3, 0.3}, m.map(m.human_center), 1e-12);
}

TEST(WorkspaceCalibration, AlgorithmThreeMapsTheRangeOntoTheTaskRange) {
  WorkspaceCalibrator c;
  c.add(pose({0, 0, 0}));  // reference rotation: identity
  c.add(pose({0.1, 0, 0}, rot_x(0.4)));
  c.add(pose({0, 0.1, 0}, rot_x(-0.2)));
  c.add(pose({0, 0, 0.1}, rot_y(0.3)));
  c.add(pose({0, 0, 0}, rot_y(-0.1)));
  c.add(pose({0, 0, 0}, rot_z(0.6)));
  // roll [-0.2, 0.4], pitch [-0.1, 0.3], yaw [0, 0.6].
  check_vec({-0.2, -0.1, 0.0}, c.rotation_min(), 1e-12);
  check_vec({0.4, 0.3, 0.6}, c.rotation_max(), 1e-12);
  RotationMapping r;
  const double q = std::numbers::pi / 2;
  CHECK_TRUE(c.compute_rotation({q, q, q}, r).is_ok());
  check_vec({2.6179938779914944, 3.9269908169872414, 2.6179938779914944}, r.scale, 1e-12);
  check_vec({-0.26179938779914946, -0.39269908169872414, -0.7853981633974483}, r.offset, 1e-12);
  // The operator's extremes land on +-45 deg.
  check_vec({q / 2, q / 2, q / 2}, r.map(c.rotation_max()), 1e-12);
  check_vec({-q / 2, -q / 2, -q / 2}, r.map(c.rotation_min()), 1e-12);
}

TEST(WorkspaceCalibration, TooFewSamplesOrNoMotionAreErrors) {
  WorkspaceCalibrator c;
  WorkspaceMapping m;
  c.add(pose({0.1, 0.2, 0.3}));
  CHECK_FALSE(c.compute_workspace({0, 0, 0}, 0.5, m).is_ok());
  c.add(pose({0.2, 0.3, 0.3}));  // no motion in z
  const ace::Status s = c.compute_workspace({0, 0, 0}, 0.5, m);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("every axis") != std::string::npos);
  CHECK_FALSE(c.compute_workspace({0, 0, 0}, -1.0, m).is_ok());
  RotationMapping r;
  CHECK_FALSE(c.compute_rotation({1, 1, 1}, r).is_ok());  // never turned
}

TEST(WorkspaceCalibration, NonFiniteSamplesAreIgnored) {
  WorkspaceCalibrator c;
  add_three(c);
  c.add(pose({std::nan(""), 0, 0}));
  CHECK_EQUAL(3u, c.samples());
  check_vec({0.5, 0.6, 0.9}, c.position_max());
}

TEST(WorkspaceCalibration, AddDoesNotAllocate) {
  WorkspaceCalibrator c;
  const ace::alloc::Scope scope;
  for (int i = 0; i < 200; ++i) c.add(pose({0.001 * i, -0.001 * i, 0.3}, rot_z(0.01 * i)));
  CHECK_EQUAL(0u, scope.allocations());
}
