// ROI warp on a synthetic image whose red channel is the pixel column and green the row, so
// every sampled value says exactly where it was read; bilinear sampling of a linear image is
// exact, which makes the expected values hand-computable.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "firmware_like/alloc_guard.hpp"
#include "pipeline/hand/roi_warp.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;

namespace {

constexpr int kW = 200;
constexpr int kH = 100;

struct CoordImage {
  std::vector<std::uint8_t> rgb;
  CoordImage() : rgb(kW * kH * 3) {
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        std::uint8_t* p = &rgb[static_cast<std::size_t>((y * kW + x) * 3)];
        p[0] = static_cast<std::uint8_t>(x);
        p[1] = static_cast<std::uint8_t>(y);
        p[2] = 77;
      }
    }
  }
  RgbImageView view() const { return {rgb.data(), kW, kH, 3 * kW}; }
};

// Channel c of output pixel (i, j), back in 0..255 units.
double at(const std::vector<float>& t, int size, int i, int j, int c) {
  return 255.0 * t[static_cast<std::size_t>((j * size + i) * 3 + c)];
}

// Bilinear sampling written from the header's convention alone, in double precision and with
// the border handled per neighbour: the independent expectation for arbitrary rectangles.
double reference_sample(const std::vector<std::uint8_t>& rgb, int w, int h, const RotatedRect& r,
                        int size, int i, int j, int c, Border border) {
  const double u = ((i + 0.5) / size - 0.5) * r.width;
  const double v = ((j + 0.5) / size - 0.5) * r.height;
  const double cs = std::cos(static_cast<double>(r.rotation));
  const double sn = std::sin(static_cast<double>(r.rotation));
  const double x = r.cx + cs * u - sn * v - 0.5;
  const double y = r.cy + sn * u + cs * v - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y);
  const double ax = x - x0, ay = y - y0;
  auto pixel = [&](int px, int py) -> double {
    if (px < 0 || py < 0 || px >= w || py >= h) {
      if (border == Border::kZero) return 0.0;
      px = std::clamp(px, 0, w - 1);
      py = std::clamp(py, 0, h - 1);
    }
    return rgb[static_cast<std::size_t>((py * w + px) * 3 + c)];
  };
  const int ix = static_cast<int>(x0), iy = static_cast<int>(y0);
  return (1 - ax) * (1 - ay) * pixel(ix, iy) + ax * (1 - ay) * pixel(ix + 1, iy) +
         (1 - ax) * ay * pixel(ix, iy + 1) + ax * ay * pixel(ix + 1, iy + 1);
}

}  // namespace

TEST_GROUP(RoiWarp){};

// Random noise (the worst case: every neighbour differs by up to 255) read through rotated,
// scaled rectangles inside, across and outside the image, with both borders. The weights are
// rounded to 1/2048 px, which moves a sample by at most 1/4096 px in each axis: at most
// 2 * 255 / 4096 = 0.125 grey levels.
TEST(RoiWarp, ArbitraryRectanglesMatchADoublePrecisionReference) {
  constexpr int w = 97, h = 61;
  std::mt19937 rng(7);
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(w * h * 3));
  for (auto& b : rgb) b = static_cast<std::uint8_t>(rng() & 0xFF);
  const RgbImageView view{rgb.data(), w, h, 3 * w};
  std::uniform_real_distribution<float> centre(-20.0f, 120.0f), side(3.0f, 150.0f),
      angle(-3.2f, 3.2f);
  constexpr int size = 24;
  std::vector<float> out(size * size * 3);
  double worst = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const RotatedRect r{centre(rng), centre(rng) * 0.6f, side(rng), side(rng), angle(rng)};
    const Border border = trial % 2 == 0 ? Border::kZero : Border::kReplicate;
    CHECK(warp_to_tensor(view, r, size, border, out));
    for (int j = 0; j < size; ++j) {
      for (int i = 0; i < size; ++i) {
        for (int c = 0; c < 3; ++c) {
          const double expected = reference_sample(rgb, w, h, r, size, i, j, c, border);
          worst = std::max(worst, std::fabs(at(out, size, i, j, c) - expected));
        }
      }
    }
  }
  CHECK_TEXT(worst <= 0.126, ("worst difference " + std::to_string(worst)).c_str());
}

TEST(RoiWarp, UnrotatedSameScaleSamplesPixelCentres) {
  const CoordImage img;
  std::vector<float> out(8 * 8 * 3);
  // Output pixel i's centre is at u = (i + 0.5) / 8: x = 50 + (i + 0.5 - 4) = 46.5 + i, the
  // centre of pixel 46 + i.
  CHECK(warp_to_tensor(img.view(), RotatedRect{50, 40, 8, 8, 0}, 8, Border::kZero, out));
  for (int j = 0; j < 8; ++j) {
    for (int i = 0; i < 8; ++i) {
      DOUBLES_EQUAL(46 + i, at(out, 8, i, j, 0), 1e-3);
      DOUBLES_EQUAL(36 + j, at(out, 8, i, j, 1), 1e-3);
      DOUBLES_EQUAL(77, at(out, 8, i, j, 2), 1e-3);
    }
  }
}

TEST(RoiWarp, HalfPixelOffsetAndScaleInterpolate) {
  const CoordImage img;
  std::vector<float> out(4 * 4 * 3);
  // 16 px wide over 4 outputs: x = 51 + ((i + 0.5) / 4 - 0.5) * 16 = 45 + 4i, halfway between
  // the centres of pixels 44 + 4i and 45 + 4i; y = 40 + ((j + 0.5) / 4 - 0.5) * 8 = 37 + 2j,
  // halfway between rows 36 + 2j and 37 + 2j.
  CHECK(warp_to_tensor(img.view(), RotatedRect{51, 40, 16, 8, 0}, 4, Border::kZero, out));
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      DOUBLES_EQUAL(44.5 + 4 * i, at(out, 4, i, j, 0), 1e-3);
      DOUBLES_EQUAL(36.5 + 2 * j, at(out, 4, i, j, 1), 1e-3);
    }
  }
}

TEST(RoiWarp, QuarterTurnReadsAlongTheRotatedAxes) {
  const CoordImage img;
  std::vector<float> out(8 * 8 * 3);
  // rotation pi/2: x = cx - dy, y = cy + dx with dx = i - 3.5, dy = j - 3.5, so output (i, j)
  // reads pixel (53 - j, 36 + i).
  CHECK(warp_to_tensor(img.view(), RotatedRect{50, 40, 8, 8, std::numbers::pi_v<float> / 2}, 8,
                       Border::kZero, out));
  for (int j = 0; j < 8; ++j) {
    for (int i = 0; i < 8; ++i) {
      DOUBLES_EQUAL(53 - j, at(out, 8, i, j, 0), 2e-3);
      DOUBLES_EQUAL(36 + i, at(out, 8, i, j, 1), 2e-3);
    }
  }
}

TEST(RoiWarp, BordersAreBlackOrReplicated) {
  const CoordImage img;
  std::vector<float> out(4 * 4 * 3);
  // Entirely left of the image.
  CHECK(warp_to_tensor(img.view(), RotatedRect{-50, 40, 4, 4, 0}, 4, Border::kZero, out));
  for (float v : out) DOUBLES_EQUAL(0, v, 0);
  CHECK(warp_to_tensor(img.view(), RotatedRect{-50, 40, 4, 4, 0}, 4, Border::kReplicate, out));
  for (int j = 0; j < 4; ++j) {
    for (int i = 0; i < 4; ++i) {
      DOUBLES_EQUAL(0, at(out, 4, i, j, 0), 1e-3);       // column 0
      DOUBLES_EQUAL(38 + j, at(out, 4, i, j, 1), 1e-3);  // its rows
      DOUBLES_EQUAL(77, at(out, 4, i, j, 2), 1e-3);
    }
  }
}

TEST(RoiWarp, WholeImageSquareLetterboxes) {
  const RotatedRect r = whole_image_square(1280, 720);
  DOUBLES_EQUAL(640, r.cx, 0);
  DOUBLES_EQUAL(360, r.cy, 0);
  DOUBLES_EQUAL(1280, r.width, 0);
  DOUBLES_EQUAL(1280, r.height, 0);
  DOUBLES_EQUAL(0, r.rotation, 0);
  // The image's 200 x 100 letterboxed into 4 x 4: rows 0 and 3 fall in the black bands.
  const CoordImage img;
  std::vector<float> out(4 * 4 * 3);
  CHECK(warp_to_tensor(img.view(), whole_image_square(kW, kH), 4, Border::kZero, out));
  DOUBLES_EQUAL(0, at(out, 4, 1, 0, 2), 0);
  DOUBLES_EQUAL(77, at(out, 4, 1, 1, 2), 1e-3);
  DOUBLES_EQUAL(77, at(out, 4, 1, 2, 2), 1e-3);
  DOUBLES_EQUAL(0, at(out, 4, 1, 3, 2), 0);
}

TEST(RoiWarp, BadArgumentsAreRefusedAndNonFiniteRectsGiveBlack) {
  const CoordImage img;
  std::vector<float> out(4 * 4 * 3, 0.5f);
  std::vector<float> small(10, 0.5f);
  CHECK_FALSE(warp_to_tensor(img.view(), RotatedRect{50, 40, 4, 4, 0}, 4, Border::kZero, small));
  CHECK_FALSE(warp_to_tensor(RgbImageView{}, RotatedRect{50, 40, 4, 4, 0}, 4, Border::kZero, out));
  CHECK(warp_to_tensor(img.view(), RotatedRect{NAN, 40, 4, 4, 0}, 4, Border::kZero, out));
  for (float v : out) DOUBLES_EQUAL(0, v, 0);
  // Absurdly far away: clamped, no overflow, black.
  CHECK(warp_to_tensor(img.view(), RotatedRect{1e30f, -1e30f, 1e20f, 4, 0}, 4, Border::kZero, out));
  for (float v : out) DOUBLES_EQUAL(0, v, 0);
}

TEST(RoiWarp, WarpingIntoTheModelInputAllocatesNothing) {
  const CoordImage img;
  std::vector<float> out(224 * 224 * 3);
  const ace::alloc::Scope scope;
  CHECK(
      warp_to_tensor(img.view(), RotatedRect{100, 50, 80, 80, 0.7f}, 224, Border::kReplicate, out));
  LONGS_EQUAL(0, scope.allocations());
}
