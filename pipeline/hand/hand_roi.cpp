#include "pipeline/hand/hand_roi.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ace::hand {
namespace {

constexpr float kHalfPi = 1.57079632679489661923f;

// The landmarks HandLandmarksToRect sees (SplitNormalizedLandmarkList ranges 0-4, 5-7, 9-11,
// 13-15, 17-19): wrist, the thumb's first three joints and each finger's MCP and PIP.
constexpr int kRoiLandmarks[] = {0, 1, 2, 3, 5, 6, 9, 10, 13, 14, 17, 18};

}  // namespace

float rotation_to_vertical(float x0, float y0, float x1, float y1) {
  return normalize_radians(kHalfPi - std::atan2(-(y1 - y0), x1 - x0));
}

RotatedRect transform_rect(const RotatedRect& r, const RoiTransform& t) {
  RotatedRect o = r;
  const float c = std::cos(r.rotation);
  const float s = std::sin(r.rotation);
  const float dx = r.width * t.shift_x;
  const float dy = r.height * t.shift_y;
  o.cx += c * dx - s * dy;
  o.cy += s * dx + c * dy;
  const float side = std::max(r.width, r.height) * t.scale;
  o.width = side;
  o.height = side;
  return o;
}

RotatedRect roi_from_palm(const PalmDetection& d, int width, int height) {
  const float w = static_cast<float>(width);
  const float h = static_cast<float>(height);
  RotatedRect r;
  r.cx = (d.xmin + d.width / 2) * w;
  r.cy = (d.ymin + d.height / 2) * h;
  r.width = d.width * w;
  r.height = d.height * h;
  r.rotation = rotation_to_vertical(d.keypoints[0] * w, d.keypoints[1] * h, d.keypoints[4] * w,
                                    d.keypoints[5] * h);
  return transform_rect(r, kPalmRoiTransform);
}

RotatedRect roi_from_landmarks(std::span<const float> xy21) {
  RotatedRect r;
  if (xy21.size() < 42) return r;
  auto px = [&](int i) { return xy21[static_cast<std::size_t>(2 * i)]; };
  auto py = [&](int i) { return xy21[static_cast<std::size_t>(2 * i + 1)]; };
  // Target: the mean of the middle MCP and of the index/ring MCP midpoint.
  const float tx = ((px(5) + px(13)) / 2 + px(9)) / 2;
  const float ty = ((py(5) + py(13)) / 2 + py(9)) / 2;
  const float rotation = rotation_to_vertical(px(0), py(0), tx, ty);

  float min_x = std::numeric_limits<float>::max(), min_y = min_x;
  float max_x = std::numeric_limits<float>::lowest(), max_y = max_x;
  for (int i : kRoiLandmarks) {
    min_x = std::min(min_x, px(i));
    max_x = std::max(max_x, px(i));
    min_y = std::min(min_y, py(i));
    max_y = std::max(max_y, py(i));
  }
  const float ax = (min_x + max_x) / 2;
  const float ay = (min_y + max_y) / 2;
  // Bounding box in the hand's own (de-rotated) frame, centred on the axis-aligned centre.
  const float c = std::cos(-rotation);
  const float s = std::sin(-rotation);
  float rmin_x = std::numeric_limits<float>::max(), rmin_y = rmin_x;
  float rmax_x = std::numeric_limits<float>::lowest(), rmax_y = rmax_x;
  for (int i : kRoiLandmarks) {
    const float ox = px(i) - ax;
    const float oy = py(i) - ay;
    const float qx = ox * c - oy * s;
    const float qy = ox * s + oy * c;
    rmin_x = std::min(rmin_x, qx);
    rmax_x = std::max(rmax_x, qx);
    rmin_y = std::min(rmin_y, qy);
    rmax_y = std::max(rmax_y, qy);
  }
  const float pcx = (rmin_x + rmax_x) / 2;
  const float pcy = (rmin_y + rmax_y) / 2;
  const float cr = std::cos(rotation);
  const float sr = std::sin(rotation);
  r.cx = pcx * cr - pcy * sr + ax;
  r.cy = pcx * sr + pcy * cr + ay;
  r.width = rmax_x - rmin_x;
  r.height = rmax_y - rmin_y;
  r.rotation = rotation;
  return transform_rect(r, kLandmarkRoiTransform);
}

}  // namespace ace::hand
