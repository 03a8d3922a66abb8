// The board's inference against the host's: the tracker (video mode, full models, ACE's
// settings) on the first frames of the reference video, compared landmark by landmark with
// test/fixtures/hand/host_tracker_frames.csv, which the host's build (XNNPACK's x86 kernels)
// wrote from the same frames. On the ARM64 build under qemu-aarch64 this measures XNNPACK's NEON
// kernels, which are different code from the x86 kernels the accuracy tests measure: every
// image landmark within 0.5 px (1280x720) and every world landmark within 1 mm, frame by frame,
// and the same hand/no-hand decision on every frame.
//
// Under the emulator (ACE_EMULATED, set by the cross Makefile) the test runs the first
// kAgreementEmulatedFrames frames only: a full-model frame takes one to three seconds there, the
// whole fixture several minutes of CI. On the host it runs every frame of the fixture, which also
// checks that the fixture still describes the host's output.
//
// Regenerate the fixture with the host build (docs/hand-tracking.md):
//   ACE_WRITE_HOST_FIXTURE=1 build/test/hand -sg Arm64Agreement

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pipeline/hand/hand_tracker.hpp"
#include "pipeline/hand/reference_landmarks.hpp"
#include "pipeline/hand/video_frames.hpp"
#include "test/common/emulated.hpp"
#include "test/hand/test_data.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;

namespace {

constexpr const char* kHostFixture = "test/fixtures/hand/host_tracker_frames.csv";
constexpr int kHostFixtureFrames = 120;
constexpr int kAgreementEmulatedFrames = 20;
constexpr double kAgreementMaxPx = 0.5;
constexpr double kAgreementMaxMm = 1.0;

// One fixture line in the oracle's format (reference_landmarks.hpp): image x, y normalised by
// the frame's size, z by its width (MediaPipe's convention), world landmarks in metres.
void write_fixture_line(std::FILE* out, int frame, const HandResult& r, int width, int height) {
  if (!r.hand_present) {
    std::fprintf(out, "%d,0\n", frame);
    return;
  }
  const bool left = r.handedness >= 0.5f;
  std::fprintf(out, "%d,1,%s,%.6f", frame, left ? "Left" : "Right",
               left ? r.handedness : 1.0f - r.handedness);
  for (const Point3& p : r.image)
    std::fprintf(out, ",%.6f,%.6f,%.6f", p.x / width, p.y / height, p.z / width);
  for (const Point3& p : r.world) std::fprintf(out, ",%.6f,%.6f,%.6f", p.x, p.y, p.z);
  std::fprintf(out, "\n");
}

}  // namespace

TEST_GROUP(Arm64Agreement){};

TEST(Arm64Agreement, LandmarksMatchTheHostsFrameByFrame) {
  const std::string video_path = ace::hand::test::tracker_video_or_skip(
      "LandmarksMatchTheHostsFrameByFrame", "palm_detection_full.tflite");
  if (video_path.empty()) return;
  const char* writing = std::getenv("ACE_WRITE_HOST_FIXTURE");
  const bool write = writing != nullptr && *writing == '1';

  std::vector<ReferenceFrame> host;
  if (!write) {
    const ace::Status rs = load_reference_landmarks(kHostFixture, host);
    CHECK_TEXT(rs.is_ok(), rs.message().c_str());
    LONGS_EQUAL(kHostFixtureFrames, host.size());
  }
  const int frames = write                                 ? kHostFixtureFrames
                     : ace::test_support::under_emulator() ? kAgreementEmulatedFrames
                                                           : kHostFixtureFrames;

  HandTracker tracker;
  const ace::Status s =
      tracker.configure(ace::hand::test::model_dir(), ModelVariant::kFull, HandSide::kRight);
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  VideoFrames video;
  CHECK(video.open(video_path).is_ok());
  std::FILE* out = write ? std::fopen(kHostFixture, "w") : nullptr;
  if (write) CHECK_TEXT(out != nullptr, kHostFixture);

  HandResult result;
  double worst_px = 0;
  double worst_mm = 0;
  int compared = 0;
  for (int f = 0; f < frames; ++f) {
    CHECK(video.next());
    CHECK(tracker.process(video.frame(), f, result));
    const int w = video.frame().width;
    const int h = video.frame().height;
    if (write) {
      write_fixture_line(out, f, result, w, h);
      continue;
    }
    const ReferenceFrame& ref = host[static_cast<std::size_t>(f)];
    const std::string at = "frame " + std::to_string(f);
    CHECK_EQUAL_TEXT(ref.hand, result.hand_present, at.c_str());
    if (!ref.hand) continue;
    ++compared;
    for (int i = 0; i < kHandLandmarks; ++i) {
      const Point3& mine = result.image[static_cast<std::size_t>(i)];
      const Point3& theirs = ref.image[static_cast<std::size_t>(i)];
      const double px = std::hypot(mine.x - theirs.x * w, mine.y - theirs.y * h);
      const Point3& mw = result.world[static_cast<std::size_t>(i)];
      const Point3& tw = ref.world[static_cast<std::size_t>(i)];
      const double mm =
          1000.0 * std::sqrt((mw.x - tw.x) * (mw.x - tw.x) + (mw.y - tw.y) * (mw.y - tw.y) +
                             (mw.z - tw.z) * (mw.z - tw.z));
      worst_px = std::max(worst_px, px);
      worst_mm = std::max(worst_mm, mm);
      const std::string where = at + ", landmark " + std::to_string(i) + ": " + std::to_string(px) +
                                " px, " + std::to_string(mm) + " mm";
      CHECK_TEXT(px <= kAgreementMaxPx, where.c_str());
      CHECK_TEXT(mm <= kAgreementMaxMm, where.c_str());
    }
  }
  if (write) {
    CHECK(std::fclose(out) == 0);
    return;
  }
  CHECK(compared > 0);
  const std::string summary = std::to_string(frames) + " frames, " + std::to_string(compared) +
                              " with a hand: worst " + std::to_string(worst_px) + " px, " +
                              std::to_string(worst_mm) + " mm";
  UT_PRINT(summary.c_str());
}
