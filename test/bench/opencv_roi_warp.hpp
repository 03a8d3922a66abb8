#pragma once
// The peer of the `roi_warp_ms` row of bench `hand_pipeline`: OpenCV's warpAffine (bilinear,
// fixed point, SIMD) into an 8-bit image, then convertTo a float tensor in [0, 1]; the route
// MediaPipe's CPU image-to-tensor step takes. Single-threaded (cv::setNumThreads(0)) like ours.
//
// Header-only so that only the benchmark that runs the peer includes OpenCV's headers.

#include <cmath>
#include <span>

#include "pipeline/hand/image_view.hpp"
#include "pipeline/hand/roi_warp.hpp"
#include "pipeline/hand/rotated_rect.hpp"

#if __has_include(<opencv2/imgproc.hpp>)
#define ACE_BENCH_HAVE_OPENCV 1
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace ace::bench {

#ifdef ACE_BENCH_HAVE_OPENCV
class OpenCvRoiWarp {
 public:
  explicit OpenCvRoiWarp(int size) : bytes_(size, size, CV_8UC3) { cv::setNumThreads(0); }

  static bool available() { return true; }

  // The same sampling as ace::hand::warp_to_tensor (pixel k covers [k, k+1), output pixel
  // (i, j) reads the rectangle point ((i + 0.5) / size, (j + 0.5) / size)), in OpenCV's
  // convention of pixel centres at whole numbers.
  void warp(const hand::RgbImageView& image, const hand::RotatedRect& r, hand::Border border,
            std::span<float> out) {
    const int size = bytes_.rows;
    const double c = std::cos(static_cast<double>(r.rotation));
    const double s = std::sin(static_cast<double>(r.rotation));
    const double sx = r.width / size, sy = r.height / size;
    const double u0 = (0.5 / size - 0.5) * r.width, v0 = (0.5 / size - 0.5) * r.height;
    const cv::Matx23d m(c * sx, -s * sy, r.cx + c * u0 - s * v0 - 0.5,  //
                        s * sx, c * sy, r.cy + s * u0 + c * v0 - 0.5);
    const cv::Mat src(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.data),
                      image.stride);
    cv::warpAffine(src, bytes_, m, bytes_.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   border == hand::Border::kZero ? cv::BORDER_CONSTANT : cv::BORDER_REPLICATE);
    cv::Mat tensor(size, size, CV_32FC3, out.data());
    bytes_.convertTo(tensor, CV_32FC3, 1.0 / 255.0);
  }

 private:
  cv::Mat bytes_;
};
#else
class OpenCvRoiWarp {
 public:
  explicit OpenCvRoiWarp(int) {}
  static bool available() { return false; }
  void warp(const hand::RgbImageView&, const hand::RotatedRect&, hand::Border, std::span<float>) {}
};
#endif

}  // namespace ace::bench
