#pragma once
// A rotated rectangle in image pixels: the region a model looks at.
//
// rotation is in radians, positive clockwise in the image (y down), as MediaPipe's NormalizedRect.
// A point (u, v) in [0,1]^2 of the rectangle's own frame lies at
//   centre + R(rotation) * ((u - 0.5) * width, (v - 0.5) * height).

#include <cmath>

namespace ace::hand {

struct RotatedRect {
  float cx = 0;
  float cy = 0;
  float width = 0;
  float height = 0;
  float rotation = 0;

  void to_image(float u, float v, float& x, float& y) const {
    const float dx = (u - 0.5f) * width;
    const float dy = (v - 0.5f) * height;
    const float c = std::cos(rotation);
    const float s = std::sin(rotation);
    x = cx + c * dx - s * dy;
    y = cy + s * dx + c * dy;
  }
};

// Wraps an angle into [-pi, pi).
inline float normalize_radians(float a) {
  constexpr float kPi = 3.14159265358979323846f;
  return a - 2 * kPi * std::floor((a + kPi) / (2 * kPi));
}

}  // namespace ace::hand
