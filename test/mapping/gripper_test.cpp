// Gripper mapping on hand-worked distances: [0.05, 0.08] m -> [0, 1], clamped.

#include "pipeline/mapping/gripper.hpp"
#include "firmware_like/alloc_guard.hpp"
#include "test/mapping/mapping_test_util.hpp"

using namespace ace::mapping;
using namespace ace::mapping::test;

TEST_GROUP(Gripper){};

TEST(Gripper, LinearOverTheReferenceRangeAndClamped) {
  GripperMapper g;
  DOUBLES_EQUAL(0.0, g.update_distance(0.05), 1e-12);
  DOUBLES_EQUAL(1.0, g.update_distance(0.08), 1e-12);
  DOUBLES_EQUAL(0.5, g.update_distance(0.065), 1e-12);
  DOUBLES_EQUAL(0.0, g.update_distance(0.02), 0.0);
  DOUBLES_EQUAL(1.0, g.update_distance(0.10), 0.0);
}

TEST(Gripper, UsesThumbTipAndIndexTip) {
  HandKeypoints hand = zero_keypoints();
  for (auto& p : hand) p = Eigen::Vector3d(9, 9, 9);  // every other landmark far away
  hand[4] = Eigen::Vector3d(0.01, 0.02, 0.03);
  hand[8] = Eigen::Vector3d(0.01 + 0.036, 0.02 + 0.048, 0.03);  // 3-4-5 triangle: 0.06 m
  GripperMapper g;
  DOUBLES_EQUAL(1.0 / 3.0, g.update(hand), 1e-12);
}

TEST(Gripper, PlayHysteresisHoldsSmallChanges) {
  GripperConfig c;
  c.hysteresis = 0.01;  // +-5 mm of play
  GripperMapper g(c);
  DOUBLES_EQUAL(0.5, g.update_distance(0.065), 1e-12);
  DOUBLES_EQUAL(0.5, g.update_distance(0.069), 1e-12);           // within play: held at 0.065
  DOUBLES_EQUAL(0.017 / 0.03, g.update_distance(0.072), 1e-12);  // held = 0.072 - 0.005
  DOUBLES_EQUAL(0.017 / 0.03, g.update_distance(0.068), 1e-12);  // back inside the play
  DOUBLES_EQUAL(0.5, g.update_distance(0.060), 1e-12);           // held = 0.060 + 0.005
}

TEST(Gripper, NonFiniteDistanceKeepsTheLastValue) {
  GripperMapper g;
  g.update_distance(0.065);
  DOUBLES_EQUAL(0.5, g.update_distance(std::nan("")), 0.0);
}

TEST(Gripper, UpdateDoesNotAllocate) {
  GripperMapper g;
  HandKeypoints hand = zero_keypoints();
  const ace::alloc::Scope scope;
  for (int i = 0; i < 50; ++i) {
    hand[8].x() = 0.001 * i;
    g.update(hand);
  }
  CHECK_EQUAL(0u, scope.allocations());
}
