#include "pipeline/hand/roi_warp.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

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

  // Writes the bilinear sample between pixel (ix, iy) and its right and lower neighbours at
  // fractions (ax, ay) into out[0..2], in [0, 1].
  void bilinear(int ix, int iy, float ax, float ay, float* out) const {
    float acc[3] = {0, 0, 0};
    add(ix, iy, (1 - ax) * (1 - ay), acc);
    add(ix + 1, iy, ax * (1 - ay), acc);
    add(ix, iy + 1, (1 - ax) * ay, acc);
    add(ix + 1, iy + 1, ax * ay, acc);
    constexpr float kByte = 1.0f / 255.0f;
    out[0] = acc[0] * kByte;
    out[1] = acc[1] * kByte;
    out[2] = acc[2] * kByte;
  }
};

// Where output pixel (0, 0) reads and how that point moves along i and j (pixel-centre units).
struct Mapping {
  float x00, y00, dxi, dyi, dxj, dyj;
};

Mapping mapping_of(const RotatedRect& rect, int size) {
  const float c = std::cos(rect.rotation);
  const float s = std::sin(rect.rotation);
  const float step_x = rect.width / static_cast<float>(size);
  const float step_y = rect.height / static_cast<float>(size);
  const float u0 = (0.5f / static_cast<float>(size) - 0.5f) * rect.width;
  const float v0 = (0.5f / static_cast<float>(size) - 0.5f) * rect.height;
  return {rect.cx + c * u0 - s * v0 - 0.5f,
          rect.cy + s * u0 + c * v0 - 0.5f,
          c * step_x,
          s * step_x,
          -s * step_y,
          c * step_y};
}

// Fixed-point path. Positions are 32.32 fixed point (int64: exact enough that 224 steps drift
// by 1e-7 px), rounded to 1/2048 px for the weights; the interpolation runs in int32 with one
// multiply per axis and channel and a single conversion to float per channel. A rounded weight
// moves a sample by at most 1/4096 px: at most 0.13 grey levels on a black-to-white edge.
constexpr int kPosBits = 32;
constexpr int kWeightBits = 11;
constexpr std::int64_t kWeightOne = std::int64_t{1} << kWeightBits;
constexpr int kWeightShift = kPosBits - kWeightBits;
// Beyond this many pixels from the origin the float path takes over (int64 headroom, and no
// camera image is this large).
constexpr float kFixedLimit = 1.0e6f;

std::int64_t to_fixed(double v) {
  return static_cast<std::int64_t>(std::llround(v * 4294967296.0));
}

// One channel from its four neighbours (p0 row above, p1 below, the right one 3 bytes on):
// at most 255 * 2^22, inside int32.
inline std::int32_t bilinear(const std::uint8_t* p0, const std::uint8_t* p1, std::int32_t fx,
                             std::int32_t fy) {
  const std::int32_t top = (std::int32_t{p0[0]} << kWeightBits) + (p0[3] - p0[0]) * fx;
  const std::int32_t bottom = (std::int32_t{p1[0]} << kWeightBits) + (p1[3] - p1[0]) * fx;
  return (top << kWeightBits) + (bottom - top) * fy;
}

bool fits_fixed_point(const Mapping& m, int size) {
  const float n = static_cast<float>(size - 1);
  for (const float i : {0.0f, n}) {
    for (const float j : {0.0f, n}) {
      const float x = m.x00 + m.dxi * i + m.dxj * j;
      const float y = m.y00 + m.dyi * i + m.dyj * j;
      if (!(std::fabs(x) < kFixedLimit && std::fabs(y) < kFixedLimit)) return false;
    }
  }
  return true;
}

void warp_fixed(const RgbImageView& image, const Mapping& m, int size, Border border, float* o) {
  const Sampler sampler{image, border};
  const std::int64_t dxi = to_fixed(m.dxi), dyi = to_fixed(m.dyi);
  const std::int64_t half_weight = std::int64_t{1} << (kWeightShift - 1);
  const std::int64_t last_x = image.width - 1, last_y = image.height - 1;
  constexpr float kScale = 1.0f / (255.0f * static_cast<float>(kWeightOne * kWeightOne));
  constexpr float kWeightScale = 1.0f / static_cast<float>(kWeightOne);
  for (int j = 0; j < size; ++j) {
    // Rounding to the weight grid is added to the start, so the split into whole pixel and
    // weight below rounds rather than truncates.
    std::int64_t x =
        to_fixed(static_cast<double>(m.x00) + static_cast<double>(m.dxj) * j) + half_weight;
    std::int64_t y =
        to_fixed(static_cast<double>(m.y00) + static_cast<double>(m.dyj) * j) + half_weight;
    for (int i = 0; i < size; ++i, x += dxi, y += dyi, o += 3) {
      const std::int64_t ix = x >> kPosBits;  // arithmetic shift: floor, also below zero
      const std::int64_t iy = y >> kPosBits;
      const auto fx = static_cast<std::int32_t>((x >> kWeightShift) & (kWeightOne - 1));
      const auto fy = static_cast<std::int32_t>((y >> kWeightShift) & (kWeightOne - 1));
      if (ix >= 0 && iy >= 0 && ix < last_x && iy < last_y) {
        const std::uint8_t* p0 = image.data + static_cast<std::size_t>(iy) * image.stride +
                                 3 * static_cast<std::size_t>(ix);
        const std::uint8_t* p1 = p0 + image.stride;
        o[0] = static_cast<float>(bilinear(p0, p1, fx, fy)) * kScale;
        o[1] = static_cast<float>(bilinear(p0 + 1, p1 + 1, fx, fy)) * kScale;
        o[2] = static_cast<float>(bilinear(p0 + 2, p1 + 2, fx, fy)) * kScale;
      } else {
        sampler.bilinear(static_cast<int>(ix), static_cast<int>(iy),
                         static_cast<float>(fx) * kWeightScale,
                         static_cast<float>(fy) * kWeightScale, o);
      }
    }
  }
}

// Float path for rectangles reaching absurdly far outside any image (a diverged ROI): clamped
// coordinates, so nothing overflows and such pixels read black or the nearest edge.
void warp_far(const RgbImageView& image, const Mapping& m, int size, Border border, float* o) {
  const Sampler sampler{image, border};
  constexpr float kLimit = 1.0e7f;
  for (int j = 0; j < size; ++j) {
    for (int i = 0; i < size; ++i, o += 3) {
      const float x = std::clamp(
          m.x00 + m.dxi * static_cast<float>(i) + m.dxj * static_cast<float>(j), -kLimit, kLimit);
      const float y = std::clamp(
          m.y00 + m.dyi * static_cast<float>(i) + m.dyj * static_cast<float>(j), -kLimit, kLimit);
      const int ix = static_cast<int>(std::floor(x));
      const int iy = static_cast<int>(std::floor(y));
      sampler.bilinear(ix, iy, x - static_cast<float>(ix), y - static_cast<float>(iy), o);
    }
  }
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
  const Mapping m = mapping_of(rect, size);
  if (fits_fixed_point(m, size)) {
    warp_fixed(image, m, size, border, out.data());
  } else {
    warp_far(image, m, size, border, out.data());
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
