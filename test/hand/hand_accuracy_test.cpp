// Accuracy against the real MediaPipe Hands: every frame of the reference video through the
// tracker (video mode, full models, ACE's settings) compared with the landmarks that
// MediaPipe JS computed in Chromium (scripts/mediapipe-oracle), stored as
// test/fixtures/hand/human_hand_video_full.csv. Goals from the hand-tracking issue: mean image
// error <= 2 px at 1280x720, mean world error <= 5 mm, the same hand/no-hand decision on
// >= 98% of frames. Under qemu-aarch64 (ACE_EMULATED, the cross Makefile) only the first
// kAccuracyEmulatedFrames frames run, against the same goals: a full-model frame takes about a
// second there; Arm64Agreement compares the ARM64 output with the host's landmark by landmark.

#include <algorithm>
#include <string>
#include <vector>

#include "pipeline/hand/landmark_accuracy.hpp"
#include "pipeline/hand/video_frames.hpp"
#include "test/common/emulated.hpp"
#include "test/common/sanitizer.hpp"
#include "test/hand/test_data.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;

namespace {

constexpr const char* kFixture = "test/fixtures/hand/human_hand_video_full.csv";
constexpr std::size_t kAccuracyEmulatedFrames = 20;
// The options change which model runs on which frame, not how a model computes: under qemu they
// run a detection frame and five tracked ones (about 2.5 s a frame there), enough for both
// paths; the NEON kernels themselves are measured by Arm64Agreement and MediapipeModels.
constexpr std::size_t kOptionsEmulatedFrames = 6;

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

namespace {

struct Played {
  LandmarkAccuracy acc;
  int detect_and_landmarks = 0;  // frames that ran palm detection and reported a hand
  std::string summary() const {
    return std::to_string(acc.mean_px()) + " px, " + std::to_string(acc.mean_world_mm()) +
           " mm, presence " + std::to_string(acc.presence_agreement());
  }
};

// The first `frames` frames of the reference video through a full-landmark tracker with
// `options`; force_every > 0 forgets the hand on every such frame so that detection runs.
Played play(const std::string& video_path, const std::vector<ReferenceFrame>& reference,
            std::size_t frames, const HandTrackerOptions& options, std::size_t force_every) {
  Played played;
  HandTracker tracker;
  const ace::Status s = tracker.configure(ace::hand::test::model_dir(), ModelVariant::kFull,
                                          HandSide::kRight, options);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  VideoFrames video;
  CHECK(video.open(video_path).is_ok());
  HandResult result;
  for (std::size_t f = 0; f < frames; ++f) {
    if (force_every > 0 && f % force_every == 0) tracker.reset();
    CHECK(video.next());
    CHECK(tracker.process(video.frame(), reference[f].frame, result));
    played.acc.add(result, reference[f], video.frame().width, video.frame().height);
    if (result.ran_detection && result.hand_present) ++played.detect_and_landmarks;
  }
  return played;
}

// The options' tests measure accuracy, which a sanitizer build does not change: there, as under
// qemu, they run the first frames (the stock test above keeps the whole video everywhere).
bool short_run() {
  return ace::test_support::under_emulator() || ace::test_support::sanitized_build();
}

std::size_t frames_to_play(std::size_t all) {
  if (ace::test_support::under_emulator()) return kOptionsEmulatedFrames;
  return short_run() ? kAccuracyEmulatedFrames : all;
}

}  // namespace

// The lite palm detector with the full landmark model (HandTrackerOptions::detector), the
// option that shortens detection frames: detection forced on every 10th frame, so that a tenth
// of the ROIs come from the detector, against the same goals; the full detector under the same
// forcing is printed beside it (not in short runs: qemu, sanitizers).
TEST(LandmarkAccuracy, TheLiteDetectorWithFullLandmarksMeetsTheGoals) {
  const std::string video_path = ace::hand::test::tracker_video_or_skip(
      "TheLiteDetectorWithFullLandmarksMeetsTheGoals", "palm_detection_lite.tflite");
  if (video_path.empty()) return;
  std::vector<ReferenceFrame> reference;
  const ace::Status rs = load_reference_landmarks(kFixture, reference);
  CHECK_TEXT(rs.is_ok(), rs.message().c_str());
  const std::size_t frames = frames_to_play(reference.size());
  HandTrackerOptions options;
  options.detector = ModelVariant::kLite;
  const Played lite = play(video_path, reference, frames, options, 10);
  std::string summary = "lite detector: " + lite.summary();
  if (!short_run()) {
    options.detector = ModelVariant::kFull;
    summary += "; full detector: " + play(video_path, reference, frames, options, 10).summary();
  }
  UT_PRINT(summary.c_str());
  CHECK_TEXT(lite.acc.mean_px() <= 2.0, summary.c_str());
  CHECK_TEXT(lite.acc.mean_world_mm() <= 5.0, summary.c_str());
  CHECK_TEXT(lite.acc.presence_agreement() >= 0.98, summary.c_str());
}

// split_detection with the lite detector: no frame runs both models, and the landmarks of the
// frame after a detection, computed in the palm's ROI of the frame before, meet the same goals.
// Played straight through (detection only where tracking is lost) it meets all three goals; with
// detection forced on every 10th frame each of those frames reports no hand by design, so only
// the landmark goals apply there (host only, like the full detector's comparison above).
TEST(LandmarkAccuracy, SplitDetectionFramesMeetTheGoals) {
  const std::string video_path = ace::hand::test::tracker_video_or_skip(
      "SplitDetectionFramesMeetTheGoals", "palm_detection_lite.tflite");
  if (video_path.empty()) return;
  std::vector<ReferenceFrame> reference;
  const ace::Status rs = load_reference_landmarks(kFixture, reference);
  CHECK_TEXT(rs.is_ok(), rs.message().c_str());
  HandTrackerOptions options;
  options.detector = ModelVariant::kLite;
  options.split_detection = true;
  const std::size_t frames = frames_to_play(reference.size());
  const Played straight = play(video_path, reference, frames, options, 0);
  std::string summary = "straight through: " + straight.summary();
  LONGS_EQUAL(0, straight.detect_and_landmarks);
  CHECK_TEXT(straight.acc.mean_px() <= 2.0, summary.c_str());
  CHECK_TEXT(straight.acc.mean_world_mm() <= 5.0, summary.c_str());
  // The first frame only finds the palm: in a short run that one frame is 5 % of them.
  const double presence_goal = std::min(0.98, (frames - 1.0) / frames - 1e-9);
  CHECK_TEXT(straight.acc.presence_agreement() >= presence_goal, summary.c_str());
  if (!short_run()) {
    const Played forced = play(video_path, reference, reference.size(), options, 10);
    summary += "; detection every 10th frame: " + forced.summary();
    LONGS_EQUAL(0, forced.detect_and_landmarks);
    CHECK_TEXT(forced.acc.mean_px() <= 2.0, summary.c_str());
    CHECK_TEXT(forced.acc.mean_world_mm() <= 5.0, summary.c_str());
  }
  UT_PRINT(summary.c_str());
}
