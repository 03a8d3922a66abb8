#pragma once
// Checks on rendered RGB frames (interleaved 8-bit RGB), shared by the renderer tests.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace ace::test_image {

// The fraction of pixels unlike the top-left one (the background) by more than a little.
inline double foreground_fraction(const std::vector<std::uint8_t>& rgb) {
  if (rgb.size() < 3) return 0.0;
  std::size_t n = 0;
  for (std::size_t p = 0; p + 2 < rgb.size(); p += 3) {
    const int d =
        std::abs(rgb[p] - rgb[0]) + std::abs(rgb[p + 1] - rgb[1]) + std::abs(rgb[p + 2] - rgb[2]);
    if (d > 30) ++n;
  }
  return static_cast<double>(n) / static_cast<double>(rgb.size() / 3);
}

// How many pixels of two frames differ at all.
inline std::size_t differing_pixels(const std::vector<std::uint8_t>& a,
                                    const std::vector<std::uint8_t>& b) {
  std::size_t n = 0;
  for (std::size_t p = 0; p + 2 < a.size() && p + 2 < b.size(); p += 3) {
    if (a[p] != b[p] || a[p + 1] != b[p + 1] || a[p + 2] != b[p + 2]) ++n;
  }
  return n;
}

}  // namespace ace::test_image
