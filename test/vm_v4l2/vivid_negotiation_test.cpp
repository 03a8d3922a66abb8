// Format, size and frame-rate negotiation against the kernel's vivid driver: what the camera
// reports as applied must be what the driver holds (read back through a second handle) and
// must be one of the modes the driver enumerates.

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hal/camera/v4l2_camera.hpp"
#include "hal/camera/v4l2_probe.hpp"
#include "test/vm_v4l2/vivid_util.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::camera;
using ace::camera::test::vivid_capture_node;

namespace {

const FormatInfo* find_format(const std::vector<FormatInfo>& formats, std::uint32_t fourcc) {
  for (const FormatInfo& f : formats) {
    if (f.fourcc == fourcc) return &f;
  }
  return nullptr;
}

const FrameSizeInfo* find_size(const FormatInfo& f, int w, int h) {
  for (const FrameSizeInfo& s : f.sizes) {
    if (s.width == w && s.height == h) return &s;
  }
  return nullptr;
}

// What the driver holds, read through a handle of its own.
struct DriverState {
  v4l2_pix_format pix{};
  v4l2_fract interval{};
};

DriverState read_driver_state(const std::string& node) {
  DriverState st;
  const int fd = ::open(node.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  CHECK_TRUE(fd >= 0);
  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  CHECK_EQUAL(0, ::ioctl(fd, VIDIOC_G_FMT, &fmt));
  st.pix = fmt.fmt.pix;
  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  CHECK_EQUAL(0, ::ioctl(fd, VIDIOC_G_PARM, &parm));
  st.interval = parm.parm.capture.timeperframe;
  ::close(fd);
  return st;
}

// a/b < c/d for intervals, exactly.
bool shorter(const FrameInterval& a, const FrameInterval& b) {
  return static_cast<std::uint64_t>(a.num) * b.den < static_cast<std::uint64_t>(b.num) * a.den;
}

}  // namespace

TEST_GROUP(VividNegotiation){};

TEST(VividNegotiation, ListsTheCaptureNodeWithItsCapabilities) {
  const std::vector<VideoNode> nodes = list_video_nodes();
  bool capture = false, output = false;
  for (const VideoNode& n : nodes) {
    if (n.name == "vivid-000-vid-cap") {
      capture = true;
      STRCMP_EQUAL("vivid", n.driver.c_str());
      CHECK_TRUE(n.capture);
      CHECK_TRUE(n.error.empty());
      CHECK_TRUE(n.bus_info.find("vivid") != std::string::npos);
    }
    if (n.name == "vivid-000-vid-out") {
      output = true;
      CHECK_FALSE(n.capture);
    }
  }
  CHECK_TRUE(capture);
  CHECK_TRUE(output);
}

TEST(VividNegotiation, EnumeratesYuyvSizesAndIntervalsButNoMjpeg) {
  std::vector<FormatInfo> formats;
  CHECK_TRUE(query_formats(vivid_capture_node(), formats).is_ok());
  const FormatInfo* yuyv = find_format(formats, kFourccYuyv);
  CHECK_TRUE(yuyv != nullptr);
  CHECK_FALSE(yuyv->compressed);
  // vivid's webcam input: discrete sizes from 320x180 up, each with discrete intervals.
  const FrameSizeInfo* vga = find_size(*yuyv, 640, 480);
  CHECK_TRUE(vga != nullptr);
  CHECK_TRUE(find_size(*yuyv, 320, 180) != nullptr);
  CHECK_FALSE(vga->intervals.empty());
  CHECK_TRUE(find_format(formats, kFourccMjpeg) == nullptr);
}

TEST(VividNegotiation, AppliedFormatAndRateAreWhatTheDriverHolds) {
  const std::string node = vivid_capture_node();
  std::vector<FormatInfo> formats;
  CHECK_TRUE(query_formats(node, formats).is_ok());
  const FrameSizeInfo* vga = find_size(*find_format(formats, kFourccYuyv), 640, 480);
  CHECK_TRUE(vga != nullptr);

  V4l2Camera cam;
  CameraConfig cfg;
  cfg.device = node;
  cfg.width = 640;
  cfg.height = 480;
  cfg.fps = 30;
  const ace::Status s = cam.configure(cfg);
  CHECK_TRUE_TEXT(s.is_ok(), s.message().c_str());
  const Negotiated& n = cam.negotiated();
  const DriverState d = read_driver_state(node);
  CHECK_EQUAL(640, n.width);
  CHECK_EQUAL(480, n.height);
  CHECK_TRUE(n.format == PixelFormat::Yuyv);
  CHECK_EQUAL(d.pix.width, static_cast<std::uint32_t>(n.width));
  CHECK_EQUAL(d.pix.height, static_cast<std::uint32_t>(n.height));
  CHECK_EQUAL(d.pix.bytesperline, static_cast<std::uint32_t>(n.stride));
  CHECK_EQUAL(d.pix.sizeimage, n.frame_bytes);
  CHECK_EQUAL(640u * 2u, d.pix.bytesperline);
  CHECK_EQUAL(640u * 480u * 2u, n.frame_bytes);
  CHECK_EQUAL(d.interval.numerator, n.interval_num);
  CHECK_EQUAL(d.interval.denominator, n.interval_den);

  // The applied interval is one the driver lists for 640x480: the shortest one not shorter
  // than 1/30 s, or the shortest offered when every one is longer.
  const FrameInterval applied{n.interval_num, n.interval_den};
  bool listed = false;
  for (const FrameInterval& iv : vga->intervals) {
    listed = listed || (static_cast<std::uint64_t>(iv.num) * applied.den ==
                        static_cast<std::uint64_t>(applied.num) * iv.den);
  }
  CHECK_TRUE(listed);
  const FrameInterval wanted{1, 30};
  if (shorter(applied, wanted)) {
    for (const FrameInterval& iv : vga->intervals) CHECK_FALSE(shorter(iv, applied));
  }
  // 1/30 s is exactly applied, or the adjustment is reported.
  const bool exact = applied.num * 30u == applied.den;
  CHECK_EQUAL(exact, n.adjustments.find("frame interval") == std::string::npos);
  CHECK_TRUE(n.buffer_count >= 2);
}

TEST(VividNegotiation, ListedRatesAreAppliedExactlyAtEverySize) {
  const std::string node = vivid_capture_node();
  std::vector<FormatInfo> formats;
  CHECK_TRUE(query_formats(node, formats).is_ok());
  const FormatInfo* yuyv = find_format(formats, kFourccYuyv);
  int tried = 0;
  for (const FrameSizeInfo& size : yuyv->sizes) {
    if (size.width > 1280) continue;  // keep the mmap small in a 512 MiB guest
    for (const FrameInterval& iv : size.intervals) {
      if (iv.num != 1) continue;  // CameraConfig asks for whole frames per second
      V4l2Camera cam;
      CameraConfig cfg;
      cfg.device = node;
      cfg.width = size.width;
      cfg.height = size.height;
      cfg.fps = static_cast<int>(iv.den);
      const ace::Status s = cam.configure(cfg);
      CHECK_TRUE_TEXT(s.is_ok(), s.message().c_str());
      const Negotiated& n = cam.negotiated();
      CHECK_EQUAL(size.width, n.width);
      CHECK_EQUAL(size.height, n.height);
      CHECK_EQUAL(1u, n.interval_num);
      CHECK_EQUAL(iv.den, n.interval_den);
      CHECK_TRUE_TEXT(n.adjustments.empty(), n.adjustments.c_str());
      ++tried;
    }
  }
  CHECK_TRUE(tried >= 3);
}

TEST(VividNegotiation, AnUnlistedSizeIsAdjustedAndReported) {
  V4l2Camera cam;
  CameraConfig cfg;
  cfg.device = vivid_capture_node();
  cfg.width = 650;
  cfg.height = 470;
  cfg.fps = 25;
  const ace::Status s = cam.configure(cfg);
  CHECK_TRUE_TEXT(s.is_ok(), s.message().c_str());
  const Negotiated& n = cam.negotiated();
  const DriverState d = read_driver_state(cfg.device);
  CHECK_EQUAL(d.pix.width, static_cast<std::uint32_t>(n.width));
  CHECK_EQUAL(d.pix.height, static_cast<std::uint32_t>(n.height));
  CHECK_FALSE(n.width == 650 && n.height == 470);
  CHECK_TRUE_TEXT(n.adjustments.find("size 650x470 -> ") != std::string::npos,
                  n.adjustments.c_str());
}
