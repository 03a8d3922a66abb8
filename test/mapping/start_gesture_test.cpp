// Flat-hand start gesture on synthetic hands with hand-chosen finger angles.

#include "pipeline/mapping/start_gesture.hpp"
#include "test/mapping/mapping_test_util.hpp"

#include <cmath>
#include <numbers>

using namespace ace::mapping;
using namespace ace::mapping::test;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Wrist at the origin; finger f has its base on the x axis (rotated about z by 10 deg per
// finger) and its tip turned by angle_deg[f] out of that direction about y.
HandKeypoints hand_with_angles(const double (&angle_deg)[5]) {
  HandKeypoints h = zero_keypoints();
  const int tips[5] = {4, 8, 12, 16, 20};
  const int bases[5] = {1, 5, 9, 13, 17};
  for (int f = 0; f < 5; ++f) {
    const Eigen::Matrix3d spread = rot_z(10.0 * f * kDeg);
    h[bases[f]] = spread * Eigen::Vector3d(0.05, 0, 0);
    h[tips[f]] = spread * rot_y(angle_deg[f] * kDeg) * Eigen::Vector3d(0.15, 0, 0);
  }
  return h;
}

const double kFlat[5] = {5, 5, 5, 5, 5};

GestureArm arm(const HandKeypoints* hand, const Eigen::Vector3d& p = {0.1, 0.4, 0.2}) {
  GestureArm a;
  a.enabled = true;
  a.present = hand != nullptr;
  a.wrist = pose(p);
  a.hand = hand;
  return a;
}

GestureArm disabled() {
  return GestureArm{};
}

}  // namespace

TEST_GROUP(StartGesture){};

TEST(StartGesture, MeanFingerAngleOfHandChosenAngles) {
  const double angles[5] = {2, 4, 6, 8, 10};
  DOUBLES_EQUAL(6.0 * kDeg, mean_finger_angle(hand_with_angles(angles)), 1e-12);
}

TEST(StartGesture, CompletesAfterExactlyTheConfiguredFrames) {
  StartGesture g;  // 50 frames
  const HandKeypoints flat = hand_with_angles(kFlat);
  for (int i = 1; i < 50; ++i) {
    CHECK_FALSE(g.update(arm(&flat), arm(&flat)));
    DOUBLES_EQUAL(i / 50.0, g.progress(), 1e-12);
  }
  CHECK_TRUE(g.update(arm(&flat), arm(&flat)));
  CHECK_TRUE(g.complete());
}

TEST(StartGesture, FistOrPerfectlyStraightFingersAreNotFlat) {
  StartGestureConfig c;
  c.frames = 1;
  const double fist_angles[5] = {120, 120, 120, 120, 120};
  const double straight_angles[5] = {0, 0, 0, 0, 0};  // below flat_min 0.01 rad
  const double just_under[5] = {14.9, 14.9, 14.9, 14.9, 14.9};
  const HandKeypoints fist = hand_with_angles(fist_angles);
  const HandKeypoints straight = hand_with_angles(straight_angles);
  const HandKeypoints flat = hand_with_angles(just_under);
  StartGesture g(c);
  CHECK_FALSE(g.update(arm(&fist), disabled()));
  CHECK_FALSE(g.update(arm(&straight), disabled()));
  CHECK_TRUE(g.update(arm(&flat), disabled()));
}

TEST(StartGesture, BothEnabledHandsMustBeFlat) {
  StartGestureConfig c;
  c.frames = 3;
  StartGesture g(c);
  const double fist_angles[5] = {90, 90, 90, 90, 90};
  const HandKeypoints flat = hand_with_angles(kFlat);
  const HandKeypoints fist = hand_with_angles(fist_angles);
  for (int i = 0; i < 10; ++i) CHECK_FALSE(g.update(arm(&flat), arm(&fist)));
  DOUBLES_EQUAL(0.0, g.progress(), 0.0);
}

TEST(StartGesture, MovingWristResetsProgress) {
  StartGestureConfig c;
  c.frames = 3;
  StartGesture g(c);
  const HandKeypoints flat = hand_with_angles(kFlat);
  g.update(arm(&flat), disabled());
  g.update(arm(&flat, {0.1, 0.4, 0.2}), disabled());
  DOUBLES_EQUAL(2.0 / 3.0, g.progress(), 1e-12);
  g.update(arm(&flat, {0.1, 0.43, 0.2}), disabled());  // 3 cm step: not still
  DOUBLES_EQUAL(0.0, g.progress(), 0.0);
}

TEST(StartGesture, TurningWristResetsProgress) {
  StartGestureConfig c;
  c.frames = 3;
  StartGesture g(c);
  const HandKeypoints flat = hand_with_angles(kFlat);
  GestureArm a = arm(&flat);
  g.update(a, disabled());
  a.wrist.rotation = rot_x(4.0 * kDeg);  // under 5 deg: still
  g.update(a, disabled());
  DOUBLES_EQUAL(2.0 / 3.0, g.progress(), 1e-12);
  a.wrist.rotation = rot_x(10.0 * kDeg);  // 6 deg more
  g.update(a, disabled());
  DOUBLES_EQUAL(0.0, g.progress(), 0.0);
}

TEST(StartGesture, MissingHandFramesAreSkipped) {
  StartGestureConfig c;
  c.frames = 3;
  StartGesture g(c);
  const HandKeypoints flat = hand_with_angles(kFlat);
  g.update(arm(&flat), disabled());
  g.update(arm(nullptr), disabled());
  DOUBLES_EQUAL(1.0 / 3.0, g.progress(), 1e-12);
  g.update(arm(&flat), disabled());
  CHECK_TRUE(g.update(arm(&flat), disabled()));
}

TEST(StartGesture, NonFiniteKeypointsAreNotFlat) {
  StartGestureConfig c;
  c.frames = 1;
  StartGesture g(c);
  HandKeypoints bad = hand_with_angles(kFlat);
  bad[8].x() = std::nan("");
  CHECK_FALSE(g.update(arm(&bad), disabled()));
}
