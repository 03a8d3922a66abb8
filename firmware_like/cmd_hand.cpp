// `ace hand`: runs the hand tracker over a recorded video and prints what it saw and how long
// it took; optionally writes the keypoints of every frame (pipeline/hand/keypoint_file.hpp).

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "firmware_like/cli.hpp"
#include "firmware_like/clock.hpp"
#include "firmware_like/commands.hpp"
#include "pipeline/hand/hand_tracker.hpp"
#include "pipeline/hand/keypoint_file.hpp"
#include "pipeline/hand/video_frames.hpp"

namespace ace::cmd {
namespace {

constexpr cli::Option kOptions[] = {
    {"video", "PATH", "video file to track (decoded by ffmpeg; required)"},
    {"model", "full|lite", "landmark and palm model variant", "full"},
    {"side", "right|left", "the hand to follow", "right"},
    {"models", "DIR", "model folder (scripts/fetch-models)", "build/models"},
    {"out", "FILE", "write every frame's keypoints as CSV (format: docs/hand-tracking.md)"},
    {"frames", "N", "stop after N frames (0: the whole video)", "0"},
    {"threads", "N", "inference threads", "1"},
    {"mirrored", nullptr, "the video is mirrored (selfie view)"},
};

int fail(const Status& s) {
  std::fprintf(stderr, "ace hand: %s\n", s.message().c_str());
  return 2;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

void print_times(const char* what, const std::vector<double>& ms) {
  if (ms.empty()) {
    std::printf("  %-22s none\n", what);
    return;
  }
  double sum = 0;
  for (double m : ms) sum += m;
  std::printf("  %-22s %5zu frames  median %6.2f ms  p90 %6.2f ms  mean %6.2f ms\n", what,
              ms.size(), percentile(ms, 0.5), percentile(ms, 0.9),
              sum / static_cast<double>(ms.size()));
}

}  // namespace

int hand(int argc, char** argv, int first) {
  cli::Args args;
  if (Status s = args.parse(argc, argv, first, kOptions); !s) return fail(s);
  if (args.help_requested()) {
    cli::print_help("ace hand --video PATH [options]",
                    "Track one hand through a video with the MediaPipe hand models and print "
                    "detection and tracking statistics.",
                    kOptions);
    return 0;
  }
  if (!args.has("video")) return fail(Status::error("--video PATH is required (see --help)"));
  const std::string model = args.get("model");
  const std::string side = args.get("side");
  if (model != "full" && model != "lite") return fail(Status::error("--model: full or lite"));
  if (side != "right" && side != "left") return fail(Status::error("--side: right or left"));
  long frames_limit = 0, threads = 1;
  if (Status s = args.get_int("frames", frames_limit); !s) return fail(s);
  if (Status s = args.get_int("threads", threads); !s) return fail(s);
  if (threads < 1 || threads > 64) return fail(Status::error("--threads: 1 to 64"));

  hand::HandTrackerOptions options;
  options.threads = static_cast<int>(threads);
  options.mirrored_image = args.has("mirrored");
  hand::HandTracker tracker;
  if (Status s = tracker.configure(
          args.get("models"),
          model == "full" ? hand::ModelVariant::kFull : hand::ModelVariant::kLite,
          side == "right" ? hand::HandSide::kRight : hand::HandSide::kLeft, options);
      !s) {
    return fail(std::move(s).context("(run scripts/fetch-models if the models are missing)"));
  }
  hand::VideoFrames video;
  if (Status s = video.open(args.get("video")); !s) return fail(s);

  std::ofstream out;
  if (args.has("out")) {
    out.open(args.get("out"), std::ios::binary | std::ios::trunc);
    if (!out) return fail(Status::error("cannot write " + args.get("out")));
    out << hand::keypoint_file_header();
  }

  // Videos carry no capture clock here: frames are stamped at a nominal 30 fps.
  constexpr double kFramePeriod = 1.0 / 30.0;
  std::vector<double> detection_ms, tracking_ms;
  int frames = 0, with_hand = 0, side_matched = 0, wrist_ok = 0, detections = 0, lost = 0;
  bool was_present = false;
  hand::HandResult result;
  const Nanos start = monotonic_now();
  while ((frames_limit == 0 || frames < frames_limit) && video.next()) {
    const double t_s = frames * kFramePeriod;
    const Nanos t0 = monotonic_now();
    if (!tracker.process(video.frame(), static_cast<Nanos>(t_s * 1e9), result)) {
      return fail(Status::error("inference failed at frame " + std::to_string(frames)));
    }
    const double ms = static_cast<double>(monotonic_now() - t0) / 1e6;
    (result.ran_detection ? detection_ms : tracking_ms).push_back(ms);
    detections += result.ran_detection ? 1 : 0;
    with_hand += result.hand_present ? 1 : 0;
    side_matched += result.side_matches ? 1 : 0;
    wrist_ok += result.wrist_valid ? 1 : 0;
    if (was_present && !result.hand_present) ++lost;
    was_present = result.hand_present;
    if (out.is_open()) out << hand::format_keypoint_record(hand::record_from(result, frames, t_s));
    ++frames;
  }
  const double wall_s = static_cast<double>(monotonic_now() - start) / 1e9;
  if (out.is_open()) {
    out.close();
    if (!out) return fail(Status::error("writing " + args.get("out") + " failed"));
  }
  if (frames == 0) return fail(Status::error(args.get("video") + ": no frames decoded"));

  std::printf("ace hand: %s, model %s, %s hand, %ld thread(s)\n", args.get("video").c_str(),
              model.c_str(), side.c_str(), threads);
  std::printf("  frames                 %d (%dx%d)\n", frames, video.frame().width,
              video.frame().height);
  std::printf("  hand present           %d (%.1f%%), labelled %s: %d, wrist frame: %d\n", with_hand,
              100.0 * with_hand / frames, side.c_str(), side_matched, wrist_ok);
  std::printf("  palm detections run    %d, hand lost %d time(s)\n", detections, lost);
  print_times("detection frames", detection_ms);
  print_times("tracking frames", tracking_ms);
  std::printf("  throughput             %.1f frames/s (decoding included)\n", frames / wall_s);
  if (out.is_open() || args.has("out")) {
    std::printf("  keypoints              %s\n", args.get("out").c_str());
  }
  return 0;
}

}  // namespace ace::cmd
