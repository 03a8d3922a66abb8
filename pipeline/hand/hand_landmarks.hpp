#pragma once
// Decoding of the hand landmark model's outputs (TensorsToLandmarks, LandmarkProjection and
// WorldLandmarkProjection of hand_landmark_cpu.pbtxt).

#include <array>
#include <cstdint>
#include <span>

#include "pipeline/hand/rotated_rect.hpp"

namespace ace::hand {

inline constexpr int kHandLandmarks = 21;
inline constexpr int kLandmarkInputSize = 224;
inline constexpr int kPalmInputSize = 192;

struct Point3 {
  float x = 0;
  float y = 0;
  float z = 0;
};

using HandPoints = std::array<Point3, kHandLandmarks>;

// Screen landmarks (21 x (x, y, z) in pixels of the 224 input) to image pixels through the
// ROI. z keeps the x scale: pixels of the image, relative to the wrist's depth.
void project_landmarks(std::span<const float> screen63, const RotatedRect& roi, HandPoints& out);

// World landmarks (metres, hand-centred, in the ROI's upright frame) rotated back by the ROI
// angle about the camera's z axis, so they line up with the image.
void rotate_world_landmarks(std::span<const float> world63, float rotation, HandPoints& out);

// Handedness as MediaPipe labels it: the model's sigmoid s > 0.5 means "Left" (with score s)
// on the mirrored image it assumes, otherwise "Right" (score 1 - s).
enum class HandLabel : std::uint8_t { kLeft, kRight };
inline HandLabel label_from_handedness(float s) {
  return s > 0.5f ? HandLabel::kLeft : HandLabel::kRight;
}

}  // namespace ace::hand
