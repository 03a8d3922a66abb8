#include "hal/camera/yuyv_to_rgb.hpp"

namespace ace::camera {
namespace {

// The products of the fixed-point matrix for every byte value, and a clamp table, computed at
// compile time: a table lookup per term is about twice as fast as multiplying and clamping with
// branches, and gives the same bytes. 6 KiB, resident in L1 while a frame converts.
struct Tables {
  std::int32_t y[256];   // 298 (Y - 16) + 128 (the rounding half)
  std::int32_t rv[256];  // 409 (V - 128)
  std::int32_t gu[256];  // -100 (U - 128)
  std::int32_t gv[256];  // -208 (V - 128)
  std::int32_t bu[256];  // 516 (U - 128)
  // clip[i + kClipOffset] = i clamped to 0..255, for every i a sum can reach (-277..534).
  std::uint8_t clip[1024];
};
constexpr int kClipOffset = 384;

constexpr Tables make_tables() {
  Tables t{};
  for (int i = 0; i < 256; ++i) {
    t.y[i] = 298 * (i - 16) + 128;
    t.rv[i] = 409 * (i - 128);
    t.gu[i] = -100 * (i - 128);
    t.gv[i] = -208 * (i - 128);
    t.bu[i] = 516 * (i - 128);
  }
  for (int i = 0; i < 1024; ++i) {
    const int v = i - kClipOffset;
    t.clip[i] = static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
  }
  return t;
}
constexpr Tables kTables = make_tables();

// One row; the channel order is a template parameter so the inner loop has no branch.
template <bool Bgr>
void convert_row(const std::uint8_t* __restrict in, std::uint8_t* __restrict out,
                 int width) noexcept {
  const std::uint8_t* clip = kTables.clip + kClipOffset;
  constexpr int r = Bgr ? 2 : 0, b = Bgr ? 0 : 2;
  for (int x = 0; x < width; x += 2, in += 4, out += 6) {
    const int rv = kTables.rv[in[3]];
    const int g = kTables.gu[in[1]] + kTables.gv[in[3]];
    const int bu = kTables.bu[in[1]];
    const int y0 = kTables.y[in[0]];
    const int y1 = kTables.y[in[2]];
    out[r] = clip[(y0 + rv) >> 8];
    out[1] = clip[(y0 + g) >> 8];
    out[b] = clip[(y0 + bu) >> 8];
    out[3 + r] = clip[(y1 + rv) >> 8];
    out[4] = clip[(y1 + g) >> 8];
    out[3 + b] = clip[(y1 + bu) >> 8];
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
