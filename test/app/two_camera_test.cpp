// `ace run` with one camera per exoskeleton arm: each arm's hand stage gets its own feeder.
// The right arm watches the reference hand video; the left arm an image folder of the same
// frames mirrored, which shows a left hand. Each camera is tracked on its own vision loop (a
// stalled one drops its own frames and never holds up the other), each drives its own robot
// hand, and the loops allocate nothing. Also: a camera device that is not there stops
// the start with a message that names the arm and the device.

#if __has_include(<opencv2/videoio.hpp>) && __has_include(<opencv2/imgcodecs.hpp>)
#include <chrono>
#include <memory>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <string>
#include <thread>

#include "app/run/pipeline.hpp"
#include "test/app/reference_video.hpp"
#include "test/recorder/temp_dir.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace ace;
using ace::app_test::model_dir;
using ace::app_test::reference_video;
using ace::app_test::video_run_possible;

namespace {

// The first `count` frames of `video`, mirrored left to right and halved, as JPEG files.
int write_mirrored_frames(const std::string& video, const recorder::test::TempDir& dir, int count) {
  cv::VideoCapture in(video);
  cv::Mat frame, flipped, small;
  int written = 0;
  while (written < count && in.read(frame)) {
    cv::flip(frame, flipped, 1);
    cv::resize(flipped, small, cv::Size(frame.cols / 2, frame.rows / 2));
    char name[32];
    std::snprintf(name, sizeof name, "frame_%03d.jpg", written);
    if (!cv::imwrite(dir.file(name), small)) break;
    ++written;
  }
  return written;
}

// Holds its loop up for `stall` every cycle: a tracker far slower than its camera.
class StallStage final : public Stage {
 public:
  explicit StallStage(std::chrono::milliseconds stall) : stall_(stall) {}
  const char* name() const noexcept override { return "stall"; }
  void step(const CycleInfo&) noexcept override { std::this_thread::sleep_for(stall_); }

 private:
  std::chrono::milliseconds stall_;
};

app::RunConfig two_camera_config() {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.command_rate_hz = 1000.0;
  c.mapping.hold_cycles = 50;
  c.mapping.ramp_cycles = 50;
  c.telemetry_file.clear();
  c.model_dir = model_dir();
  return c;
}

}  // namespace

TEST_GROUP(TwoCameras){
    // The feeders' decoders (OpenCV, FFmpeg) allocate on their own threads while CppUTest
    // switches its per-test accounting; the loops count their own allocations instead.
    void setup() override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(TwoCameras, EachArmTracksItsOwnVideo) {
  if (!video_run_possible("TwoCameras.EachArmTracksItsOwnVideo")) return;
  recorder::test::TempDir dir;
  CHECK_EQUAL(45, write_mirrored_frames(reference_video(), dir, 45));
  app::RunConfig c = two_camera_config();
  c.hand_source = app::HandSource::video;
  c.hand_input[1].video = reference_video();
  c.hand_input[0].video = dir.file("");
  auto p = std::make_unique<app::Pipeline>();
  const Status b = p->build(c);
  if (!b) FAIL(b.message().c_str());
  CHECK(p->hand_stage(0) != nullptr);
  CHECK(p->hand_stage(1) != nullptr);
  const Status s = p->start();
  if (!s) FAIL(s.message().c_str());
  // Two feeders of their own, each with its source's frame size.
  CHECK(p->hand_stage(0)->feeder() != p->hand_stage(1)->feeder());
  LONGS_EQUAL(640, p->hand_stage(0)->feeder()->width());
  LONGS_EQUAL(1280, p->hand_stage(1)->feeder()->width());
  p->request_start();
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  p->stop();

  for (int side = 0; side < 2; ++side) {
    const app::HandTrackingCounters& t = p->hand_stage(side)->tracking();
    const app::FrameFeederCounters f = p->hand_stage(side)->feeder()->counters();
    // Each stage tracked frames of its own camera; the hand is in (nearly) every frame, and the
    // mirrored frames show a left hand, which the left arm's tracker accepts.
    CHECK_TEXT(t.frames >= 5, side == 0 ? "left" : "right");
    CHECK_TEXT(t.with_hand >= t.frames * 3 / 4, side == 0 ? "left" : "right");
    CHECK_FALSE(f.failed);
    CHECK(f.offered >= t.frames);
  }
  // Each robot hand got commands from its own camera's hand.
  CHECK(p->sim_arm(0)->commands() > 0);
  CHECK(p->sim_arm(1)->commands() > 0);
  LONGS_EQUAL(0, p->allocations_after_start());
}

TEST(TwoCameras, AStalledCameraLoopNeverHoldsUpTheOther) {
  if (!video_run_possible("TwoCameras.AStalledCameraLoopNeverHoldsUpTheOther")) return;
  app::RunConfig c = two_camera_config();
  c.hand_source = app::HandSource::video;
  c.hand_input[0].video = reference_video();
  c.hand_input[1].video = reference_video();
  auto p = std::make_unique<app::Pipeline>();
  const Status b = p->build(c);
  if (!b) FAIL(b.message().c_str());
  // One loop, on its own thread, per camera.
  CHECK(p->vision_loop(0) != nullptr && p->vision_loop(1) != nullptr);
  CHECK(p->vision_loop(0) != p->vision_loop(1));
  STRCMP_EQUAL("vision_left", p->vision_loop(0)->config().name);
  STRCMP_EQUAL("vision_right", p->vision_loop(1)->config().name);
  // The left loop is held up 400 ms every cycle: at most 8 of its cycles fit in the run.
  StallStage stall(std::chrono::milliseconds(400));
  CHECK(p->vision_loop(0)->add(stall).is_ok());
  const Status s = p->start();
  if (!s) FAIL(s.message().c_str());
  p->request_start();
  std::this_thread::sleep_for(std::chrono::milliseconds(3000));
  p->stop();

  const app::HandTrackingCounters& left = p->hand_stage(0)->tracking();
  const app::HandTrackingCounters& right = p->hand_stage(1)->tracking();
  const app::FrameFeederCounters left_feed = p->hand_stage(0)->feeder()->counters();
  std::printf("\n  tracked left %llu (stalled), right %llu; left frames superseded %llu\n",
              static_cast<unsigned long long>(left.frames),
              static_cast<unsigned long long>(right.frames),
              static_cast<unsigned long long>(left_feed.superseded));
  CHECK(left.frames <= 9);
  // Sharing the stalled loop, the right camera could not have been tracked more often than that
  // loop stepped (at most 9 times); on its own it keeps pace with its camera (30 fps) as far as
  // this machine's tracker allows (87 frames here, 24 under TSan).
  CHECK(right.frames >= 10);
  // The stalled camera loses its old frames, counted, newest first: never a backlog.
  CHECK(left_feed.superseded + left_feed.dropped > 0);
  CHECK(p->sim_arm(1)->commands() > 0);
  LONGS_EQUAL(0, p->allocations_after_start());
}

TEST(TwoCameras, AMissingCameraDeviceStopsTheStartWithAMessage) {
  if (!video_run_possible("TwoCameras.AMissingCameraDeviceStopsTheStart")) return;
  app::RunConfig c = two_camera_config();
  c.hand_source = app::HandSource::camera;
  c.hand_input[1].device = "/dev/ace-no-such-camera";
  auto p = std::make_unique<app::Pipeline>();
  const Status b = p->build(c);
  if (!b) FAIL(b.message().c_str());
  CHECK(p->hand_stage(0) == nullptr);  // no device for the left arm: no hand stage
  const Status s = p->start();
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("hand_right", s.message().c_str());
  STRCMP_CONTAINS("/dev/ace-no-such-camera", s.message().c_str());
}
#endif
