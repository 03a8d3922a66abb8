#include "pipeline/hand/roi_warp.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace ace::hand {
namespace {

struct Sampler {
  const RgbImageView& img;
  Border border;

  // Adds weight * pixel (x, y) to acc; outside the image it is black or the nearest edge pixel.
  void add(int x, int y, float weight, float acc[3]) const {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height) {
      if (border == Border::kZero) return;
      x = std::clamp(x, 0, img.width - 1);
      y = std::clamp(y, 0, img.height - 1);
    }
    const std::uint8_t* p =
        img.data + static_cast<std::size_t>(y) * img.stride + 3 * static_cast<std::size_t>(x);
    acc[0] += weight * p[0];
    acc[1] += weight * p[1];
    acc[2] += weight * p[2];
  }
};

int floor_to_int(float v) {
  const int t = static_cast<int>(v);
  return static_cast<float>(t) > v ? t - 1 : t;
}

}  // namespace

bool warp_to_tensor(const RgbImageView& image, const RotatedRect& rect, int size, Border border,
                    std::span<float> out) {
  if (!image.valid() || size <= 0 ||
      out.size() != static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 3) {
    return false;
  }
  if (!std::isfinite(rect.cx) || !std::isfinite(rect.cy) || !std::isfinite(rect.width) ||
      !std::isfinite(rect.height) || !std::isfinite(rect.rotation)) {
    std::fill(out.begin(), out.end(), 0.0f);
    return true;
  }
  const Sampler sampler{image, border};
  const float c = std::cos(rect.rotation);
  const float s = std::sin(rect.rotation);
  const float step_x = rect.width / static_cast<float>(size);
  const float step_y = rect.height / static_cast<float>(size);
  // Image position (pixel-centre units) of output pixel (0, 0) and the steps along i and j.
  const float u0 = (0.5f / static_cast<float>(size) - 0.5f) * rect.width;
  const float v0 = (0.5f / static_cast<float>(size) - 0.5f) * rect.height;
  const float x00 = rect.cx + c * u0 - s * v0 - 0.5f;
  const float y00 = rect.cy + s * u0 + c * v0 - 0.5f;
  const float dxi = c * step_x, dyi = s * step_x;
  const float dxj = -s * step_y, dyj = c * step_y;
  // Far-away coordinates would overflow int; anything beyond this is outside any real image.
  constexpr float kLimit = 1.0e7f;
  float* o = out.data();
  const int last_x = image.width - 1, last_y = image.height - 1;
  constexpr float kScale = 1.0f / 255.0f;
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i) {
      const float x = std::clamp(x00 + dxi * static_cast<float>(i) + dxj * static_cast<float>(j),
                                 -kLimit, kLimit);
      const float y = std::clamp(y00 + dyi * static_cast<float>(i) + dyj * static_cast<float>(j),
                                 -kLimit, kLimit);
      // floor() by truncation: std::floor is a library call on baseline x86-64 (no SSE4.1),
      // twice per pixel; |x|, |y| <= kLimit keeps the conversion exact and in range.
      const int ix = floor_to_int(x);
      const int iy = floor_to_int(y);
      const float ax = x - static_cast<float>(ix);
      const float ay = y - static_cast<float>(iy);
      const float w00 = (1 - ax) * (1 - ay), w10 = ax * (1 - ay);
      const float w01 = (1 - ax) * ay, w11 = ax * ay;
      if (ix >= 0 && iy >= 0 && ix < last_x && iy < last_y) {
        // All four neighbours inside (nearly every pixel of a tracked ROI): no border logic.
        // The sums run in the same order as the sampler's, so both paths give equal values.
        const std::uint8_t* p0 = image.data + static_cast<std::size_t>(iy) * image.stride +
                                 3 * static_cast<std::size_t>(ix);
        const std::uint8_t* p1 = p0 + image.stride;
        for (int k = 0; k < 3; ++k) {
          o[k] = (w00 * p0[k] + w10 * p0[3 + k] + w01 * p1[k] + w11 * p1[3 + k]) * kScale;
        }
      } else {
        float acc[3] = {0, 0, 0};
        sampler.add(ix, iy, w00, acc);
        sampler.add(ix + 1, iy, w10, acc);
        sampler.add(ix, iy + 1, w01, acc);
        sampler.add(ix + 1, iy + 1, w11, acc);
        o[0] = acc[0] * kScale;
        o[1] = acc[1] * kScale;
        o[2] = acc[2] * kScale;
      }
      o += 3;
    }
  }
  return true;
}

RotatedRect whole_image_square(int width, int height) {
  RotatedRect r;
  r.cx = static_cast<float>(width) / 2;
  r.cy = static_cast<float>(height) / 2;
  r.width = r.height = static_cast<float>(std::max(width, height));
  return r;
}

}  // namespace ace::hand
