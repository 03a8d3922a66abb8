#include "hal/camera/yuyv_to_rgb.hpp"

namespace ace::camera {
namespace {

inline std::uint8_t clamp8(int v) noexcept {
  return static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
}

template <bool Bgr>
inline void put(std::uint8_t* out, int c, int d, int e) noexcept {
  const int y = 298 * c + 128;
  const std::uint8_t r = clamp8((y + 409 * e) >> 8);
  const std::uint8_t g = clamp8((y - 100 * d - 208 * e) >> 8);
  const std::uint8_t b = clamp8((y + 516 * d) >> 8);
  out[0] = Bgr ? b : r;
  out[1] = g;
  out[2] = Bgr ? r : b;
}

// One row; the channel order is a template parameter so the inner loop has no branch.
template <bool Bgr>
void convert_row(const std::uint8_t* __restrict in, std::uint8_t* __restrict out,
                 int width) noexcept {
  for (int x = 0; x < width; x += 2, in += 4, out += 6) {
    const int d = in[1] - 128;
    const int e = in[3] - 128;
    put<Bgr>(out, in[0] - 16, d, e);
    put<Bgr>(out + 3, in[2] - 16, d, e);
  }
}

bool fits(std::size_t bytes, int stride, int row_bytes, int height) noexcept {
  if (stride < row_bytes) return false;
  const std::size_t need = static_cast<std::size_t>(stride) * static_cast<std::size_t>(height - 1) +
                           static_cast<std::size_t>(row_bytes);
  return need <= bytes;
}

}  // namespace

bool yuyv_to_rgb24(PlaneView src, int width, int height, MutablePlaneView dst, bool bgr) noexcept {
  if (width <= 0 || height <= 0 || (width & 1) != 0 || width > (1 << 16) || height > (1 << 16)) {
    return false;
  }
  if (src.data == nullptr || dst.data == nullptr) return false;
  if (!fits(src.bytes, src.stride, width * 2, height)) return false;
  if (!fits(dst.bytes, dst.stride, width * 3, height)) return false;
  for (int row = 0; row < height; ++row) {
    const std::uint8_t* in = src.data + static_cast<std::size_t>(row) * src.stride;
    std::uint8_t* out = dst.data + static_cast<std::size_t>(row) * dst.stride;
    if (bgr) {
      convert_row<true>(in, out, width);
    } else {
      convert_row<false>(in, out, width);
    }
  }
  return true;
}

}  // namespace ace::camera
