// Accuracy against the real MediaPipe Hands: every frame of the reference video through the
// tracker (video mode, full models, ACE's settings) compared with the landmarks that
// MediaPipe JS computed in Chromium (scripts/mediapipe-oracle), stored as
// test/fixtures/hand/human_hand_video_full.csv. Goals from the hand-tracking issue: mean image
// error <= 2 px at 1280x720, mean world error <= 5 mm, the same hand/no-hand decision on
// >= 98% of frames. Under qemu-aarch64 (ACE_EMULATED, the cross Makefile) only the first
// kAccuracyEmulatedFrames frames run, against the same goals: a full-model frame takes about a
// second there; Arm64Agreement compares the ARM64 output with the host's landmark by landmark.

#include <string>
#include <vector>

#include "pipeline/hand/landmark_accuracy.hpp"
#include "pipeline/hand/video_frames.hpp"
#include "test/common/emulated.hpp"
#include "test/hand/test_data.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;

namespace {

constexpr const char* kFixture = "test/fixtures/hand/human_hand_video_full.csv";
constexpr std::size_t kAccuracyEmulatedFrames = 20;

}  // namespace

TEST_GROUP(LandmarkAccuracy){};

TEST(LandmarkAccuracy, MetricsOfConstructedFrames) {
  ReferenceFrame ref;
  ref.hand = true;
  HandResult mine;
  mine.hand_present = true;
  for (int i = 0; i < kHandLandmarks; ++i) {
    ref.image[i] = {0.5f, 0.25f, 0};
    ref.world[i] = {0.01f, 0.02f, 0.03f};
    mine.image[i] = {640 + 3, 180 + 4, 0};   // 5 px off at 1280 x 720
    mine.world[i] = {0.01f, 0.022f, 0.03f};  // 2 mm off
  }
  LandmarkAccuracy acc;
  acc.add(mine, ref, 1280, 720);
  ReferenceFrame none;
  acc.add(mine, none, 1280, 720);  // disagreement, not compared
  HandResult nothing;
  acc.add(nothing, none, 1280, 720);  // agreement
  LONGS_EQUAL(3, acc.frames);
  LONGS_EQUAL(1, acc.compared);
  DOUBLES_EQUAL(5.0, acc.mean_px(), 1e-3);
  DOUBLES_EQUAL(2.0, acc.mean_world_mm(), 1e-3);
  DOUBLES_EQUAL(2.0 / 3.0, acc.presence_agreement(), 1e-9);
  DOUBLES_EQUAL(5.0, acc.worst_px, 1e-3);
}

TEST(LandmarkAccuracy, MatchesMediapipeOnEveryFrameOfTheReferenceVideo) {
  const std::string video_path = ace::hand::test::tracker_video_or_skip(
      "MatchesMediapipeOnEveryFrameOfTheReferenceVideo", "palm_detection_full.tflite");
  if (video_path.empty()) return;
  std::vector<ReferenceFrame> reference;
  const ace::Status rs = load_reference_landmarks(kFixture, reference);
  CHECK_TEXT(rs.is_ok(), rs.message().c_str());
  LONGS_EQUAL(621, reference.size());

  HandTracker tracker;
  const ace::Status s =
      tracker.configure(ace::hand::test::model_dir(), ModelVariant::kFull, HandSide::kRight);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  VideoFrames video;
  CHECK(video.open(video_path).is_ok());
  LandmarkAccuracy acc;
  HandResult result;
  const std::size_t frames =
      ace::test_support::under_emulator() ? kAccuracyEmulatedFrames : reference.size();
  for (std::size_t f = 0; f < frames; ++f) {
    const ReferenceFrame& ref = reference[f];
    CHECK(video.next());
    CHECK(tracker.process(video.frame(), ref.frame, result));
    acc.add(result, ref, video.frame().width, video.frame().height);
  }
  LONGS_EQUAL(frames, acc.frames);
  const std::string summary = std::to_string(acc.mean_px()) + " px, " +
                              std::to_string(acc.mean_world_mm()) + " mm, presence " +
                              std::to_string(acc.presence_agreement());
  UT_PRINT(summary.c_str());
  CHECK_TEXT(acc.mean_px() <= 2.0, summary.c_str());
  CHECK_TEXT(acc.mean_world_mm() <= 5.0, summary.c_str());
  CHECK_TEXT(acc.presence_agreement() >= 0.98, summary.c_str());
}

// The lite palm detector with the full landmark model (HandTrackerOptions::detector), the
// option that shortens detection frames: detection forced on every 10th frame, so that a tenth
// of the ROIs come from the detector, against the same goals; the full detector under the same
// forcing is printed beside it.
TEST(LandmarkAccuracy, TheLiteDetectorWithFullLandmarksMeetsTheGoals) {
  const char* test = "TheLiteDetectorWithFullLandmarksMeetsTheGoals";
  if (!ace::hand::test::inference_available(test)) return;
  if (ace::hand::test::model_path("palm_detection_lite.tflite").empty()) {
    skip_because(test, "models absent: run scripts/fetch-models");
    return;
  }
  std::string why;
  const std::string video_path = ace::hand::test::reference_video(why);
  if (video_path.empty()) {
    skip_because(test, why);
    return;
  }
  std::vector<ReferenceFrame> reference;
  const ace::Status rs = load_reference_landmarks(kFixture, reference);
  CHECK_TEXT(rs.is_ok(), rs.message().c_str());
  const char* dir = std::getenv("ACE_MODEL_DIR");
  const std::string models = dir != nullptr && *dir != '\0' ? dir : "build/models";
  const std::size_t frames =
      ace::test_support::under_emulator() ? kAccuracyEmulatedFrames : reference.size();
  std::string summary;
  LandmarkAccuracy with_lite;
  for (const ModelVariant detector : {ModelVariant::kFull, ModelVariant::kLite}) {
    HandTrackerOptions options;
    options.detector = detector;
    HandTracker tracker;
    const ace::Status s = tracker.configure(models, ModelVariant::kFull, HandSide::kRight, options);
    CHECK_TEXT(s.is_ok(), s.message().c_str());
    VideoFrames video;
    CHECK(video.open(video_path).is_ok());
    LandmarkAccuracy acc;
    HandResult result;
    for (std::size_t f = 0; f < frames; ++f) {
      if (f % 10 == 0) tracker.reset();
      CHECK(video.next());
      CHECK(tracker.process(video.frame(), reference[f].frame, result));
      acc.add(result, reference[f], video.frame().width, video.frame().height);
    }
    summary += std::string(detector == ModelVariant::kLite ? "lite" : "full") + " detector: " +
               std::to_string(acc.mean_px()) + " px, " + std::to_string(acc.mean_world_mm()) +
               " mm, presence " + std::to_string(acc.presence_agreement()) + "; ";
    if (detector == ModelVariant::kLite) with_lite = acc;
  }
  UT_PRINT(summary.c_str());
  CHECK_TEXT(with_lite.mean_px() <= 2.0, summary.c_str());
  CHECK_TEXT(with_lite.mean_world_mm() <= 5.0, summary.c_str());
  CHECK_TEXT(with_lite.presence_agreement() >= 0.98, summary.c_str());
}
