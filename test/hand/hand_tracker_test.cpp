// The tracker on real frames of the reference video (one right hand, palm to the camera, not
// mirrored, so MediaPipe labels it "Left"): palm detection on the first frame, tracking from
// the landmarks afterwards, 21 plausible landmarks, no allocation per frame.

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "firmware_like/alloc_guard.hpp"
#include "pipeline/hand/hand_tracker.hpp"
#include "pipeline/hand/video_frames.hpp"
#include "test/common/emulated.hpp"
#include "test/hand/test_data.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;
using ace::Status;
using ace::hand::test::skip_because;

namespace {

constexpr int kFrames = 45;
// Under qemu-aarch64 a full-model frame takes about two seconds: the first 12 frames there (one
// detection, then tracking), which still cover every check below.
constexpr int kEmulatedFrames = 12;

std::string model_dir() {
  const char* dir = std::getenv("ACE_MODEL_DIR");
  return dir != nullptr && *dir != '\0' ? dir : "build/models";
}

bool have_everything(const char* test, std::string& video) {
  if (!ace::hand::test::inference_available(test)) return false;
  if (ace::hand::test::model_path("palm_detection_full.tflite").empty() ||
      ace::hand::test::model_path("hand_landmark_full.tflite").empty()) {
    skip_because(test, "models absent: run scripts/fetch-models");
    return false;
  }
  std::string why;
  video = ace::hand::test::reference_video(why);
  if (video.empty()) {
    skip_because(test, why);
    return false;
  }
  return true;
}

double dist_mm(const Point3& a, const Point3& b) {
  return 1000.0 * std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                            (a.z - b.z) * (a.z - b.z));
}

void check_plausible_hand(const HandResult& r, int width, int height) {
  CHECK(r.hand_present);
  CHECK(r.presence > 0.8f);
  CHECK_TEXT(r.side_matches, "a right hand in an unmirrored image");
  CHECK(r.handedness > 0.5f);  // MediaPipe's "Left"
  for (const Point3& p : r.image) {
    CHECK(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    CHECK(p.x > 0 && p.x < width && p.y > 0 && p.y < height);
  }
  // Fingers up: every fingertip above the wrist in the image.
  for (int tip : {8, 12, 16, 20}) CHECK(r.image[tip].y < r.image[0].y);
  // Adult hand proportions in metres.
  DOUBLES_EQUAL(90, dist_mm(r.world[0], r.world[5]), 25);
  DOUBLES_EQUAL(90, dist_mm(r.world[0], r.world[9]), 25);
  CHECK(r.wrist_valid);
  DOUBLES_EQUAL(0, r.wrist[0].x, 1e-6);
  // Wrist frame keeps distances to the wrist.
  DOUBLES_EQUAL(dist_mm(r.world[0], r.world[12]), dist_mm(Point3{}, r.wrist[12]), 1e-2);
}

}  // namespace

TEST_GROUP(HandTracker) {
  std::unique_ptr<HandTracker> tracker;
  void setup() override {
    tracker = std::make_unique<HandTracker>();
  }
};

TEST(HandTracker, DetectsThenTracksTheHandInTheReferenceVideo) {
  std::string video_path;
  if (!have_everything("DetectsThenTracksTheHandInTheReferenceVideo", video_path)) return;
  const Status s = tracker->configure(model_dir(), ModelVariant::kFull, HandSide::kRight);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  VideoFrames video;
  const Status vs = video.open(video_path);
  CHECK_TEXT(vs.is_ok(), vs.message().c_str());

  HandResult r;
  int detections = 0;
  float previous_wrist_x = 0, previous_wrist_y = 0;
  const int frames = ace::test_support::under_emulator() ? kEmulatedFrames : kFrames;
  for (int i = 0; i < frames; ++i) {
    CHECK(video.next());
    const RgbImageView frame = video.frame();
    LONGS_EQUAL(1280, frame.width);
    const ace::alloc::Scope scope;
    CHECK(tracker->process(frame, 1000 + i, r));
    LONGS_EQUAL(0, scope.allocations());
    LONGS_EQUAL(1000 + i, r.capture_stamp);
    if (r.ran_detection) ++detections;
    check_plausible_hand(r, frame.width, frame.height);
    if (i == 0) {
      CHECK(r.ran_detection);
      CHECK(r.palm_score > 0.8f);
    } else {
      CHECK_FALSE(r.ran_detection);
      // The hand moves slowly: the wrist shifts by a few pixels per frame, not a jump.
      CHECK(std::hypot(r.image[0].x - previous_wrist_x, r.image[0].y - previous_wrist_y) < 40);
    }
    CHECK(tracker->tracking());
    previous_wrist_x = r.image[0].x;
    previous_wrist_y = r.image[0].y;
    // The ROI is square and holds the wrist.
    DOUBLES_EQUAL(r.roi.width, r.roi.height, 1e-3);
    CHECK(std::hypot(r.image[0].x - r.roi.cx, r.image[0].y - r.roi.cy) < r.roi.width);
  }
  LONGS_EQUAL(1, detections);

  // After reset() the next frame detects again, also without allocating.
  tracker->reset();
  CHECK(video.next());
  const ace::alloc::Scope scope;
  CHECK(tracker->process(video.frame(), 0, r));
  LONGS_EQUAL(0, scope.allocations());
  CHECK(r.ran_detection);
  check_plausible_hand(r, 1280, 720);
}

TEST(HandTracker, NoHandInABlankFrameAndTrackingIsLostWhenTheHandGoes) {
  std::string video_path;
  if (!have_everything("NoHandInABlankFrameAndTrackingIsLostWhenTheHandGoes", video_path)) return;
  CHECK(tracker->configure(model_dir(), ModelVariant::kLite, HandSide::kRight).is_ok());
  std::vector<std::uint8_t> grey(1280 * 720 * 3, 128);
  const RgbImageView blank{grey.data(), 1280, 720, 1280 * 3};
  HandResult r;
  CHECK(tracker->process(blank, 5, r));
  CHECK(r.ran_detection);
  CHECK_FALSE(r.hand_present);
  CHECK_FALSE(tracker->tracking());

  VideoFrames video;
  CHECK(video.open(video_path).is_ok());
  CHECK(video.next());
  CHECK(tracker->process(video.frame(), 6, r));
  CHECK(r.hand_present);
  CHECK(tracker->tracking());
  // The hand disappears: the tracking ROI sees grey, presence drops, tracking is lost, and the
  // frame after that runs detection again.
  CHECK(tracker->process(blank, 7, r));
  CHECK_FALSE(r.ran_detection);
  CHECK_FALSE(r.hand_present);
  CHECK_FALSE(tracker->tracking());
  CHECK(tracker->process(blank, 8, r));
  CHECK(r.ran_detection);
}

TEST(HandTracker, TheOtherSideIsNotClaimed) {
  std::string video_path;
  if (!have_everything("TheOtherSideIsNotClaimed", video_path)) return;
  CHECK(tracker->configure(model_dir(), ModelVariant::kLite, HandSide::kLeft).is_ok());
  VideoFrames video;
  CHECK(video.open(video_path).is_ok());
  CHECK(video.next());
  HandResult r;
  CHECK(tracker->process(video.frame(), 0, r));
  CHECK(r.hand_present);
  CHECK_FALSE(r.side_matches);
  // With a mirrored image the same pixels would be a left hand.
  HandTrackerOptions mirrored;
  mirrored.mirrored_image = true;
  CHECK(tracker->configure(model_dir(), ModelVariant::kLite, HandSide::kLeft, mirrored).is_ok());
  CHECK(tracker->process(video.frame(), 0, r));
  CHECK(r.side_matches);
}

TEST(HandTracker, ConfigureErrorsNameTheProblem) {
  Status s = tracker->configure("/nonexistent/models", ModelVariant::kFull, HandSide::kRight);
  CHECK_FALSE(s.is_ok());
  CHECK_TEXT(s.message().find("palm_detection_full.tflite") != std::string::npos,
             s.message().c_str());
  HandTrackerOptions bad;
  bad.min_tracking = 1.5f;
  s = tracker->configure(model_dir(), ModelVariant::kFull, HandSide::kRight, bad);
  CHECK_FALSE(s.is_ok());
  CHECK(s.message().find("confidence") != std::string::npos);
  HandResult r;
  std::vector<std::uint8_t> px(30, 0);
  CHECK_FALSE(tracker->process(RgbImageView{px.data(), 10, 1, 30}, 0, r));
  CHECK_FALSE(r.hand_present);
}
