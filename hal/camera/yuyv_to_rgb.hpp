#pragma once
// YUYV (packed 4:2:2) to 24-bit RGB or BGR with the BT.601 limited-range matrix, in 8.8 fixed
// point (the integer form of R = 1.164(Y-16) + 1.596(V-128), G = 1.164(Y-16) - 0.391(U-128)
// - 0.813(V-128), B = 1.164(Y-16) + 2.018(U-128)). Plain C++, no allocation.

#include <cstddef>
#include <cstdint>

namespace ace::camera {

struct PlaneView {
  const std::uint8_t* data;
  std::size_t bytes;
  int stride;
};

struct MutablePlaneView {
  std::uint8_t* data;
  std::size_t bytes;
  int stride;
};

// Returns false (and writes nothing) when the sizes do not fit: odd width, a stride shorter
// than a row, or a buffer shorter than its rows.
bool yuyv_to_rgb24(PlaneView src, int width, int height, MutablePlaneView dst, bool bgr) noexcept;

}  // namespace ace::camera
