// The hand keys of a run configuration: a video or a V4L2 camera per exoskeleton arm, the
// legacy single hand.video, the tracker's model and threads, and errors that name the key, the
// file, the line and the accepted values.

#include <string>

#include "app/run/run_config.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;

namespace {

app::RunConfig parsed(const std::string& text) {
  app::RunConfig c = app::default_run_config();
  const Status s = app::parse_run_config(text, "hands.yaml", c);
  if (!s) FAIL(s.message().c_str());
  return c;
}

std::string hand_error(const std::string& text) {
  app::RunConfig c = app::default_run_config();
  const Status s = app::parse_run_config(text, "hands.yaml", c);
  CHECK_FALSE(s.is_ok());
  return s.message();
}

}  // namespace

TEST_GROUP(HandConfig){};

TEST(HandConfig, TheLegacyVideoKeyIsTheRightArmsCamera) {
  const app::RunConfig c = parsed("hand: {source: video, video: clip.mp4}\n");
  CHECK(c.hand_source == app::HandSource::video);
  STRCMP_EQUAL("clip.mp4", c.hand_input[1].video.c_str());
  POINTERS_EQUAL(&c.hand_input[1], app::hand_input_of(c, 1));
  POINTERS_EQUAL(nullptr, app::hand_input_of(c, 0));
  CHECK(c.hand_model == app::HandModel::full);
  CHECK_EQUAL(1, c.hand_threads);
  CHECK(c.hand_precision == hand::Precision::kFp32);
}

TEST(HandConfig, WithTheRightExoArmOffTheOneVideoFeedsTheLeftArm) {
  const app::RunConfig c = parsed(
      "exo:\n  right: {enabled: false}\nmapping:\n  right: {enabled: false}\n"
      "hand: {source: video, video: clip.mp4}\n");
  POINTERS_EQUAL(&c.hand_input[1], app::hand_input_of(c, 0));
  POINTERS_EQUAL(nullptr, app::hand_input_of(c, 1));
}

TEST(HandConfig, OneVideoPerSide) {
  const app::RunConfig c =
      parsed("hand:\n  source: video\n  left: {video: left.mp4}\n  right: {video: frames/}\n");
  STRCMP_EQUAL("left.mp4", app::hand_input_of(c, 0)->video.c_str());
  STRCMP_EQUAL("frames/", app::hand_input_of(c, 1)->video.c_str());
}

TEST(HandConfig, CamerasWithTheirModesAndTheLiteModel) {
  const app::RunConfig c = parsed(
      "hand:\n  source: camera\n  model: lite\n  threads: 2\n"
      "  right: {device: /dev/video0, size: 320x180, fps: 25, format: mjpeg}\n"
      "  left: {device: /dev/video2}\n");
  CHECK(c.hand_source == app::HandSource::camera);
  CHECK(c.hand_model == app::HandModel::lite);
  CHECK_EQUAL(2, c.hand_threads);
  CHECK(parsed("hand: {precision: int8}\n").hand_precision == hand::Precision::kInt8);
  // The run's defaults bound detection frames: the lite detector, split from the landmarks.
  CHECK(c.hand_detector == app::HandModel::lite);
  CHECK(c.hand_split_detection);
  const app::RunConfig stock = parsed("hand: {detector: full, split_detection: false}\n");
  CHECK(stock.hand_detector == app::HandModel::full);
  CHECK(stock.hand_model == app::HandModel::full);
  CHECK_FALSE(stock.hand_split_detection);
  const app::HandInputSettings* r = app::hand_input_of(c, 1);
  const app::HandInputSettings* l = app::hand_input_of(c, 0);
  CHECK(r != nullptr && l != nullptr);
  STRCMP_EQUAL("/dev/video0", r->device.c_str());
  CHECK_EQUAL(320, r->width);
  CHECK_EQUAL(180, r->height);
  CHECK_EQUAL(25, r->fps);
  CHECK(r->format == camera::PixelFormat::Mjpeg);
  // The left camera keeps the defaults: 640x480, 30 fps, YUYV.
  STRCMP_EQUAL("/dev/video2", l->device.c_str());
  CHECK_EQUAL(640, l->width);
  CHECK_EQUAL(480, l->height);
  CHECK_EQUAL(30, l->fps);
  CHECK(l->format == camera::PixelFormat::Yuyv);
  STRCMP_EQUAL("/dev/video0 320x180@25 MJPEG", app::describe_hand_input(c, *r).c_str());
}

TEST(HandConfig, ACameraSourceIgnoresVideosAndAVideoSourceIgnoresDevices) {
  const std::string sides = "  left: {device: /dev/video2}\n  right: {video: clip.mp4}\n";
  const app::RunConfig cam = parsed("hand:\n  source: camera\n" + sides);
  POINTERS_EQUAL(nullptr, app::hand_input_of(cam, 1));
  CHECK(app::hand_input_of(cam, 0) != nullptr);
  const app::RunConfig vid = parsed("hand:\n  source: video\n" + sides);
  POINTERS_EQUAL(nullptr, app::hand_input_of(vid, 0));
  CHECK(app::hand_input_of(vid, 1) != nullptr);
}

TEST(HandConfig, TheCamerasExampleLoads) {
  app::RunConfig c = app::default_run_config();
  const Status s = app::load_run_config("configs/xarm7_ability-cameras.yaml", c);
  if (!s) FAIL(s.message().c_str());
  CHECK(c.hand_source == app::HandSource::camera);
  STRCMP_EQUAL("/dev/video0", app::hand_input_of(c, 1)->device.c_str());
  STRCMP_EQUAL("/dev/video2", app::hand_input_of(c, 0)->device.c_str());
}

TEST(HandConfig, ErrorsNameTheKeyTheLineAndTheAcceptedValues) {
  std::string m =
      hand_error("hand:\n  source: camera\n  right: {device: /dev/video0, size: 640by480}\n");
  STRCMP_CONTAINS("hands.yaml:3: key 'hand.right.size': '640by480': expected WIDTHxHEIGHT",
                  m.c_str());
  m = hand_error("hand:\n  source: camera\n  left:\n    device: /dev/video0\n    format: h264\n");
  STRCMP_CONTAINS("hands.yaml:5: key 'hand.left.format': 'h264' is not accepted", m.c_str());
  STRCMP_CONTAINS("yuyv, mjpeg", m.c_str());
  m = hand_error("hand:\n  source: camera\n");
  STRCMP_CONTAINS("hands.yaml:2: key 'hand.source': camera needs a device: hand.right.device",
                  m.c_str());
  m = hand_error("hand:\n  source: webcam\n");
  STRCMP_CONTAINS("scripted, video, camera, none", m.c_str());
  m = hand_error("hand:\n  model: tiny\n");
  STRCMP_CONTAINS("key 'hand.model'", m.c_str());
  STRCMP_CONTAINS("full, lite", m.c_str());
  m = hand_error("hand:\n  precision: fp8\n");
  STRCMP_CONTAINS("key 'hand.precision'", m.c_str());
  STRCMP_CONTAINS("fp32, fp16, int8", m.c_str());
  m = hand_error("hand:\n  detector: tiny\n");
  STRCMP_CONTAINS("key 'hand.detector'", m.c_str());
  STRCMP_CONTAINS("full, lite", m.c_str());
  m = hand_error("hand:\n  split_detection: sometimes\n");
  STRCMP_CONTAINS("key 'hand.split_detection'", m.c_str());
  m = hand_error("hand:\n  threads: 0\n");
  STRCMP_CONTAINS("key 'hand.threads': must be in [1, 16]", m.c_str());
  m = hand_error("hand:\n  right: {dev: /dev/video0}\n");
  STRCMP_CONTAINS("hands.yaml:2: key 'hand.right.dev': unknown key", m.c_str());
  STRCMP_CONTAINS("video, device, size, fps, format", m.c_str());
  m = hand_error("hand:\n  source: video\n  video: a.mp4\n  right: {video: b.mp4}\n");
  STRCMP_CONTAINS("key 'hand.video': give hand.video or hand.right.video, not both", m.c_str());
  m = hand_error("hand:\n  right: {fps: 0}\n");
  STRCMP_CONTAINS("key 'hand.right.fps': must be in [1, 240]", m.c_str());
}

TEST(HandConfig, ValidateCatchesAVideoSourceWithoutVideosFromTheCommandLine) {
  app::RunConfig c = app::default_run_config();
  c.hand_source = app::HandSource::video;
  const Status s = app::validate(c);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("required with hand.source video", s.message().c_str());
  c.hand_input[0].video = "left.mp4";
  CHECK(app::validate(c).is_ok());
}
