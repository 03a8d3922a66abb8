#pragma once
// The rotated square hand region (ROI) that the landmark model looks at, as MediaPipe computes
// it: from a palm detection (palm_detection_detection_to_roi.pbtxt) or from the previous
// frame's landmarks (hand_landmark_landmarks_to_roi.pbtxt). All in image pixels.

#include <span>

#include "pipeline/hand/palm_decoder.hpp"
#include "pipeline/hand/rotated_rect.hpp"

namespace ace::hand {

struct RoiTransform {
  float scale = 1;
  float shift_x = 0;
  float shift_y = 0;
};

inline constexpr RoiTransform kPalmRoiTransform{2.6f, 0.0f, -0.5f};
inline constexpr RoiTransform kLandmarkRoiTransform{2.0f, 0.0f, -0.1f};

// Rotation that turns the direction (x0,y0)->(x1,y1) (pixels, y down) to point straight up.
float rotation_to_vertical(float x0, float y0, float x1, float y1);

// RectTransformationCalculator: shift along the rectangle's own axes, make it square on its
// long side, then scale.
RotatedRect transform_rect(const RotatedRect& r, const RoiTransform& t);

// ROI from a detection normalised to a width x height image: rotation from keypoint 0 (wrist)
// to keypoint 2 (middle-finger MCP).
RotatedRect roi_from_palm(const PalmDetection& d, int width, int height);

// ROI from 21 landmarks in image pixels (x, y pairs): HandLandmarksToRectCalculator on the
// wrist, the MCP and PIP-side points, then kLandmarkRoiTransform.
RotatedRect roi_from_landmarks(std::span<const float> xy21);

}  // namespace ace::hand
