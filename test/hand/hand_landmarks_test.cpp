// Landmark projection from the 224 model input back to the image through the ROI, and the
// world-landmark rotation, on hand-worked points.

#include <cmath>
#include <numbers>
#include <vector>

#include "pipeline/hand/hand_landmarks.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;

TEST_GROUP(HandLandmarks){};

TEST(HandLandmarks, ProjectionThroughAnUprightRoi) {
  std::vector<float> screen(63, 0);
  screen[0] = 112, screen[1] = 112, screen[2] = 0;      // centre
  screen[3] = 0, screen[4] = 0, screen[5] = 11.2f;      // top-left corner
  screen[6] = 224, screen[7] = 56, screen[8] = -22.4f;  // right edge, a quarter down
  const RotatedRect roi{600, 300, 448, 448, 0};
  HandPoints p{};
  project_landmarks(screen, roi, p);
  DOUBLES_EQUAL(600, p[0].x, 1e-3);
  DOUBLES_EQUAL(300, p[0].y, 1e-3);
  DOUBLES_EQUAL(376, p[1].x, 1e-3);
  DOUBLES_EQUAL(76, p[1].y, 1e-3);
  DOUBLES_EQUAL(22.4, p[1].z, 1e-3);  // z keeps the x scale: 11.2 / 224 * 448
  DOUBLES_EQUAL(824, p[2].x, 1e-3);
  DOUBLES_EQUAL(188, p[2].y, 1e-3);
  DOUBLES_EQUAL(-44.8, p[2].z, 1e-3);
}

TEST(HandLandmarks, ProjectionThroughARotatedRoi) {
  std::vector<float> screen(63, 112);
  screen[0] = 224, screen[1] = 112;  // right edge of the ROI's own frame
  screen[3] = 112, screen[4] = 0;    // its top edge ("up": the fingers)
  const RotatedRect roi{600, 300, 448, 448, std::numbers::pi_v<float> / 2};
  HandPoints p{};
  project_landmarks(screen, roi, p);
  // Quarter turn clockwise: the ROI's +x is the image's +y, its up is the image's +x.
  DOUBLES_EQUAL(600, p[0].x, 1e-3);
  DOUBLES_EQUAL(524, p[0].y, 1e-3);
  DOUBLES_EQUAL(824, p[1].x, 1e-3);
  DOUBLES_EQUAL(300, p[1].y, 1e-3);
  DOUBLES_EQUAL(600, p[2].x, 1e-3);  // the centre stays
  DOUBLES_EQUAL(300, p[2].y, 1e-3);
}

TEST(HandLandmarks, WorldLandmarksTurnAboutTheCameraAxis) {
  std::vector<float> world(63, 0);
  world[0] = 1, world[1] = 0, world[2] = 0.5f;
  world[3] = 0, world[4] = -2, world[5] = 0;
  HandPoints p{};
  rotate_world_landmarks(world, std::numbers::pi_v<float> / 2, p);
  DOUBLES_EQUAL(0, p[0].x, 1e-6);
  DOUBLES_EQUAL(1, p[0].y, 1e-6);
  DOUBLES_EQUAL(0.5, p[0].z, 1e-6);
  DOUBLES_EQUAL(2, p[1].x, 1e-6);
  DOUBLES_EQUAL(0, p[1].y, 1e-6);
  rotate_world_landmarks(world, 0, p);
  DOUBLES_EQUAL(1, p[0].x, 1e-6);
  DOUBLES_EQUAL(-2, p[1].y, 1e-6);
}

TEST(HandLandmarks, ShortOutputsLeaveThePointsAlone) {
  std::vector<float> few(10, 5);
  HandPoints p{};
  p[0].x = 7;
  project_landmarks(few, RotatedRect{0, 0, 1, 1, 0}, p);
  rotate_world_landmarks(few, 0, p);
  DOUBLES_EQUAL(7, p[0].x, 0);
}

TEST(HandLandmarks, HandednessLabels) {
  CHECK(label_from_handedness(0.9f) == HandLabel::kLeft);
  CHECK(label_from_handedness(0.1f) == HandLabel::kRight);
  CHECK(label_from_handedness(0.5f) == HandLabel::kRight);
}
