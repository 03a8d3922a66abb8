// JPEG-compressed frames: one variable-length uint8 row per frame that decodes (as cv2.imdecode
// would) back to the recorded image within JPEG error, and the ALOHA "compress" attribute.

#if __has_include(<hdf5.h>) && __has_include(<opencv2/imgcodecs.hpp>)
#include <hdf5.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "pipeline/recorder/episode_inspect.hpp"
#include "pipeline/recorder/recorder.hpp"
#include "test/recorder/h5_read.hpp"
#include "test/recorder/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::recorder;

namespace {

constexpr int kWidth = 64, kHeight = 48, kFrames = 5;

// OpenCV allocates its codec tables on first use, for the life of the process: do that before
// the leak checker watches.
const bool kCodecsWarm = [] {
  std::vector<std::uint8_t> bytes;
  cv::imencode(".jpg", cv::Mat(8, 8, CV_8UC3, cv::Scalar(1, 2, 3)), bytes);
  return !cv::imdecode(bytes, cv::IMREAD_COLOR).empty();
}();

// A smooth gradient (JPEG reproduces it closely), different in each channel and frame.
std::uint8_t pixel(int frame, int row, int col, int ch) {
  return static_cast<std::uint8_t>(ch == 0 ? 2 * col + frame : ch == 1 ? 3 * row : 128 + frame);
}

std::vector<std::uint8_t> read_row(const std::string& file, const char* path, hsize_t row) {
  std::vector<std::uint8_t> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  hsize_t start[1] = {row}, count[1] = {1};
  H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
  const hid_t mem = H5Screate_simple(1, count, nullptr);
  const hid_t type = H5Tvlen_create(H5T_NATIVE_UINT8);
  hvl_t v{0, nullptr};
  if (H5Dread(d, type, mem, space, H5P_DEFAULT, &v) >= 0) {
    const auto* p = static_cast<const std::uint8_t*>(v.p);
    out.assign(p, p + v.len);
    H5Dvlen_reclaim(type, mem, H5P_DEFAULT, &v);
  }
  H5Tclose(type);
  H5Sclose(mem);
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  return out;
}

}  // namespace

TEST_GROUP(JpegFrames){};

TEST(JpegFrames, EachFrameIsAJpegRowThatDecodesToTheRecordedImage) {
  ace::recorder::test::TempDir dir;
  const std::string path = dir.file("jpeg.hdf5");
  auto config = ace::recorder::test::small_config(path);
  config.cameras = {{"wrist", kWidth, kHeight}};
  config.jpeg_quality = 95;
  Recorder rec({false});
  CHECK_TRUE(rec.start(config).is_ok());
  auto img = std::make_unique<ImageRecord>();
  for (int f = 0; f < kFrames; ++f) {
    img->stamp_ns = f * 33'000'000;
    for (int r = 0; r < kHeight; ++r)
      for (int c = 0; c < kWidth; ++c)
        for (int ch = 0; ch < 3; ++ch) img->rgb[(r * kWidth + c) * 3 + ch] = pixel(f, r, c, ch);
    CHECK_TRUE(rec.sink().offer_image(0, *img));
    ControlRecord cr;
    cr.stamp_ns = img->stamp_ns;
    CHECK_TRUE(rec.sink().offer(cr));
  }
  CHECK_TRUE(rec.stop().is_ok());

  CHECK_EQUAL(1, ace::recorder::test::int_attribute(path, "compress"));
  EpisodeReport report;
  CHECK_TRUE(inspect_episode(path, report).is_ok());
  CHECK_TRUE(report.errors.empty());

  const std::vector<std::uint8_t> bytes = read_row(path, "/observations/images/wrist", 3);
  CHECK_TRUE(kCodecsWarm);
  CHECK_TRUE(bytes.size() > 100);
  CHECK_TRUE(bytes.size() < kWidth * kHeight * 3);  // actually compressed
  const cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_COLOR);
  CHECK_EQUAL(kHeight, decoded.rows);
  CHECK_EQUAL(kWidth, decoded.cols);
  int worst = 0;
  for (int r = 0; r < kHeight; ++r)
    for (int c = 0; c < kWidth; ++c)
      for (int ch = 0; ch < 3; ++ch)
        worst = std::max(worst, std::abs(decoded.at<cv::Vec3b>(r, c)[ch] - pixel(3, r, c, ch)));
  CHECK_TRUE(worst <= 8);  // quality 95 on a smooth image; channel order preserved
}

TEST(JpegFrames, AnInvalidQualityIsRefused) {
  ace::recorder::test::TempDir dir;
  auto config = ace::recorder::test::small_config(dir.file("q.hdf5"));
  config.jpeg_quality = 101;
  Recorder rec({false});
  const ace::Status s = rec.start(config);
  CHECK_TRUE(s.message().find("jpeg_quality") != std::string::npos);
}
#endif
