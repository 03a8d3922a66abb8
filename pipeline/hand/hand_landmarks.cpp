#include "pipeline/hand/hand_landmarks.hpp"

#include <cmath>
#include <cstddef>

namespace ace::hand {

void project_landmarks(std::span<const float> screen63, const RotatedRect& roi, HandPoints& out) {
  if (screen63.size() < 3 * kHandLandmarks) return;
  constexpr float kInput = static_cast<float>(kLandmarkInputSize);
  for (std::size_t i = 0; i < kHandLandmarks; ++i) {
    const float u = screen63[3 * i] / kInput;
    const float v = screen63[3 * i + 1] / kInput;
    roi.to_image(u, v, out[i].x, out[i].y);
    out[i].z = screen63[3 * i + 2] / kInput * roi.width;
  }
}

void rotate_world_landmarks(std::span<const float> world63, float rotation, HandPoints& out) {
  if (world63.size() < 3 * kHandLandmarks) return;
  const float c = std::cos(rotation);
  const float s = std::sin(rotation);
  for (std::size_t i = 0; i < kHandLandmarks; ++i) {
    const float x = world63[3 * i];
    const float y = world63[3 * i + 1];
    out[i].x = c * x - s * y;
    out[i].y = s * x + c * y;
    out[i].z = world63[3 * i + 2];
  }
}

}  // namespace ace::hand
