// `ace run --video`: the hand stage fed by the real reference hand video through the feeder's
// ring and the hand tracker, alone (step by step) and inside the whole pipeline.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <stdlib.h>

#include "app/run/hand_stage.hpp"
#include "app/run/pipeline.hpp"
#include "firmware_like/alloc_guard.hpp"
#include "pipeline/hand/interpreter.hpp"
#include "test/app/reference_video.hpp"
#include "test/app/run_child.hpp"
#include "test/common/sanitizer.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace ace;
using ace::app_test::model_dir;
using ace::app_test::reference_video;
using ace::app_test::video_run_possible;

namespace {

using ace::app_test::sleep_ms;

double distance(const hand::Point3& a, const hand::Point3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                   (a.z - b.z) * (a.z - b.z));
}

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ma += a[i] / n;
    mb += b[i] / n;
  }
  double sab = 0, saa = 0, sbb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : 0.0;
}

app::HandStageConfig video_hand() {
  app::HandStageConfig h;
  h.name = "hand_right";
  h.source = app::HandSource::video;
  h.effector = app::EndEffector::ability_hand;
  h.input.video = reference_video();
  h.model_dir = model_dir();
  h.tracked_side = hand::HandSide::kRight;
  return h;
}

}  // namespace

TEST_GROUP(VideoHand){
    // The feeder's decoder (OpenCV, FFmpeg) allocates on its own thread while CppUTest switches
    // its per-test accounting; the stage's steps are checked with an allocation scope instead.
    void setup() override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(VideoHand, MissingModelsNameTheFetchScript) {
  app::HandStageConfig h = video_hand();
  h.model_dir = "/nonexistent/models";
  app::HandChannel channel;
  auto telemetry = std::make_unique<app::LatencyTelemetry>();
  app::HandStage stage(h, channel, *telemetry);
  const Status s = stage.configure();
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("scripts/fetch-models", s.message().c_str());
}

TEST(VideoHand, FramesLargerThanTheRingAreRefusedAtConfigure) {
  if (!video_run_possible("FramesLargerThanTheRingAreRefusedAtConfigure")) return;
  app::FrameFeeder feeder;
  app::FrameFeederConfig c;
  c.path = reference_video();
  c.max_width = 640;
  c.max_height = 480;
  const Status s = feeder.configure(c);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("1280x720, larger than the frame ring's 640x480", s.message().c_str());
}

TEST(VideoHand, StageStepsPublishTheTrackedKeypointsRetargeted) {
  if (!video_run_possible("StageStepsPublishTheTrackedKeypointsRetargeted")) return;
  app::HandChannel channel;
  auto telemetry = std::make_unique<app::LatencyTelemetry>();
  app::HandStage stage(video_hand(), channel, *telemetry);
  const Status c = stage.configure();
  if (!c) FAIL(c.message().c_str());
  LONGS_EQUAL(1280, stage.feeder()->width());
  DOUBLES_EQUAL(1.0 / 30.0, stage.feeder()->native_period_s(), 1e-4);
  int index_joint = -1;
  for (int j = 0; j < stage.joint_count(); ++j) {
    if (stage.retargeter()->joint_name(j) == "index_q1") index_joint = j;
  }
  CHECK(index_joint >= 0);
  CHECK(stage.activate().is_ok());

  // About 1.3 s of video at its native rate, stepped as the vision loop would.
  std::vector<double> tip_distance, index_opening;
  std::uint64_t allocations = 0;
  CycleInfo cycle;
  cycle.period = 33 * kNanosPerMilli;
  const Nanos give_up = monotonic_now() + 10 * kNanosPerSecond;
  while (stage.tracking().frames < 40 && monotonic_now() < give_up) {
    sleep_ms(5);
    cycle.start = monotonic_now();
    cycle.deadline = cycle.start;
    const std::uint64_t frames = stage.tracking().frames;
    {
      alloc::Scope scope;
      stage.step(cycle);
      allocations += scope.allocations();
    }
    app::HandMsg m;
    if (stage.tracking().frames == frames) {
      CHECK_FALSE(channel.read_new(m));  // no new frame: nothing published
      continue;
    }
    CHECK(channel.read_new(m));
    const hand::HandResult& r = stage.last_result();
    CHECK_EQUAL(r.capture_stamp, m.header.stamp_ns);
    CHECK(m.payload.processed >= m.header.stamp_ns);
    if (!m.payload.present) continue;
    // The message carries the tracker's wrist-frame keypoints ...
    for (std::size_t i = 0; i < r.wrist.size(); ++i) {
      DOUBLES_EQUAL(r.wrist[i].x, m.payload.keypoints[i][0], 0.0);
      DOUBLES_EQUAL(r.wrist[i].y, m.payload.keypoints[i][1], 0.0);
      DOUBLES_EQUAL(r.wrist[i].z, m.payload.keypoints[i][2], 0.0);
    }
    // ... and their retargeting: the index finger's opening follows its tip's distance from
    // the wrist (curling the finger closes the joint).
    LONGS_EQUAL(6, m.payload.joint_count);
    tip_distance.push_back(distance(r.wrist[8], r.wrist[0]));
    index_opening.push_back(m.payload.joints[static_cast<std::size_t>(index_joint)]);
  }
  stage.deactivate();
  const app::FrameFeederCounters rc = stage.feeder()->counters();
  stage.shutdown();

  LONGS_EQUAL(0, allocations);
  CHECK(tip_distance.size() >= 30);
  const auto [lo, hi] = std::minmax_element(index_opening.begin(), index_opening.end());
  CHECK(*hi - *lo > 0.1);  // the fingers move in these frames
  CHECK(correlation(tip_distance, index_opening) > 0.5);
  LONGS_EQUAL(0, rc.dropped);
  CHECK(rc.offered >= 40);
  CHECK_FALSE(rc.failed);
  CHECK(stage.tracking().with_hand >= 30);
}

TEST(VideoHand, FramesWithoutAHandPublishHandAbsent) {
  if (!video_run_possible("FramesWithoutAHandPublishHandAbsent")) return;
  // A folder of grey images (played at 30 fps) stands in for a camera that lost the hand.
  char dir[] = "/tmp/ace_nohand_XXXXXX";
  CHECK(mkdtemp(dir) != nullptr);
  const std::string make =
      std::string("ffmpeg -nostdin -v error -f lavfi -i color=gray:s=320x240 ") + "-frames:v 6 " +
      dir + "/f%02d.png 2>/dev/null";
  if (std::system(make.c_str()) != 0) {
    ace::test_support::report_skip("ffmpeg cannot write the images");
    return;
  }
  app::HandStageConfig h = video_hand();
  h.input.video = dir;
  app::HandChannel channel;
  auto telemetry = std::make_unique<app::LatencyTelemetry>();
  app::HandStage stage(h, channel, *telemetry);
  const Status c = stage.configure();
  if (!c) FAIL(c.message().c_str());
  CHECK(stage.activate().is_ok());
  CycleInfo cycle;
  cycle.period = 33 * kNanosPerMilli;
  int published = 0, present = 0;
  const Nanos give_up = monotonic_now() + 5 * kNanosPerSecond;
  while (published < 4 && monotonic_now() < give_up) {
    sleep_ms(5);
    cycle.start = cycle.deadline = monotonic_now();
    stage.step(cycle);
    app::HandMsg m;
    if (channel.read_new(m)) {
      ++published;
      present += m.payload.present ? 1 : 0;
    }
  }
  stage.shutdown();
  (void)std::system((std::string("rm -rf ") + dir).c_str());
  LONGS_EQUAL(4, published);  // a message per frame, so the control loop sees the loss at once
  LONGS_EQUAL(0, present);
  LONGS_EQUAL(0, stage.tracking().with_hand);
  CHECK(stage.tracking().detections >= 4);  // no hand tracked: palm detection on every frame
}

// hand.precision reaches each camera's tracker: int8 with custom models is refused by the tracker
// itself (its calibration fits only the stock models), so the message proves the path.
TEST(VideoHand, TheHandPrecisionReachesTheTracker) {
  if (!video_run_possible("TheHandPrecisionReachesTheTracker")) return;
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.telemetry_file.clear();
  c.hand_source = app::HandSource::video;
  c.hand_input[1].video = reference_video();
  c.model_dir = model_dir();
  c.hand_precision = hand::Precision::kInt8;
  c.hand_custom_models = true;
  auto p = std::make_unique<app::Pipeline>();
  const Status b = p->build(c);
  if (!b) FAIL(b.message().c_str());
  CHECK(p->hand_stage(1)->settings().precision == hand::Precision::kInt8);
  const Status s = p->start();
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("hand_right", s.message().c_str());
  STRCMP_CONTAINS("int8 runs only the verified stock models", s.message().c_str());
}

// Left out under TSan: the whole pipeline with two-model inference then tracks too few frames in
// the test's two seconds to judge; the stage tests above run the feeder and tracker under it.
#ifndef ACE_TEST_UNDER_TSAN
TEST(VideoHand, RunDrivesTheRobotHandFromTheVideo) {
  if (!video_run_possible("RunDrivesTheRobotHandFromTheVideo")) return;
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.command_rate_hz = 1000.0;
  c.mapping.hold_cycles = 50;
  c.mapping.ramp_cycles = 50;
  c.telemetry_file.clear();
  c.hand_source = app::HandSource::video;
  c.hand_input[1].video = reference_video();
  c.model_dir = model_dir();
  auto p = std::make_unique<app::Pipeline>();
  const Status b = p->build(c);
  if (!b) FAIL(b.message().c_str());
  CHECK(p->hand_stage(0) == nullptr);  // one video, one camera: the right arm's
  CHECK(p->hand_stage(1) != nullptr);
  const Status s = p->start();
  if (!s) FAIL(s.message().c_str());
  p->request_start();

  // The right robot hand's targets, sampled every 100 ms over about 2 s.
  const app::LoggedBackend& sim = *p->sim_arm(1);
  std::vector<double> index_target;
  for (int i = 0; i < 20; ++i) {
    sleep_ms(100);
    if (sim.commands() > 0 && p->motion().started()) {
      index_target.push_back(sim.recent(0).command.hand[2]);
    }
  }
  p->stop();

  CHECK(index_target.size() >= 15);
  const auto [lo, hi] = std::minmax_element(index_target.begin(), index_target.end());
  CHECK(*hi - *lo > 0.05);  // the video's fingers move the robot's
  const app::HandTrackingCounters& t = p->hand_stage(1)->tracking();
  // Well below the video's 60 frames in 2 s: sanitizer builds track several times slower.
  CHECK(t.frames >= 10);
  CHECK(t.with_hand >= t.frames * 9 / 10);
  const TimingStats& cam = p->telemetry()[app::Latency::camera_to_hand_command].stats();
  CHECK(cam.count() >= 5);
  CHECK(cam.percentile(0.5) > 0);
  // Stamped with the capture time, not the start of the video or another clock: well under the
  // run's length (the tracker's speed is a benchmark's business, not this test's).
  CHECK(cam.percentile(0.5) < 2 * kNanosPerSecond);
  LONGS_EQUAL(0, p->allocations_after_start());
  LONGS_EQUAL(0, p->ring_drops());
  LONGS_EQUAL(0, p->hand_stage(1)->feeder()->counters().dropped);
}
#endif
