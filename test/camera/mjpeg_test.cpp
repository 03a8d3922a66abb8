// MJPEG frames as a UVC camera sends them, made here by OpenCV's JPEG encoder (vivid offers no
// compressed format): the marker check, decoding through the frame converter against the
// source image, the Huffman tables a camera leaves out, and truncated, padded, foreign and
// wrongly sized frames.

#include <cstdint>
#include <cstdlib>
#include <vector>

#include "hal/camera/frame_converter.hpp"
#include "hal/camera/jpeg_header.hpp"
#include "hal/camera/mjpeg_decoder.hpp"

#if __has_include(<opencv2/imgcodecs.hpp>)
#define HAVE_OPENCV 1
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#endif

#include <CppUTest/TestHarness.h>

using namespace ace::camera;

namespace {

// A segment: FF, marker, then `payload` with its length field.
void segment(std::vector<std::uint8_t>& out, std::uint8_t marker,
             const std::vector<std::uint8_t>& payload) {
  const std::size_t len = payload.size() + 2;
  out.insert(out.end(), {0xFF, marker, static_cast<std::uint8_t>(len >> 8),
                         static_cast<std::uint8_t>(len & 0xFF)});
  out.insert(out.end(), payload.begin(), payload.end());
}

// A hand-made baseline image header: SOF0 of w x h with 3 components, one scan, EOI.
std::vector<std::uint8_t> tiny_jpeg(std::uint8_t sof, int w, int h, bool with_eoi = true) {
  std::vector<std::uint8_t> j = {0xFF, 0xD8};
  segment(j, 0xC0 == sof ? 0xC4 : 0xFE, {0x00});  // a DHT (or a comment) to skip
  segment(j, sof,
          {8, static_cast<std::uint8_t>(h >> 8), static_cast<std::uint8_t>(h),
           static_cast<std::uint8_t>(w >> 8), static_cast<std::uint8_t>(w), 3, 1, 0x22, 0, 2, 0x11,
           1, 3, 0x11, 1});
  segment(j, 0xDA, {3, 1, 0x00, 2, 0x11, 3, 0x11, 0, 63, 0});
  // Entropy-coded bytes with a stuffed FF 00 and a restart marker.
  j.insert(j.end(), {0x12, 0xFF, 0x00, 0x34, 0xFF, 0xD0, 0x56});
  if (with_eoi) j.insert(j.end(), {0xFF, 0xD9});
  return j;
}

#ifdef HAVE_OPENCV
// Colour blocks with a gradient: smooth enough that JPEG at quality 95 stays within a few levels.
cv::Mat test_image(int w, int h) {
  cv::Mat img(h, w, CV_8UC3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      cv::Vec3b& p = img.at<cv::Vec3b>(y, x);
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      p[2] = (x / 80 + y / 80) % 2 == 0 ? 40 : 210;
    }
  }
  return img;
}

std::vector<std::uint8_t> encode(const cv::Mat& img, bool progressive = false) {
  std::vector<std::uint8_t> out;
  std::vector<int> params = {cv::IMWRITE_JPEG_QUALITY, 95};
  if (progressive) params.insert(params.end(), {cv::IMWRITE_JPEG_PROGRESSIVE, 1});
  CHECK_TRUE(cv::imencode(".jpg", img, out, params));
  return out;
}

// Removes every DHT segment, as UVC cameras do (the decoder supplies the standard tables).
std::vector<std::uint8_t> strip_huffman_tables(const std::vector<std::uint8_t>& j) {
  std::vector<std::uint8_t> out(j.begin(), j.begin() + 2);
  std::size_t i = 2;
  while (i + 4 <= j.size() && j[i] == 0xFF && j[i + 1] != 0xDA) {
    const std::size_t len = static_cast<std::size_t>(j[i + 2]) << 8 | j[i + 3];
    if (j[i + 1] != 0xC4) out.insert(out.end(), j.begin() + i, j.begin() + i + 2 + len);
    i += 2 + len;
  }
  out.insert(out.end(), j.begin() + i, j.end());
  return out;
}

Frame mjpeg_frame(const std::vector<std::uint8_t>& j, int w, int h) {
  Frame f;
  f.format = PixelFormat::Mjpeg;
  f.width = w;
  f.height = h;
  f.data = j.data();
  f.bytes = j.size();
  f.sequence = 7;
  f.timestamp = 1234;
  return f;
}
// OpenCV creates its thread pool and codec tables on first use and keeps them: do that before
// the leak checks of the tests start.
const bool kOpenCvWarm = [] {
  const std::vector<std::uint8_t> j = encode(test_image(640, 480));
  FrameConverter conv;
  Frame out;
  return conv.configure(640, 480, PixelFormat::Mjpeg, PixelFormat::Rgb24).is_ok() &&
         conv.convert(mjpeg_frame(j, 640, 480), out) == ConvertResult::Ok;
}();
#endif

}  // namespace

TEST_GROUP(JpegHeader){};

TEST(JpegHeader, ReadsSizeComponentsAndScansOfAHandMadeImage) {
  const std::vector<std::uint8_t> j = tiny_jpeg(0xC0, 640, 480);
  JpegInfo info;
  CHECK_TRUE(parse_jpeg_header(j.data(), j.size(), info) == JpegCheck::Ok);
  CHECK_EQUAL(640, info.width);
  CHECK_EQUAL(480, info.height);
  CHECK_EQUAL(3, info.components);
  CHECK_EQUAL(8, info.precision);
  CHECK_EQUAL(1, info.scans);
  CHECK_TRUE(info.huffman_tables);
  CHECK_FALSE(info.progressive);
  CHECK_EQUAL(j.size(), info.end);
}

TEST(JpegHeader, RejectsWhatIsNotAWholeSupportedImage) {
  JpegInfo info;
  const std::vector<std::uint8_t> cut = tiny_jpeg(0xC0, 64, 48, false);
  CHECK_TRUE(parse_jpeg_header(cut.data(), cut.size(), info) == JpegCheck::Truncated);
  const std::vector<std::uint8_t> whole = tiny_jpeg(0xC0, 64, 48);
  for (std::size_t n = 0; n < whole.size(); ++n) {
    CHECK_FALSE(parse_jpeg_header(whole.data(), n, info) == JpegCheck::Ok);
  }
  const std::vector<std::uint8_t> arithmetic = tiny_jpeg(0xC9, 64, 48);
  CHECK_TRUE(parse_jpeg_header(arithmetic.data(), arithmetic.size(), info) ==
             JpegCheck::Unsupported);
  const std::vector<std::uint8_t> dnl = tiny_jpeg(0xC0, 64, 0);
  CHECK_TRUE(parse_jpeg_header(dnl.data(), dnl.size(), info) == JpegCheck::Unsupported);
  const std::uint8_t png[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  CHECK_TRUE(parse_jpeg_header(png, sizeof png, info) == JpegCheck::NoSoi);
  CHECK_TRUE(parse_jpeg_header(nullptr, 0, info) == JpegCheck::NoSoi);
  const std::uint8_t short_len[] = {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x01, 0xFF, 0xD9};
  CHECK_TRUE(parse_jpeg_header(short_len, sizeof short_len, info) == JpegCheck::BadSegment);
  const std::uint8_t no_frame[] = {0xFF, 0xD8, 0xFF, 0xD9};
  CHECK_TRUE(parse_jpeg_header(no_frame, sizeof no_frame, info) == JpegCheck::NoFrameHeader);
  std::vector<std::uint8_t> bad_sof = tiny_jpeg(0xC0, 64, 48);
  bad_sof[2 + 5 + 4 + 5] = 2;  // component count 2
  CHECK_TRUE(parse_jpeg_header(bad_sof.data(), bad_sof.size(), info) == JpegCheck::BadFrameHeader);
  STRCMP_EQUAL("truncated JPEG image", to_string(JpegCheck::Truncated));
}

#ifdef HAVE_OPENCV

TEST_GROUP(Mjpeg){};

TEST(Mjpeg, EncodedFrameHeaderMatchesTheImage) {
  CHECK_TRUE(kOpenCvWarm);
  const std::vector<std::uint8_t> j = encode(test_image(640, 480));
  JpegInfo info;
  CHECK_TRUE(parse_jpeg_header(j.data(), j.size(), info) == JpegCheck::Ok);
  CHECK_EQUAL(640, info.width);
  CHECK_EQUAL(480, info.height);
  CHECK_EQUAL(3, info.components);
  CHECK_TRUE(info.huffman_tables);
  CHECK_EQUAL(1, info.scans);
  CHECK_EQUAL(j.size(), info.end);
  const std::vector<std::uint8_t> p = encode(test_image(640, 480), true);
  CHECK_TRUE(parse_jpeg_header(p.data(), p.size(), info) == JpegCheck::Ok);
  CHECK_TRUE(info.progressive);
  CHECK_TRUE(info.scans > 1);
}

TEST(Mjpeg, DecodesToTheSourceImageInRgbOrder) {
  const cv::Mat img = test_image(640, 480);
  const std::vector<std::uint8_t> j = encode(img);
  FrameConverter conv;
  CHECK_TRUE(conv.configure(640, 480, PixelFormat::Mjpeg, PixelFormat::Rgb24).is_ok());
  Frame out;
  CHECK_TRUE(conv.convert(mjpeg_frame(j, 640, 480), out) == ConvertResult::Ok);
  CHECK_TRUE(out.format == PixelFormat::Rgb24);
  CHECK_EQUAL(7u, out.sequence);
  CHECK_EQUAL(1234, out.timestamp);
  double err = 0;
  int worst = 0;
  for (int y = 0; y < 480; ++y) {
    for (int x = 0; x < 640; ++x) {
      const cv::Vec3b& bgr = img.at<cv::Vec3b>(y, x);
      const std::uint8_t* rgb = out.data + y * out.stride + x * 3;
      for (int c = 0; c < 3; ++c) {
        const int d = std::abs(rgb[c] - bgr[2 - c]);
        err += d;
        worst = d > worst ? d : worst;
      }
    }
  }
  err /= 640.0 * 480.0 * 3.0;
  CHECK_TRUE_TEXT(err < 2.0, std::to_string(err).c_str());
  // Away from the block edges every pixel is close (JPEG rings only at edges).
  const std::uint8_t* mid = out.data + 40 * out.stride + 40 * 3;  // block (0,0): red 40
  CHECK_TRUE(std::abs(mid[0] - 40) <= 6);
  CHECK_TRUE(worst < 80);
}

TEST(Mjpeg, AFrameWithoutHuffmanTablesDecodesAsWithThem) {
  const std::vector<std::uint8_t> full = encode(test_image(320, 240));
  const std::vector<std::uint8_t> uvc = strip_huffman_tables(full);
  CHECK_TRUE(uvc.size() < full.size());
  JpegInfo info;
  CHECK_TRUE(parse_jpeg_header(uvc.data(), uvc.size(), info) == JpegCheck::Ok);
  CHECK_FALSE(info.huffman_tables);
  FrameConverter a, b;
  CHECK_TRUE(a.configure(320, 240, PixelFormat::Mjpeg, PixelFormat::Bgr24).is_ok());
  CHECK_TRUE(b.configure(320, 240, PixelFormat::Mjpeg, PixelFormat::Bgr24).is_ok());
  Frame fa, fb;
  CHECK_TRUE(a.convert(mjpeg_frame(full, 320, 240), fa) == ConvertResult::Ok);
  CHECK_TRUE(b.convert(mjpeg_frame(uvc, 320, 240), fb) == ConvertResult::Ok);
  CHECK_EQUAL(fa.bytes, fb.bytes);
  MEMCMP_EQUAL(fa.data, fb.data, fa.bytes);
}

TEST(Mjpeg, PaddingAfterTheImageIsIgnored) {
  std::vector<std::uint8_t> j = encode(test_image(320, 240));
  const std::size_t size = j.size();
  j.resize(size + 4096, 0);
  MjpegDecoder dec;
  CHECK_TRUE(dec.open(320, 240).is_ok());
  std::vector<std::uint8_t> out(320 * 240 * 3);
  CHECK_TRUE(dec.decode(j.data(), j.size(), {out.data(), out.size(), 320 * 3}, true) ==
             DecodeResult::Ok);
  JpegInfo info;
  CHECK_TRUE(parse_jpeg_header(j.data(), j.size(), info) == JpegCheck::Ok);
  CHECK_EQUAL(size, info.end);
}

TEST(Mjpeg, TruncatedForeignAndWronglySizedFramesAreRejected) {
  const std::vector<std::uint8_t> j = encode(test_image(320, 240));
  MjpegDecoder dec;
  CHECK_TRUE(dec.open(320, 240).is_ok());
  std::vector<std::uint8_t> out(320 * 240 * 3);
  const MutablePlaneView dst{out.data(), out.size(), 320 * 3};
  CHECK_TRUE(dec.decode(j.data(), j.size() * 6 / 10, dst, false) == DecodeResult::Corrupt);
  CHECK_TRUE(dec.last_check() == JpegCheck::Truncated);
  std::vector<std::uint8_t> garbage(5000, 0x5A);
  CHECK_TRUE(dec.decode(garbage.data(), garbage.size(), dst, false) == DecodeResult::Corrupt);
  CHECK_TRUE(dec.last_check() == JpegCheck::NoSoi);
  const std::vector<std::uint8_t> big = encode(test_image(640, 480));
  CHECK_TRUE(dec.decode(big.data(), big.size(), dst, false) == DecodeResult::WrongSize);
  FrameConverter conv;
  CHECK_TRUE(conv.configure(320, 240, PixelFormat::Mjpeg, PixelFormat::Rgb24).is_ok());
  Frame f;
  CHECK_TRUE(conv.convert(mjpeg_frame(big, 320, 240), f) == ConvertResult::WrongInput);
  CHECK_TRUE(conv.convert(mjpeg_frame(garbage, 320, 240), f) == ConvertResult::Corrupt);
  // A good frame after the bad ones decodes.
  CHECK_TRUE(conv.convert(mjpeg_frame(j, 320, 240), f) == ConvertResult::Ok);
}

#endif
