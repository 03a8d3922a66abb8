// Bench `hand_pipeline`: the whole hand tracker (warp, models, decoding, ROI) on the frames of
// the reference video, one thread unless stated.
//   tracking_frame_ms   median per-frame time while the hand is tracked (landmark model only)
//   landmark_inference_ms  the raw inference floor, in the same run: median time of the landmark
//                       model's invoke() alone (a second interpreter of the same model file) on
//                       the same ROI inputs as the tracked frames, in a pass of its own right
//                       after the tracking run
//   tracking_overhead_ratio  tracking_frame_ms / landmark_inference_ms - 1: what the warp,
//                       decoding and ROI add to the model (goal <= 0.15)
//   detection_frame_ms  median per-frame time of a frame that runs palm detection first
//                       (forced with reset() on every 10th frame)
//   detection_frame_loaded_ms  detection_frame_ms with one busy process per core at normal
//                       priority (goal <= 16)
//   detection_frame_lite_detector_ms, detection_frame_lite_detector_loaded_ms  the same with
//                       the lite palm detector and the full landmark model
//                       (HandTrackerOptions::detector), "baseline" the stock figure
//   detection_frame_split_ms, detection_frame_split_loaded_ms  the lite detector with
//                       split_detection: the frame that finds the palm runs no landmark model
//   roi_warp_ms         median time of warp_to_tensor on the tracked frames' ROIs (224 x 224),
//                       "baseline" OpenCV's warpAffine and convertTo on the same ROIs
//                       (test/bench/opencv_roi_warp.hpp), "ratio" = baseline / ours
//   video_fps           frames per second of tracker time over the whole video (decoding by
//                       ffmpeg excluded; it runs in another process)
//   tracking_frame_2t_ms, tracking_frame_lite_ms for information (first 120 frames).
//   video_frame_ms      median per-frame time over the first ACE_BENCH_JS_FRAMES (default 50)
//                       frames in video mode, with "baseline" = the same median of the real
//                       MediaPipe Hands JS solution (scripts/mediapipe-oracle --timing, headless
//                       Chromium) and "ratio" = baseline / ours (> 1: ours is faster), the way
//                       the other benches' peer ratios go. Needs /usr/bin/chromium (scripts/setup
//                       --oracle); without it the row is skipped with a message.
//   tracking_frame_fp16_ms, tracking_frame_int8_ms with world_error_fp16_mm, world_error_int8_mm
//                       the landmark model's precision variants (HandTrackerOptions::precision),
//                       full model, one thread, interleaved frame by frame with an fp32 tracker
//                       ("baseline" its median, "ratio" = baseline / variant); the error is the
//                       mean distance of the world landmarks from the fp32 tracker's on the
//                       frames where both see the hand. A variant that cannot run here (fp16 on
//                       x86 with Debian's XNNPACK) prints why instead of a row.
// --write-int8-ranges FILE regenerates pipeline/hand/int8_ranges.cpp and measures nothing.
// ACE_BENCH_QUICK=1 uses the first 60 frames and skips the JS peer. Needs scripts/fetch-models
// and the reference video (test/data/); run from the top of the checkout.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/hand/hand_tracker.hpp"
#include "pipeline/hand/roi_warp.hpp"
#include "pipeline/hand/video_frames.hpp"
#include "test/bench/ace_run_child.hpp"
#include "test/bench/bench_json.hpp"
#include "test/bench/hand_int8_calibration.hpp"
#include "test/bench/mediapipe_js_baseline.hpp"
#include "test/bench/opencv_roi_warp.hpp"
#include "test/common/test_data.hpp"

namespace {

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : fallback;
}

double now_ms() {
  return std::chrono::duration<double, std::milli>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct Run {
  std::vector<double> frame_ms;  // every frame, in order
  std::vector<double> tracking_ms;
  std::vector<double> detection_ms;
  std::vector<double> inference_ms;  // the landmark model alone, on the tracked frames' ROIs
  std::vector<double> warp_ms;       // warp_to_tensor alone on those ROIs
  std::vector<double> peer_warp_ms;  // OpenCV's warp of the same ROIs
  double peer_max_difference = 0;    // largest |ours - OpenCV's| over the tensors, grey levels
  struct TrackedRoi {
    int frame;
    ace::hand::RotatedRect roi;
  };
  std::vector<TrackedRoi> tracked_rois;  // with keep_rois: the tracked frames' ROIs
  double total_ms = 0;
  int frames = 0;
  int with_hand = 0;
  std::string error;  // why play() returned false
};

// OpenCV's warp and the tensor it writes, beside ours.
struct WarpPeer {
  ace::bench::OpenCvRoiWarp warp{ace::hand::kLandmarkInputSize};
  std::vector<float> out;
};

// Warps a tracked frame's ROI into `input` with ours and, beside it, with OpenCV's (the order
// alternating, so both see the same state of the caches); the first time, compares the two.
bool time_warps(const ace::hand::RgbImageView& image, const ace::hand::RotatedRect& roi,
                bool peer_first, std::span<float> input, WarpPeer& peer, Run& run) {
  constexpr auto border = ace::hand::Border::kReplicate;
  auto time_peer = [&] {
    if (!ace::bench::OpenCvRoiWarp::available()) return;
    const double t0 = now_ms();
    peer.warp.warp(image, roi, border, peer.out);
    run.peer_warp_ms.push_back(now_ms() - t0);
  };
  if (peer_first) time_peer();
  const double t0 = now_ms();
  if (!ace::hand::warp_to_tensor(image, roi, ace::hand::kLandmarkInputSize, border, input)) {
    return false;
  }
  run.warp_ms.push_back(now_ms() - t0);
  if (!peer_first) time_peer();
  if (ace::bench::OpenCvRoiWarp::available() && run.warp_ms.size() == 1) {
    for (std::size_t k = 0; k < input.size(); ++k) {
      run.peer_max_difference =
          std::max(run.peer_max_difference, 255.0 * std::fabs(input[k] - peer.out[k]));
    }
  }
  return true;
}

// Plays the video through a tracker; every `force_every`-th frame (0: never) first forgets the
// hand so that it runs palm detection. With `keep_rois`, the tracked frames' ROIs are kept for
// measure_floor().
bool play(const std::string& video_path, ace::hand::ModelVariant variant, int threads,
          int max_frames, int force_every, Run& run, bool keep_rois = false,
          ace::hand::HandTrackerOptions options = {}) {
  ace::hand::HandTracker tracker;
  options.threads = threads;
  const ace::Status s = tracker.configure(env_or("ACE_MODEL_DIR", "build/models"), variant,
                                          ace::hand::HandSide::kRight, options);
  if (!s) {
    run.error = s.message();
    return false;
  }
  ace::hand::VideoFrames video;
  if (const ace::Status vs = video.open(video_path); !vs) {
    std::fprintf(stderr, "bench_hand_pipeline: %s\n", vs.message().c_str());
    return false;
  }
  ace::hand::HandResult result;
  // Warm-up on the first frame (XNNPACK packs weights and touches its buffers on first use).
  if (!video.next()) return false;
  for (int i = 0; i < 3; ++i) {
    tracker.reset();
    (void)tracker.process(video.frame(), 0, result);
  }
  tracker.reset();
  int index = 0;
  do {
    if (force_every > 0 && index > 0 && index % force_every == 0) tracker.reset();
    const double t0 = now_ms();
    if (!tracker.process(video.frame(), index, result)) return false;
    const double ms = now_ms() - t0;
    run.total_ms += ms;
    run.frame_ms.push_back(ms);
    (result.ran_detection ? run.detection_ms : run.tracking_ms).push_back(ms);
    if (keep_rois && !result.ran_detection) run.tracked_rois.push_back({index, result.roi});
    run.with_hand += result.hand_present ? 1 : 0;
    ++run.frames;
    ++index;
  } while (index < max_frames && video.next());
  return true;
}

// The raw inference floor: the video again, each tracked frame's ROI warped into `floor`
// (timed beside OpenCV's warp) and its invoke() alone timed. A pass of its own after the
// tracking run, not interleaved with it: a second interpreter invoked between the tracker's
// frames evicts the tracker's weights from the caches, and slowed its model by 5 % (5.35 ->
// 5.63 ms for two interpreters taking turns, against one invoked back to back).
bool measure_floor(const std::string& video_path, ace::hand::Interpreter& floor, Run& run) {
  ace::hand::VideoFrames video;
  if (!video.open(video_path)) return false;
  WarpPeer peer;
  peer.out.resize(floor.input().size());
  int index = 0;
  std::size_t next = 0;
  while (next < run.tracked_rois.size() && video.next()) {
    if (run.tracked_rois[next].frame == index) {
      if (!time_warps(video.frame(), run.tracked_rois[next].roi, index % 2 == 1, floor.input(),
                      peer, run)) {
        return false;
      }
      const double i0 = now_ms();
      if (floor.invoke() != ace::hand::InvokeStatus::kOk) return false;
      run.inference_ms.push_back(now_ms() - i0);
      ++next;
    }
    ++index;
  }
  return !run.inference_ms.empty();
}

// The JS peer on the first frames of the video, against the same frames of `plain` (which
// also started from a fresh detection after a warm-up on frame 0).
void compare_with_mediapipe_js(const std::string& video, const Run& plain) {
  const int frames = std::atoi(env_or("ACE_BENCH_JS_FRAMES", "50").c_str());
  if (frames < 1 || frames > plain.frames) {
    std::printf("(info) MediaPipe JS baseline skipped: ACE_BENCH_JS_FRAMES must be 1..%d\n",
                plain.frames);
    return;
  }
  if (const std::string why = ace::bench::why_no_mediapipe_js(); !why.empty()) {
    std::printf("(info) MediaPipe JS baseline skipped: %s\n", why.c_str());
    return;
  }
  std::printf("(info) MediaPipe JS baseline: timing the JS solution on %d frames in Chromium\n",
              frames);
  std::fflush(stdout);
  const ace::bench::JsBaseline js = ace::bench::run_mediapipe_js(video, frames);
  if (!js.ok) {
    std::printf("(info) MediaPipe JS baseline skipped: %s\n", js.why_not.c_str());
    return;
  }
  const std::vector<double> ours(plain.frame_ms.begin(), plain.frame_ms.begin() + frames);
  const double ours_ms = ace::bench::median(ours);
  const double js_ms = ace::bench::median(js.frame_ms);
  std::printf(
      "(info) MediaPipe JS: median %.1f ms, minimum %.1f ms, first frame (detection) "
      "%.1f ms\n",
      js_ms, *std::min_element(js.frame_ms.begin(), js.frame_ms.end()), js.frame_ms[0]);
  ace::bench::emit("hand_pipeline", "video_frame_ms", ours_ms, "ms", js_ms, js_ms / ours_ms);
}

// Mean distance (mm) between two results' world landmarks.
double world_distance_mm(const ace::hand::HandResult& a, const ace::hand::HandResult& b) {
  double sum = 0;
  for (std::size_t i = 0; i < ace::hand::kHandLandmarks; ++i) {
    const double dx = a.world[i].x - b.world[i].x;
    const double dy = a.world[i].y - b.world[i].y;
    const double dz = a.world[i].z - b.world[i].z;
    sum += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return 1000.0 * sum / static_cast<double>(ace::hand::kHandLandmarks);
}

// The landmark model's precision variants against fp32 (full model, one thread): the two
// trackers take each frame in turn, the order alternating, so that both see the same load on
// these shared cores; each follows its own landmarks, as it would in use.
void compare_precisions(const std::string& video_path, int max_frames) {
  using ace::hand::Precision;
  for (const Precision p : {Precision::kFp16, Precision::kInt8}) {
    const std::string name = ace::hand::precision_name(p);
    ace::hand::HandTracker trackers[2];  // fp32, the variant
    bool configured = true;
    for (int lane = 0; lane < 2 && configured; ++lane) {
      ace::hand::HandTrackerOptions options;
      options.precision = lane == 0 ? Precision::kFp32 : p;
      const ace::Status s = trackers[lane].configure(env_or("ACE_MODEL_DIR", "build/models"),
                                                     ace::hand::ModelVariant::kFull,
                                                     ace::hand::HandSide::kRight, options);
      if (!s) {
        std::printf("(info) %s not measured: %s\n", name.c_str(), s.message().c_str());
        configured = false;
      }
    }
    ace::hand::VideoFrames video;
    if (!configured || !video.open(video_path) || !video.next()) continue;
    ace::hand::HandResult result[2];
    for (ace::hand::HandTracker& t : trackers) {
      for (int i = 0; i < 3; ++i) {
        t.reset();
        (void)t.process(video.frame(), 0, result[0]);
      }
      t.reset();
    }
    std::vector<double> tracking_ms[2];
    double error_sum = 0;
    int both = 0, index = 0;
    do {
      for (int k = 0; k < 2; ++k) {
        const int lane = (index + k) % 2;
        const double t0 = now_ms();
        (void)trackers[lane].process(video.frame(), index, result[lane]);
        const double ms = now_ms() - t0;
        if (!result[lane].ran_detection) tracking_ms[lane].push_back(ms);
      }
      if (result[0].hand_present && result[1].hand_present) {
        error_sum += world_distance_mm(result[0], result[1]);
        ++both;
      }
      ++index;
    } while (index < max_frames && video.next());
    if (tracking_ms[0].empty() || tracking_ms[1].empty() || both == 0) continue;
    const double fp32_ms = ace::bench::median(tracking_ms[0]);
    const double variant_ms = ace::bench::median(tracking_ms[1]);
    std::printf("(info) %s: %d frames, hand in both on %d; minimum %.2f ms (fp32 %.2f ms)\n",
                name.c_str(), index, both,
                *std::min_element(tracking_ms[1].begin(), tracking_ms[1].end()),
                *std::min_element(tracking_ms[0].begin(), tracking_ms[0].end()));
    ace::bench::emit("hand_pipeline", "tracking_frame_" + name + "_ms", variant_ms, "ms", fp32_ms,
                     fp32_ms / variant_ms);
    ace::bench::emit("hand_pipeline", "world_error_" + name + "_mm", error_sum / both, "mm");
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--write-int8-ranges") {
    return ace::bench::write_int8_ranges(ace::test_support::reference_video_path(),
                                         env_or("ACE_MODEL_DIR", "build/models"), argv[2])
               ? 0
               : 1;
  }
  const bool quick = env_or("ACE_BENCH_QUICK", "0") == "1";
  const std::string video = ace::test_support::reference_video_path();
  if (std::FILE* f = std::fopen(video.c_str(), "rb"); f != nullptr) {
    std::fclose(f);
  } else {
    std::fprintf(stderr, "bench_hand_pipeline: %s not found\n", video.c_str());
    return 1;
  }
  const int max_frames = quick ? 60 : 1 << 30;
  using ace::hand::ModelVariant;

  const std::string models = env_or("ACE_MODEL_DIR", "build/models");
  ace::hand::Interpreter floor;
  if (const ace::Status s = floor.load(models + "/hand_landmark_full.tflite"); !s) {
    std::fprintf(stderr, "bench_hand_pipeline: %s\n", s.message().c_str());
    return 1;
  }
  Run plain;
  if (!play(video, ModelVariant::kFull, 1, max_frames, 0, plain, true)) {
    std::fprintf(stderr, "bench_hand_pipeline: %s (run scripts/fetch-models)\n",
                 plain.error.c_str());
    return 1;
  }
  if (!measure_floor(video, floor, plain)) {
    std::fprintf(stderr, "bench_hand_pipeline: the inference floor could not be measured\n");
    return 1;
  }
  Run forced;
  if (!play(video, ModelVariant::kFull, 1, max_frames, 10, forced)) return 1;
  std::printf("(info) %d frames, hand in %d; %zu forced detections, hand in %d of the %d frames\n",
              plain.frames, plain.with_hand, forced.detection_ms.size(), forced.with_hand,
              forced.frames);
  if (plain.tracking_ms.empty() || forced.detection_ms.empty()) {
    std::fprintf(stderr, "bench_hand_pipeline: the tracker never found the hand\n");
    return 1;
  }
  // The minimum shows the undisturbed cost when other processes share the cores.
  std::printf("(info) minimum: tracking frame %.2f ms, detection frame %.2f ms\n",
              *std::min_element(plain.tracking_ms.begin(), plain.tracking_ms.end()),
              *std::min_element(forced.detection_ms.begin(), forced.detection_ms.end()));
  ace::bench::emit("hand_pipeline", "tracking_frame_ms", ace::bench::median(plain.tracking_ms),
                   "ms");
  const double tracking_ms = ace::bench::median(plain.tracking_ms);
  const double inference_ms = ace::bench::median(plain.inference_ms);
  ace::bench::emit("hand_pipeline", "landmark_inference_ms", inference_ms, "ms");
  ace::bench::emit("hand_pipeline", "tracking_overhead_ratio", tracking_ms / inference_ms - 1.0,
                   "ratio");
  ace::bench::emit("hand_pipeline", "detection_frame_ms", ace::bench::median(forced.detection_ms),
                   "ms");
  const double warp_ms = ace::bench::median(plain.warp_ms);
  if (plain.peer_warp_ms.empty()) {
    std::printf("(info) roi_warp_ms has no OpenCV peer in this build\n");
    ace::bench::emit("hand_pipeline", "roi_warp_ms", warp_ms, "ms");
  } else {
    const double peer_ms = ace::bench::median(plain.peer_warp_ms);
    std::printf("(info) ROI warp: ours and OpenCV's differ by at most %.3f grey levels\n",
                plain.peer_max_difference);
    ace::bench::emit("hand_pipeline", "roi_warp_ms", warp_ms, "ms", peer_ms, peer_ms / warp_ms);
  }
  // The options that shorten detection frames, idle and then loaded, each against the stock
  // pipeline's figure of the same phase.
  struct Shortened {
    const char* name;
    ace::hand::HandTrackerOptions options;
  };
  ace::hand::HandTrackerOptions lite_detector;
  lite_detector.detector = ModelVariant::kLite;
  ace::hand::HandTrackerOptions split = lite_detector;
  split.split_detection = true;
  const Shortened shortened[] = {{"lite_detector", lite_detector}, {"split", split}};
  for (const Shortened& option : shortened) {
    Run forced_option;
    if (play(video, ModelVariant::kFull, 1, max_frames, 10, forced_option, false, option.options) &&
        !forced_option.detection_ms.empty()) {
      const double full_ms = ace::bench::median(forced.detection_ms);
      const double ms = ace::bench::median(forced_option.detection_ms);
      ace::bench::emit("hand_pipeline", std::string("detection_frame_") + option.name + "_ms", ms,
                       "ms", full_ms, full_ms / ms);
      std::printf("(info) %s: hand in %d of %d frames (stock: %d)\n", option.name,
                  forced_option.with_hand, forced_option.frames, forced.with_hand);
    }
  }
  {
    const std::vector<pid_t> hogs =
        ace::bench::start_hogs(static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));
    // The stock pipeline, then each option, under the same load one after the other.
    const int frames = std::min(max_frames, 300);
    Run loaded;
    const bool ok = play(video, ModelVariant::kFull, 1, frames, 10, loaded);
    Run loaded_option[std::size(shortened)];
    bool ok_option[std::size(shortened)] = {};
    for (std::size_t i = 0; i < std::size(shortened); ++i) {
      ok_option[i] = play(video, ModelVariant::kFull, 1, frames, 10, loaded_option[i], false,
                          shortened[i].options);
    }
    ace::bench::stop_hogs(hogs);
    if (!ok || loaded.detection_ms.empty()) return 1;
    const double full_ms = ace::bench::median(loaded.detection_ms);
    ace::bench::emit("hand_pipeline", "detection_frame_loaded_ms", full_ms, "ms");
    for (std::size_t i = 0; i < std::size(shortened); ++i) {
      if (!ok_option[i] || loaded_option[i].detection_ms.empty()) continue;
      const double ms = ace::bench::median(loaded_option[i].detection_ms);
      ace::bench::emit("hand_pipeline",
                       std::string("detection_frame_") + shortened[i].name + "_loaded_ms", ms, "ms",
                       full_ms, full_ms / ms);
    }
  }
  ace::bench::emit("hand_pipeline", "video_fps", 1000.0 * plain.frames / plain.total_ms, "fps");
  compare_precisions(video, max_frames);

  // The information runs use the first 120 frames: two threads on a shared 2-core machine can
  // be very slow, and the point is the comparison, not the whole video.
  const int info_frames = std::min(max_frames, 120);
  Run two, lite;
  if (play(video, ModelVariant::kFull, 2, info_frames, 0, two)) {
    ace::bench::emit("hand_pipeline", "tracking_frame_2t_ms", ace::bench::median(two.tracking_ms),
                     "ms");
  }
  if (play(video, ModelVariant::kLite, 1, info_frames, 10, lite)) {
    ace::bench::emit("hand_pipeline", "tracking_frame_lite_ms",
                     ace::bench::median(lite.tracking_ms), "ms");
    std::printf("(info) lite detection frame median %.2f ms\n",
                ace::bench::median(lite.detection_ms));
  }

  // Last, so that our rows are written even if the peer takes minutes or fails. CI's quick
  // smoke run has no Chromium.
  if (quick) {
    std::printf("(info) MediaPipe JS baseline skipped: quick mode (ACE_BENCH_QUICK=1)\n");
  } else {
    compare_with_mediapipe_js(video, plain);
  }
  return 0;
}
