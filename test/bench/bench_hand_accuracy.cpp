// Bench `hand_accuracy`: the tracker against the real MediaPipe Hands (JS, in Chromium) on
// every frame of the reference video, in video (tracking) mode, full models, as ACE runs it.
//   mean_px_error        mean over frames of the mean image-landmark distance, pixels of 1280x720
//   mean_world_mm_error  the same for world landmarks, millimetres
//   presence_agreement   fraction of frames with the same hand / no-hand decision
//   the same three with _int8 (and _fp16 where it runs): the landmark model's precision
//   variants (HandTrackerOptions::precision), against the same reference
// The reference numbers are test/fixtures/hand/human_hand_video_full.csv, written by
// scripts/mediapipe-oracle. Needs scripts/fetch-models and the reference video (test/data/).

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pipeline/hand/landmark_accuracy.hpp"
#include "pipeline/hand/video_frames.hpp"
#include "test/bench/bench_json.hpp"
#include "test/common/test_data.hpp"

namespace {

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : fallback;
}

int fail(const std::string& what) {
  std::fprintf(stderr, "bench_hand_accuracy: %s\n", what.c_str());
  return 1;
}

}  // namespace

int main() {
  const bool quick = env_or("ACE_BENCH_QUICK", "0") == "1";
  const std::string video_path = ace::test_support::reference_video_path();
  std::vector<ace::hand::ReferenceFrame> reference;
  if (ace::Status s = ace::hand::load_reference_landmarks(
          "test/fixtures/hand/human_hand_video_full.csv", reference);
      !s) {
    return fail(s.message());
  }
  const std::size_t frames = quick ? std::min<std::size_t>(60, reference.size()) : reference.size();
  using ace::hand::Precision;
  for (const Precision precision : {Precision::kFp32, Precision::kFp16, Precision::kInt8}) {
    const std::string name = ace::hand::precision_name(precision);
    const std::string suffix = precision == Precision::kFp32 ? "" : "_" + name;
    ace::hand::HandTracker tracker;
    ace::hand::HandTrackerOptions options;
    options.precision = precision;
    if (ace::Status s =
            tracker.configure(env_or("ACE_MODEL_DIR", "build/models"),
                              ace::hand::ModelVariant::kFull, ace::hand::HandSide::kRight, options);
        !s) {
      if (precision == Precision::kFp32) return fail(s.message() + " (run scripts/fetch-models)");
      std::printf("(info) %s not measured: %s\n", name.c_str(), s.message().c_str());
      continue;
    }
    ace::hand::VideoFrames video;
    if (ace::Status s = video.open(video_path); !s) return fail(s.message() + "");
    // int8's activation ranges come from the even frames: the odd ones are unseen.
    ace::hand::LandmarkAccuracy acc, odd;
    ace::hand::HandResult result;
    for (std::size_t i = 0; i < frames; ++i) {
      if (!video.next())
        return fail("the video ended before the reference (frame " + std::to_string(i) + ")");
      if (!tracker.process(video.frame(), static_cast<ace::Nanos>(i), result))
        return fail("inference failed");
      acc.add(result, reference[i], video.frame().width, video.frame().height);
      if (i % 2 == 1) odd.add(result, reference[i], video.frame().width, video.frame().height);
    }
    std::printf(
        "(info) %s: %d frames, %d compared, worst frame %.2f px / %.2f mm; odd frames only "
        "%.2f px / %.2f mm\n",
        name.c_str(), acc.frames, acc.compared, acc.worst_px, acc.worst_world_mm, odd.mean_px(),
        odd.mean_world_mm());
    ace::bench::emit("hand_accuracy", "mean_px_error" + suffix, acc.mean_px(), "px");
    ace::bench::emit("hand_accuracy", "mean_world_mm_error" + suffix, acc.mean_world_mm(), "mm");
    ace::bench::emit("hand_accuracy", "presence_agreement" + suffix, acc.presence_agreement(),
                     "fraction");
  }
  return 0;
}
