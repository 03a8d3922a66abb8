// Faults against the kernel's vivid driver: a missing node, a node that is not a capture
// device, a format the device does not offer, a busy device, and the device vanishing and
// coming back (vivid's simulated USB disconnect, and unbinding the driver from the device).

#include <unistd.h>

#include <string>

#include "hal/camera/v4l2_camera.hpp"
#include "test/vm_v4l2/vivid_util.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::camera;
using ace::kNanosPerMilli;
using ace::kNanosPerSecond;
using ace::monotonic_now;
using ace::Nanos;

namespace {

bool text_mentions(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

CameraConfig small(const std::string& node) {
  CameraConfig cfg;
  cfg.device = node;
  cfg.width = 320;
  cfg.height = 180;
  cfg.fps = 25;
  cfg.reconnect_interval = 50 * kNanosPerMilli;
  return cfg;
}

// Polls (as a stage would, never blocking) until `want` or the timeout; returns the last result.
CaptureResult poll_until(V4l2Camera& cam, CaptureResult want, Nanos timeout, Frame& f) {
  const Nanos end = monotonic_now() + timeout;
  CaptureResult r = CaptureResult::None;
  while (monotonic_now() < end) {
    r = cam.poll(f);
    if (r == want) return r;
    usleep(5000);
  }
  return r;
}

}  // namespace

TEST_GROUP(VividFaults){};

TEST(VividFaults, MissingNodeIsNamed) {
  V4l2Camera cam;
  const ace::Status s = cam.configure(small("/dev/video63"));
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(text_mentions(s.message(), "/dev/video63"));
  CHECK_TRUE(text_mentions(s.message(), "No such file or directory"));
}

TEST(VividFaults, AnOutputNodeIsNotACaptureDevice) {
  V4l2Camera cam;
  const std::string node = test::vivid_output_node();
  const ace::Status s = cam.configure(small(node));
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE_TEXT(text_mentions(s.message(), (node + " is not a video capture device").c_str()),
                  s.message().c_str());
}

TEST(VividFaults, MjpegIsRefusedNamingWhatTheDeviceOffers) {
  V4l2Camera cam;
  CameraConfig cfg = small(test::vivid_capture_node());
  cfg.format = PixelFormat::Mjpeg;
  const ace::Status s = cam.configure(cfg);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE_TEXT(text_mentions(s.message(), "does not offer MJPEG"), s.message().c_str());
  CHECK_TRUE_TEXT(text_mentions(s.message(), "it offers: YUYV"), s.message().c_str());
  CHECK_FALSE(cam.is_open());
}

TEST(VividFaults, ASecondUserOfAStreamingDeviceIsToldItIsBusy) {
  const std::string node = test::vivid_capture_node();
  V4l2Camera first, second;
  CHECK_TRUE(first.configure(small(node)).is_ok());
  CHECK_TRUE(first.start().is_ok());
  const ace::Status s = second.configure(small(node));
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE_TEXT(text_mentions(s.message(), "Device or resource busy"), s.message().c_str());
  CHECK_TRUE_TEXT(text_mentions(s.message(), "another program is streaming"), s.message().c_str());
  // The first one is unaffected.
  Frame f;
  CHECK_TRUE(first.wait(f, monotonic_now() + 2 * kNanosPerSecond) == CaptureResult::Frame);
  first.close();
  CHECK_TRUE(second.configure(small(node)).is_ok());
}

TEST(VividFaults, SimulatedUnplugIsReportedAndTheCameraReconnects) {
  const std::string node = test::vivid_capture_node();
  V4l2Camera cam;
  CHECK_TRUE(cam.configure(small(node)).is_ok());
  CHECK_TRUE(cam.start().is_ok());
  Frame f;
  CHECK_TRUE(cam.wait(f, monotonic_now() + 2 * kNanosPerSecond) == CaptureResult::Frame);
  // vivid's "Disconnect" button acts as a USB unplug: the node fails every call until its last
  // user closes it, and then it comes back.
  const std::string err = test::set_control_by_name(node, "Disconnect", 0);
  CHECK_TRUE_TEXT(err.empty(), err.c_str());
  CHECK_TRUE(poll_until(cam, CaptureResult::Disconnected, 3 * kNanosPerSecond, f) ==
             CaptureResult::Disconnected);
  // The buffers are unmapped with the lost device: the view of the last frame is emptied.
  CHECK_TRUE(f.data == nullptr);
  CHECK_TRUE(cam.last_error() == CameraError::DeviceLost ||
             cam.last_error() == CameraError::ReopenFailed);
  STRCMP_EQUAL("device lost (unplugged or driver gone)", to_string(CameraError::DeviceLost));
  CHECK_TRUE(poll_until(cam, CaptureResult::Frame, 5 * kNanosPerSecond, f) == CaptureResult::Frame);
  CHECK_EQUAL(1u, cam.reconnects());
  CHECK_TRUE(cam.last_error() == CameraError::None);
  CHECK_EQUAL(320, cam.negotiated().width);
  CHECK_TRUE(cam.wait(f, monotonic_now() + 2 * kNanosPerSecond) == CaptureResult::Frame);
}

TEST(VividFaults, UnbindingTheDriverIsALostDeviceAndRebindingReconnects) {
  const std::string node = test::vivid_capture_node();
  V4l2Camera cam;
  CHECK_TRUE(cam.configure(small(node)).is_ok());
  CHECK_TRUE(cam.start().is_ok());
  Frame f;
  CHECK_TRUE(cam.wait(f, monotonic_now() + 2 * kNanosPerSecond) == CaptureResult::Frame);

  std::string err = test::vivid_unbind();
  CHECK_TRUE_TEXT(err.empty(), err.c_str());
  CHECK_TRUE(poll_until(cam, CaptureResult::Disconnected, 3 * kNanosPerSecond, f) ==
             CaptureResult::Disconnected);
  // While the device is gone, reopen attempts fail quietly and are retried.
  usleep(200 * 1000);
  CHECK_TRUE(cam.poll(f) == CaptureResult::Disconnected);
  CHECK_TRUE(cam.last_error() == CameraError::ReopenFailed);
  CHECK_EQUAL(ENOENT, cam.last_errno());
  CHECK_FALSE(cam.is_open());

  err = test::vivid_bind();
  CHECK_TRUE_TEXT(err.empty(), err.c_str());
  const std::string again = test::wait_for_capture_node(5 * kNanosPerSecond);
  STRCMP_EQUAL(node.c_str(), again.c_str());  // the freed node number is reused
  CHECK_TRUE(poll_until(cam, CaptureResult::Frame, 5 * kNanosPerSecond, f) == CaptureResult::Frame);
  CHECK_EQUAL(1u, cam.reconnects());
  CHECK_EQUAL(320, f.width);
  CHECK_TRUE(f.timestamp_source == TimestampSource::Driver);
}
