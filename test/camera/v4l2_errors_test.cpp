// V4L2 set-up errors that a host without cameras can still provoke: a missing node, a file
// that is not a V4L2 device, capability sets without capture or streaming, bad requests.

#include <linux/videodev2.h>

#include <string>

#include "hal/camera/v4l2_camera.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::camera;

namespace {

bool error_mentions(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

std::string configure_error(const char* device) {
  V4l2Camera cam;
  CameraConfig cfg;
  cfg.device = device;
  const ace::Status s = cam.configure(cfg);
  CHECK_FALSE(s.is_ok());
  CHECK_FALSE(cam.is_open());
  return s.message();
}

}  // namespace

TEST_GROUP(V4l2Errors){};

TEST(V4l2Errors, MissingDeviceNamesItAndSaysSo) {
  const std::string m = configure_error("/dev/video-does-not-exist");
  CHECK_TRUE(error_mentions(m, "/dev/video-does-not-exist"));
  CHECK_TRUE(error_mentions(m, "cannot open"));
  CHECK_TRUE(error_mentions(m, "No such file or directory"));
}

TEST(V4l2Errors, DevNullIsNotAV4l2Device) {
  const std::string m = configure_error("/dev/null");
  CHECK_TRUE(error_mentions(m, "/dev/null"));
  CHECK_TRUE(error_mentions(m, "not a V4L2 device"));
  CHECK_TRUE(error_mentions(m, "VIDIOC_QUERYCAP"));
}

TEST(V4l2Errors, RegularFileIsNotAV4l2Device) {
  const std::string m = configure_error("Makefile");
  CHECK_TRUE(error_mentions(m, "not a V4L2 device"));
}

TEST(V4l2Errors, OutputOnlyCapabilitiesAreNotACaptureDevice) {
  const ace::Status s =
      check_capabilities("/dev/video1", V4L2_CAP_VIDEO_OUTPUT | V4L2_CAP_STREAMING);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(error_mentions(s.message(), "/dev/video1 is not a video capture device"));
}

TEST(V4l2Errors, CaptureWithoutStreamingIsRefused) {
  const ace::Status s =
      check_capabilities("/dev/video0", V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_READWRITE);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(error_mentions(s.message(), "V4L2_CAP_STREAMING"));
}

TEST(V4l2Errors, CaptureWithStreamingPasses) {
  CHECK_TRUE(
      check_capabilities("/dev/video0", V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING).is_ok());
}

TEST(V4l2Errors, BadRequestsAreRefusedBeforeOpening) {
  V4l2Camera cam;
  CameraConfig cfg;
  cfg.device = "/dev/null";
  cfg.format = PixelFormat::Rgb24;
  ace::Status s = cam.configure(cfg);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(error_mentions(s.message(), "request YUYV or MJPEG"));
  cfg.format = PixelFormat::Yuyv;
  cfg.buffer_count = 1;
  s = cam.configure(cfg);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(error_mentions(s.message(), "buffer_count"));
}

TEST(V4l2Errors, UnconfiguredCameraDoesNotStream) {
  V4l2Camera cam;
  CHECK_FALSE(cam.start().is_ok());
  Frame f;
  CHECK_TRUE(cam.poll(f) == CaptureResult::NotStreaming);
  CHECK_TRUE(cam.wait(f, ace::monotonic_now()) == CaptureResult::NotStreaming);
}
