// Hand ROI maths on hand-worked numbers. Conventions (rotated_rect.hpp): pixels, y down,
// rotation positive clockwise; a rectangle rotated by r has its "up" axis along
// (sin r, -cos r) in the image.

#include <array>
#include <cmath>
#include <numbers>

#include "pipeline/hand/hand_roi.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;

namespace {

constexpr double kPi = std::numbers::pi;

// An upright right hand (fingers up) in pixels. Only the wrist, thumb 1-3 and the MCP/PIP of
// each finger (0,1,2,3,5,6,9,10,13,14,17,18) shape the ROI; the rest sit far away on purpose.
std::array<float, 42> upright_hand() {
  std::array<float, 42> p{};
  for (int i = 0; i < 21; ++i) {
    p[2 * i] = 900;
    p[2 * i + 1] = 700;
  }
  auto put = [&](int i, float x, float y) {
    p[2 * i] = x;
    p[2 * i + 1] = y;
  };
  put(0, 100, 200);
  put(1, 120, 190);
  put(2, 130, 170);
  put(3, 135, 150);
  put(5, 80, 120);
  put(6, 80, 90);
  put(9, 100, 120);
  put(10, 100, 85);
  put(13, 120, 120);
  put(14, 120, 90);
  put(17, 135, 125);
  put(18, 140, 100);
  return p;
}

// Rotates every point by r about (ox, oy) the way a rectangle's own axes rotate.
std::array<float, 42> rotated(const std::array<float, 42>& p, double r, double ox, double oy) {
  std::array<float, 42> q{};
  for (int i = 0; i < 21; ++i) {
    const double dx = p[2 * i] - ox, dy = p[2 * i + 1] - oy;
    q[2 * i] = static_cast<float>(ox + std::cos(r) * dx - std::sin(r) * dy);
    q[2 * i + 1] = static_cast<float>(oy + std::sin(r) * dx + std::cos(r) * dy);
  }
  return q;
}

}  // namespace

TEST_GROUP(HandRoi){};

TEST(HandRoi, RotationTurnsTheWristToKnuckleDirectionUpright) {
  DOUBLES_EQUAL(0.0, rotation_to_vertical(0, 0, 0, -10), 1e-6);       // already up
  DOUBLES_EQUAL(kPi / 2, rotation_to_vertical(0, 0, 10, 0), 1e-6);    // pointing right
  DOUBLES_EQUAL(-kPi / 2, rotation_to_vertical(0, 0, -10, 0), 1e-6);  // pointing left
  DOUBLES_EQUAL(kPi / 4, rotation_to_vertical(5, 5, 15, -5), 1e-6);   // up and right
  DOUBLES_EQUAL(-kPi, rotation_to_vertical(0, 0, 0, 10), 1e-6);       // down: wraps to -pi
  DOUBLES_EQUAL(-3 * kPi / 4, rotation_to_vertical(0, 0, -10, 10), 1e-6);
}

TEST(HandRoi, NormalizeRadiansWrapsIntoHalfOpenRange) {
  DOUBLES_EQUAL(0.0, normalize_radians(static_cast<float>(2 * kPi)), 1e-6);
  DOUBLES_EQUAL(-kPi, normalize_radians(static_cast<float>(kPi)), 1e-6);
  DOUBLES_EQUAL(kPi / 2, normalize_radians(static_cast<float>(-3 * kPi / 2)), 1e-6);
}

TEST(HandRoi, TransformShiftsAlongTheRectangleThenSquaresAndScales) {
  RotatedRect r{100, 200, 40, 60, 0};
  RotatedRect o = transform_rect(r, kPalmRoiTransform);
  DOUBLES_EQUAL(100, o.cx, 1e-4);
  DOUBLES_EQUAL(200 - 0.5 * 60, o.cy, 1e-4);  // shift_y -0.5 of the height, upwards
  DOUBLES_EQUAL(60 * 2.6, o.width, 1e-4);     // square on the long side, then x 2.6
  DOUBLES_EQUAL(60 * 2.6, o.height, 1e-4);
  DOUBLES_EQUAL(0, o.rotation, 1e-9);

  // Rotated a quarter turn clockwise, the rectangle's "up" is the image's +x.
  r.rotation = static_cast<float>(kPi / 2);
  o = transform_rect(r, kPalmRoiTransform);
  DOUBLES_EQUAL(100 + 30, o.cx, 1e-4);
  DOUBLES_EQUAL(200, o.cy, 1e-4);
  DOUBLES_EQUAL(156, o.width, 1e-4);

  // shift_x moves along the rectangle's own x, which is image +y after a quarter turn.
  o = transform_rect(r, RoiTransform{1.0f, 0.25f, 0.0f});
  DOUBLES_EQUAL(100, o.cx, 1e-4);
  DOUBLES_EQUAL(200 + 10, o.cy, 1e-4);
  DOUBLES_EQUAL(60, o.height, 1e-4);
}

TEST(HandRoi, FromAnUprightPalmDetection) {
  // In a 1280 x 720 image: box (512, 216) 128 x 144 px, wrist keypoint below the middle MCP.
  PalmDetection d;
  d.xmin = 0.4f;
  d.ymin = 0.3f;
  d.width = 0.1f;
  d.height = 0.2f;
  d.keypoints[0] = 0.45f;  // wrist
  d.keypoints[1] = 0.5f;
  d.keypoints[4] = 0.45f;  // middle MCP
  d.keypoints[5] = 0.3f;
  const RotatedRect r = roi_from_palm(d, 1280, 720);
  DOUBLES_EQUAL(0, r.rotation, 1e-6);
  DOUBLES_EQUAL(576, r.cx, 1e-3);
  DOUBLES_EQUAL(288 - 72, r.cy, 1e-3);
  DOUBLES_EQUAL(144 * 2.6, r.width, 1e-3);
  DOUBLES_EQUAL(144 * 2.6, r.height, 1e-3);
}

TEST(HandRoi, FromAPalmPointingRight) {
  // The angle uses pixels: the keypoints are 100 px apart horizontally, level in the image.
  PalmDetection d;
  d.xmin = 0.4f;
  d.ymin = 0.3f;
  d.width = 0.1f;
  d.height = 0.2f;
  d.keypoints[0] = 0.45f;
  d.keypoints[1] = 0.4f;
  d.keypoints[4] = 0.45f + 100.0f / 1280;
  d.keypoints[5] = 0.4f;
  const RotatedRect r = roi_from_palm(d, 1280, 720);
  DOUBLES_EQUAL(kPi / 2, r.rotation, 1e-5);
  DOUBLES_EQUAL(576 + 72, r.cx, 1e-3);  // the -0.5 height shift now points along +x
  DOUBLES_EQUAL(288, r.cy, 1e-3);
  DOUBLES_EQUAL(374.4, r.width, 1e-3);
}

TEST(HandRoi, FromUprightLandmarks) {
  const auto p = upright_hand();
  const RotatedRect r = roi_from_landmarks(p);
  // Target point ((80 + 120) / 2 + 100) / 2 = 100, y 120: straight above the wrist.
  DOUBLES_EQUAL(0, r.rotation, 1e-6);
  // Box of the ROI landmarks: x 80..140, y 85..200 -> centre (110, 142.5), 60 x 115;
  // shift_y -0.1 * 115, square on 115, x 2.
  DOUBLES_EQUAL(110, r.cx, 1e-3);
  DOUBLES_EQUAL(142.5 - 11.5, r.cy, 1e-3);
  DOUBLES_EQUAL(230, r.width, 1e-3);
  DOUBLES_EQUAL(230, r.height, 1e-3);
}

TEST(HandRoi, LandmarkRoiTurnsWithTheHand) {
  const auto p = upright_hand();
  for (const double angle : {0.3, kPi / 2, -1.2, 2.8}) {
    const auto q = rotated(p, angle, 100, 200);
    const RotatedRect r = roi_from_landmarks(q);
    DOUBLES_EQUAL(angle, r.rotation, 1e-5);
    // The upright result's centre (110, 131) turned about the wrist.
    const double dx = 10, dy = -69;
    DOUBLES_EQUAL(100 + std::cos(angle) * dx - std::sin(angle) * dy, r.cx, 1e-2);
    DOUBLES_EQUAL(200 + std::sin(angle) * dx + std::cos(angle) * dy, r.cy, 1e-2);
    DOUBLES_EQUAL(230, r.width, 1e-2);
  }
}

TEST(HandRoi, TooFewLandmarksGiveAnEmptyRect) {
  const std::array<float, 10> few{};
  const RotatedRect r = roi_from_landmarks(few);
  DOUBLES_EQUAL(0, r.width, 0);
}

TEST(HandRoi, RectPointsMapThroughTheRotation) {
  const RotatedRect r{50, 40, 20, 10, static_cast<float>(kPi / 2)};
  float x = 0, y = 0;
  r.to_image(0.5f, 0.5f, x, y);
  DOUBLES_EQUAL(50, x, 1e-5);
  DOUBLES_EQUAL(40, y, 1e-5);
  r.to_image(1.0f, 0.5f, x, y);  // +half width along the rectangle's x = image +y
  DOUBLES_EQUAL(50, x, 1e-5);
  DOUBLES_EQUAL(50, y, 1e-5);
  r.to_image(0.5f, 0.0f, x, y);  // top edge: along "up" = image +x
  DOUBLES_EQUAL(55, x, 1e-5);
  DOUBLES_EQUAL(40, y, 1e-5);
}
