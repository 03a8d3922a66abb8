// YUYV -> RGB against pixels computed by hand from the BT.601 limited-range formula
//   R = 1.164(Y-16) + 1.596(V-128)
//   G = 1.164(Y-16) - 0.391(U-128) - 0.813(V-128)
//   B = 1.164(Y-16) + 2.018(U-128)
// rounded and clamped to 0..255. The fixed-point code may differ from the real-valued
// formula by one step, so each channel is checked to +-1.

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "firmware_like/alloc_guard.hpp"
#include "hal/camera/frame_converter.hpp"
#include "hal/camera/yuyv_to_rgb.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::camera;

namespace {

struct Rgb {
  int r, g, b;
};

void check_near(const Rgb& want, const std::uint8_t* got) {
  CHECK_TRUE(std::abs(want.r - got[0]) <= 1);
  CHECK_TRUE(std::abs(want.g - got[1]) <= 1);
  CHECK_TRUE(std::abs(want.b - got[2]) <= 1);
}

}  // namespace

TEST_GROUP(YuyvToRgb){};

TEST(YuyvToRgb, HandComputedPixels) {
  // Two macropixels (4 pixels): Y0 U Y1 V each.
  const std::uint8_t yuyv[] = {
      16, 128, 235, 128,  // black (Y=16) and white (Y=235), no chroma
      81, 90,  100, 240,  // Y0=81, Y1=100 sharing U=90, V=240
  };
  std::uint8_t rgb[12] = {};
  CHECK_TRUE(
      yuyv_to_rgb24(PlaneView{yuyv, sizeof yuyv, 8}, 4, 1, MutablePlaneView{rgb, 12, 12}, false));
  check_near({0, 0, 0}, rgb + 0);
  // 1.164 * 219 = 254.9 -> 255
  check_near({255, 255, 255}, rgb + 3);
  // Y=81,U=90,V=240: c=65 d=-38 e=112. R = 75.66 + 178.75 = 254.4 -> 254;
  // G = 75.66 + 14.86 - 91.06 = -0.54 -> 0; B = 75.66 - 76.68 = -1.0 -> 0.
  check_near({254, 0, 0}, rgb + 6);
  // Y=100: c=84 -> 97.78. R = 97.78 + 178.75 = 276.5 -> 255; G = 97.78 + 14.86 - 91.06 = 21.6
  // -> 22; B = 97.78 - 76.68 = 21.1 -> 21.
  check_near({255, 22, 21}, rgb + 9);
}

TEST(YuyvToRgb, MoreHandComputedPixels) {
  // Y0=126,Y1=100, U=50, V=200: c0=110 (128.04), c1=84 (97.78), d=-78, e=72.
  //  pixel 0: R = 128.04 + 114.91 = 242.95 -> 243; G = 128.04 + 30.50 - 58.54 = 100.0 -> 100;
  //           B = 128.04 - 157.40 < 0 -> 0
  //  pixel 1: R = 97.78 + 114.91 = 212.7 -> 213; G = 97.78 + 30.50 - 58.54 = 69.7 -> 70; B -> 0
  const std::uint8_t yuyv[] = {126, 50, 100, 200};
  std::uint8_t rgb[6] = {};
  CHECK_TRUE(
      yuyv_to_rgb24(PlaneView{yuyv, sizeof yuyv, 4}, 2, 1, MutablePlaneView{rgb, 6, 6}, false));
  check_near({243, 100, 0}, rgb);
  check_near({213, 70, 0}, rgb + 3);
}

TEST(YuyvToRgb, BgrOrderSwapsRedAndBlue) {
  // Y=126, U=200, V=128: c=110 (128.04), d=72. R = 128.04; G = 128.04 - 28.15 = 99.9 -> 100;
  // B = 128.04 + 145.3 = 273 -> 255.
  const std::uint8_t yuyv[] = {126, 200, 126, 128};
  std::uint8_t bgr[6] = {};
  CHECK_TRUE(
      yuyv_to_rgb24(PlaneView{yuyv, sizeof yuyv, 4}, 2, 1, MutablePlaneView{bgr, 6, 6}, true));
  check_near({255, 100, 128}, bgr);  // stored B, G, R
  check_near({255, 100, 128}, bgr + 3);
}

TEST(YuyvToRgb, HonoursStridePadding) {
  // Rows of 2 pixels (4 bytes) padded to 8; the padding must not be read as pixels.
  const std::uint8_t yuyv[] = {16, 128, 16, 128, 99, 99, 99, 99, 235, 128, 235, 128, 7, 7, 7, 7};
  std::uint8_t rgb[2 * 10] = {};
  CHECK_TRUE(
      yuyv_to_rgb24(PlaneView{yuyv, sizeof yuyv, 8}, 2, 2, MutablePlaneView{rgb, 20, 10}, false));
  check_near({0, 0, 0}, rgb);
  check_near({0, 0, 0}, rgb + 3);
  check_near({255, 255, 255}, rgb + 10);
  check_near({255, 255, 255}, rgb + 13);
}

TEST(YuyvToRgb, RejectsSizesThatDoNotFit) {
  std::uint8_t src[16] = {};
  std::uint8_t dst[24] = {};
  // Odd width.
  CHECK_FALSE(yuyv_to_rgb24(PlaneView{src, 16, 6}, 3, 1, MutablePlaneView{dst, 24, 9}, false));
  // Source shorter than its rows (2 rows of 8 bytes need 16, stride 10 needs 18).
  CHECK_FALSE(yuyv_to_rgb24(PlaneView{src, 16, 10}, 4, 2, MutablePlaneView{dst, 24, 12}, false));
  // Destination too short (2 rows x 12 bytes = 24 fits; 3 rows do not).
  CHECK_FALSE(yuyv_to_rgb24(PlaneView{src, 16, 4}, 2, 3, MutablePlaneView{dst, 24, 12}, false));
  // Stride shorter than a row.
  CHECK_FALSE(yuyv_to_rgb24(PlaneView{src, 16, 2}, 2, 1, MutablePlaneView{dst, 24, 6}, false));
  CHECK_FALSE(yuyv_to_rgb24(PlaneView{nullptr, 16, 4}, 2, 1, MutablePlaneView{dst, 24, 6}, false));
}

TEST_GROUP(FrameConverter){};

TEST(FrameConverter, ConvertsYuyvFrameWithoutAllocating) {
  constexpr int kW = 64, kH = 4;
  std::vector<std::uint8_t> yuyv(kW * 2 * kH);
  for (std::size_t i = 0; i < yuyv.size(); i += 4) {
    yuyv[i] = 235;  // white, no chroma
    yuyv[i + 1] = 128;
    yuyv[i + 2] = 16;  // black
    yuyv[i + 3] = 128;
  }
  FrameConverter conv;
  CHECK_TRUE(conv.configure(kW, kH, PixelFormat::Yuyv, PixelFormat::Rgb24).is_ok());
  Frame in;
  in.format = PixelFormat::Yuyv;
  in.width = kW;
  in.height = kH;
  in.stride = kW * 2;
  in.bytes = yuyv.size();
  in.data = yuyv.data();
  in.timestamp = 12345;
  in.sequence = 7;
  Frame out;
  ace::alloc::Scope scope;
  for (int i = 0; i < 10; ++i) CHECK_TRUE(conv.convert(in, out) == ConvertResult::Ok);
  CHECK_EQUAL(0u, scope.allocations());
  CHECK_TRUE(out.format == PixelFormat::Rgb24);
  CHECK_EQUAL(kW * 3, out.stride);
  CHECK_EQUAL(12345, out.timestamp);
  CHECK_EQUAL(7u, out.sequence);
  CHECK_EQUAL(255, out.data[0]);
  CHECK_EQUAL(0, out.data[3]);
}

TEST(FrameConverter, RejectsMismatchedFrames) {
  FrameConverter conv;
  CHECK_TRUE(conv.configure(4, 2, PixelFormat::Yuyv, PixelFormat::Bgr24).is_ok());
  std::uint8_t data[16] = {};
  Frame in;
  in.format = PixelFormat::Yuyv;
  in.width = 4;
  in.height = 2;
  in.stride = 8;
  in.bytes = 15;  // one byte short
  in.data = data;
  Frame out;
  CHECK_TRUE(conv.convert(in, out) == ConvertResult::WrongInput);
  in.bytes = 16;
  in.width = 6;
  CHECK_TRUE(conv.convert(in, out) == ConvertResult::WrongInput);
  CHECK_FALSE(conv.configure(3, 2, PixelFormat::Yuyv, PixelFormat::Rgb24).is_ok());
  CHECK_FALSE(conv.configure(4, 2, PixelFormat::Yuyv, PixelFormat::Yuyv).is_ok());
}
