// `ace hand`: runs the hand tracker over a live V4L2 camera, a recorded video or an image
// folder, and prints what it saw and how long it took; optionally writes the keypoints of every
// frame (pipeline/hand/keypoint_file.hpp), an annotated video, and shows a live window.
//
// A diagnostic tool, not a guarded loop: capture, tracking, drawing, encoding and the window
// run one after the other on this thread (highgui's Qt backend wants its window on one thread),
// so the latency it reports is what a user watching the window sees. A camera hands out its
// newest frame each time, so a slow loop skips frames rather than falling behind.

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli.hpp"
#include "app/cli/commands.hpp"
#include "app/cli/hand_annotator.hpp"
#include "app/cli/hand_source.hpp"
#include "app/cli/hand_window.hpp"
#include "firmware_like/clock.hpp"
#include "firmware_like/stop_signal.hpp"
#include "pipeline/hand/hand_tracker.hpp"
#include "pipeline/hand/keypoint_file.hpp"
#include "pipeline/hand/precision.hpp"

namespace ace::cmd {
namespace {

constexpr cli::Option kOptions[] = {
    {"source", "SRC",
     "camera (/dev/videoN), video file (decoded by ffmpeg) or image folder; required"},
    {"video", "PATH", "the same as --source PATH"},
    {"size", "WxH", "camera: requested frame size", "640x480"},
    {"fps", "N", "camera: requested frame rate", "30"},
    {"format", "FMT", "camera: yuyv | mjpeg", "yuyv"},
    {"timeout", "SECONDS", "camera: give up when no frame arrives for this long", "3"},
    {"show", nullptr, "show a live window with the skeleton, fps and latency (q or Esc closes)"},
    {"model", "full|lite", "landmark and palm model variant", "full"},
    {"detector", "full|lite", "the palm detector's variant, if not --model's"},
    {"side", "right|left", "the hand to follow", "right"},
    {"models", "DIR",
     "model folder (default: the models installed with ace; ACE_MODEL_DIR overrides)"},
    {"out", "FILE", "write every frame's keypoints as CSV (format: docs/hand-tracking.md)"},
    {"frames", "N", "stop after N frames (0: the whole video; a camera until Ctrl-C)", "0"},
    {"threads", "N", "inference threads", "1"},
    {"precision", "fp32|fp16|int8",
     "landmark model arithmetic: int8 is faster, with the added error docs/hand-tracking.md "
     "gives; fp16 needs an XNNPACK and CPU that run it",
     "fp32"},
    {"mirrored", nullptr, "the video is mirrored (selfie view)"},
    {"split-detection", nullptr,
     "a frame that finds a palm leaves the landmarks to the next frame (one model per frame)"},
    {"custom-models", nullptr,
     "admit model files other than the verified MediaPipe ones (their SHA-256 is not checked)"},
    {"annotated", "FILE", "write the video with the skeleton and the ROI drawn (MP4)"},
};

// Ctrl-C and a silent camera are noticed within this, whatever --timeout says.
constexpr Nanos kWaitSlice = 100 * kNanosPerMilli;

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

Status parse_size(const std::string& text, int& width, int& height) {
  char x = 0, tail = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &width, &x, &height, &tail) != 3 || x != 'x' ||
      width < 1 || height < 1 || width > 8192 || height > 8192) {
    return Status::error("--size: WIDTHxHEIGHT, e.g. 640x480, not '" + text + "'");
  }
  return Status::ok();
}

// Reads the source options into `config`; the camera's mode options are refused for files,
// which play at their own size and rate.
Status source_config(const cli::Args& args, HandSourceConfig& config, double& timeout_s) {
  if (args.has("source") && args.has("video")) {
    return Status::error("--source and --video name the same thing; give one");
  }
  if (!args.has("source") && !args.has("video")) {
    return Status::error("--source SRC is required (a /dev/videoN camera, a video or a folder)");
  }
  config.path = args.get(args.has("source") ? "source" : "video");
  if (classify_source(config.path) != HandSourceKind::Camera) {
    for (const char* o : {"size", "fps", "format", "timeout"}) {
      if (args.has(o)) {
        return Status::error(std::string("--") + o + " sets up a camera; " + config.path +
                             " is a file or folder, which plays at its own size and rate");
      }
    }
  }
  if (Status s = parse_size(args.get("size"), config.width, config.height); !s) return s;
  long fps = 0;
  if (Status s = args.get_int("fps", fps); !s) return s;
  if (fps < 1 || fps > 1000) return Status::error("--fps: 1 to 1000");
  config.fps = static_cast<int>(fps);
  const std::string format = args.get("format");
  if (format == "yuyv") {
    config.format = camera::PixelFormat::Yuyv;
  } else if (format == "mjpeg") {
    config.format = camera::PixelFormat::Mjpeg;
  } else {
    return Status::error("--format: yuyv or mjpeg, not '" + format + "'");
  }
  if (Status s = args.get_double("timeout", timeout_s); !s) return s;
  if (!(timeout_s > 0 && timeout_s <= 3600)) return Status::error("--timeout: 0 to 3600 s");
  return Status::ok();
}

// Smoothed frame rate of the loop, for the window's overlay.
class RateMeter {
 public:
  void tick(Nanos now) {
    if (last_ != 0) {
      const double dt = static_cast<double>(now - last_) / 1e9;
      period_ = period_ == 0 ? dt : 0.9 * period_ + 0.1 * dt;
    }
    last_ = now;
  }
  double fps() const { return period_ > 0 ? 1.0 / period_ : 0; }

 private:
  Nanos last_ = 0;
  double period_ = 0;
};

std::string overlay(const RateMeter& rate, bool live, double latency_ms, double track_ms) {
  char buf[96];
  if (live) {
    std::snprintf(buf, sizeof buf, "%.1f fps  latency %.0f ms", rate.fps(), latency_ms);
  } else {
    std::snprintf(buf, sizeof buf, "%.1f fps  tracking %.0f ms", rate.fps(), track_ms);
  }
  return buf;
}

// The window when --show can have one; otherwise says why and the run goes on without it.
void open_window(HandWindow& window) {
  if (!HandWindow::available()) {
    std::fprintf(stderr,
                 "ace hand: --show: this build has no OpenCV highgui; continuing without the "
                 "window\n");
    return;
  }
  const DisplayCheck display = find_display();
  if (!display.usable) {
    std::fprintf(stderr, "ace hand: --show: no display (%s); continuing without the window\n",
                 display.why.c_str());
    return;
  }
  if (Status s = window.open("ace hand"); !s) {
    std::fprintf(stderr, "ace hand: --show: %s; continuing without the window\n",
                 s.message().c_str());
  }
}

}  // namespace

int hand(int argc, char** argv, int first) {
  cli::Args args;
  if (Status s = args.parse(argc, argv, first, kOptions); !s) return fail(s);
  if (args.help_requested()) {
    cli::print_help("ace hand --source /dev/videoN|VIDEO|FOLDER [--show] [options]",
                    "Track one hand through a live camera, a video or an image folder with the "
                    "MediaPipe hand models and print detection, tracking and latency "
                    "statistics. Ctrl-C (or q/Esc in the window) stops a camera run.",
                    kOptions);
    return 0;
  }
  HandSourceConfig source_cfg;
  double timeout_s = 3;
  if (Status s = source_config(args, source_cfg, timeout_s); !s) return fail(s);
  const std::string model = args.get("model");
  const std::string side = args.get("side");
  if (model != "full" && model != "lite") return fail(Status::error("--model: full or lite"));
  if (side != "right" && side != "left") return fail(Status::error("--side: right or left"));
  const std::string detector = args.has("detector") ? args.get("detector") : model;
  if (detector != "full" && detector != "lite")
    return fail(Status::error("--detector: full or lite"));
  long frames_limit = 0, threads = 1;
  if (Status s = args.get_int("frames", frames_limit); !s) return fail(s);
  if (Status s = args.get_int("threads", threads); !s) return fail(s);
  if (frames_limit < 0) return fail(Status::error("--frames: 0 or more"));
  if (threads < 1 || threads > 64) return fail(Status::error("--threads: 1 to 64"));
  const std::optional<hand::Precision> precision = hand::parse_precision(args.get("precision"));
  if (!precision) return fail(Status::error("--precision: fp32, fp16 or int8"));

  // The source first: a missing camera is reported before the models load.
  HandSource source;
  if (Status s = source.open(source_cfg); !s) return fail(s);
  if (source.live()) {
    std::printf("applied: %s\n", source.description().c_str());
    if (!source.adjustments().empty()) std::printf("adjusted: %s\n", source.adjustments().c_str());
    std::fflush(stdout);
  }

  hand::HandTrackerOptions options;
  options.threads = static_cast<int>(threads);
  options.mirrored_image = args.has("mirrored");
  options.split_detection = args.has("split-detection");
  options.verify_model_digests = !args.has("custom-models");
  options.precision = *precision;
  options.detector = detector == "full" ? hand::ModelVariant::kFull : hand::ModelVariant::kLite;
  hand::HandTracker tracker;
  if (Status s = tracker.configure(
          args.get("models"),
          model == "full" ? hand::ModelVariant::kFull : hand::ModelVariant::kLite,
          side == "right" ? hand::HandSide::kRight : hand::HandSide::kLeft, options);
      !s) {
    // The install hint only where a model file is missing, not for a refused precision.
    const bool missing = s.message().find("No such file") != std::string::npos;
    return fail(missing ? Status::error(s.message() + " (scripts/fetch-models installs the models)")
                        : s);
  }

  std::ofstream out;
  if (args.has("out")) {
    out.open(args.get("out"), std::ios::binary | std::ios::trunc);
    if (!out) return fail(Status::error("cannot write " + args.get("out")));
    out << hand::keypoint_file_header();
  }
  HandWindow window;
  if (args.has("show")) open_window(window);
  const bool annotate = args.has("annotated");
  HandAnnotator annotator;
  AnnotatedVideo video_out;

  install_stop_signal_handlers();
  if (source.live()) {
    std::printf("tracking: Ctrl-C%s stops\n", window.is_open() ? " or q/Esc in the window" : "");
    std::fflush(stdout);
  }
  const Nanos timeout = static_cast<Nanos>(timeout_s * 1e9);
  std::vector<double> detection_ms, tracking_ms, latency_ms;
  int frames = 0, with_hand = 0, side_matched = 0, wrist_ok = 0, detections = 0, lost = 0;
  bool was_present = false, window_closed = false;
  std::string ended;  // why the run stopped early ("" at the end of a file or --frames)
  int exit_code = 0;
  Nanos first_stamp = 0;
  RateMeter rate;
  double last_latency_ms = 0, last_track_ms = 0;
  hand::HandResult result;
  const Nanos start = monotonic_now();
  while (frames_limit == 0 || frames < frames_limit) {
    const Nanos give_up = monotonic_now() + timeout;
    NextFrame got = NextFrame::None;
    while (!stop_requested() && monotonic_now() < give_up) {
      got = source.next(std::min(monotonic_now() + kWaitSlice, give_up));
      if (got != NextFrame::None) break;
    }
    if (stop_requested()) break;
    if (got == NextFrame::End) break;
    if (got != NextFrame::Frame) {
      char waited[32];
      std::snprintf(waited, sizeof waited, "%g", timeout_s);
      ended = got == NextFrame::None   ? source_cfg.path + ": no frame within " + waited + " s"
              : got == NextFrame::Lost ? source.error() + ": the camera is gone"
                                       : source.error();
      exit_code = 1;
      break;
    }
    if (frames == 0) first_stamp = source.stamp();
    const Nanos t0 = monotonic_now();
    if (!tracker.process(source.frame(), source.stamp(), result)) {
      ended = "inference failed at frame " + std::to_string(frames);
      exit_code = 2;
      break;
    }
    const Nanos done = monotonic_now();
    last_track_ms = static_cast<double>(done - t0) / 1e6;
    (result.ran_detection ? detection_ms : tracking_ms).push_back(last_track_ms);
    if (source.live()) {
      last_latency_ms = static_cast<double>(done - source.stamp()) / 1e6;
      latency_ms.push_back(last_latency_ms);
    }
    detections += result.ran_detection ? 1 : 0;
    with_hand += result.hand_present ? 1 : 0;
    side_matched += result.side_matches ? 1 : 0;
    wrist_ok += result.wrist_valid ? 1 : 0;
    if (was_present && !result.hand_present) ++lost;
    was_present = result.hand_present;
    const double t_s = static_cast<double>(source.stamp() - first_stamp) / 1e9;
    if (out.is_open()) {
      out << hand::format_keypoint_record(hand::record_from(result, frames, t_s));
      // A camera run ends whenever the user or the camera says so: keep the file whole to here.
      if (source.live()) out.flush();
    }
    rate.tick(done);
    ++frames;
    if (annotate || window.is_open()) {
      const hand::RgbImageView rgb = source.frame();
      const camera::Frame drawn = annotator.draw(
          rgb, result,
          window.is_open() ? overlay(rate, source.live(), last_latency_ms, last_track_ms) : "");
      if (annotate && !video_out.is_open()) {
        if (Status s = video_out.open(args.get("annotated"), rgb.width, rgb.height, source.rate());
            !s) {
          return fail(s);
        }
      }
      if (annotate) video_out.write(drawn);
      if (window.is_open() && !window.show(drawn)) {
        window_closed = true;
        break;
      }
    }
  }
  const double wall_s = static_cast<double>(monotonic_now() - start) / 1e9;
  window.close();
  const hand::RgbImageView last = source.frame();
  source.close();
  if (out.is_open()) {
    out.close();
    if (!out) return fail(Status::error("writing " + args.get("out") + " failed"));
  }
  if (!ended.empty()) std::fprintf(stderr, "ace hand: %s\n", ended.c_str());
  if (frames == 0) {
    if (stop_requested()) std::fprintf(stderr, "ace hand: stopped before the first frame\n");
    if (ended.empty() && !stop_requested()) {
      return fail(Status::error(source_cfg.path + ": no frames decoded"));
    }
    return exit_code != 0 ? exit_code : 1;
  }

  std::printf("ace hand: %s, model %s (%s), detector %s%s, %s hand, %ld thread(s)\n",
              source_cfg.path.c_str(), model.c_str(), hand::precision_name(*precision),
              detector.c_str(), options.split_detection ? " (split frames)" : "", side.c_str(),
              threads);
  std::printf("  frames                 %d (%dx%d)%s\n", frames, last.width, last.height,
              stop_requested() ? ", stopped by a signal"
              : window_closed  ? ", window closed"
                               : "");
  std::printf("  hand present           %d (%.1f%%), labelled %s: %d, wrist frame: %d\n", with_hand,
              100.0 * with_hand / frames, side.c_str(), side_matched, wrist_ok);
  std::printf("  palm detections run    %d, hand lost %d time(s)\n", detections, lost);
  print_times("detection frames", detection_ms);
  print_times("tracking frames", tracking_ms);
  if (source.live()) {
    print_times("capture to keypoints", latency_ms);
    std::printf("  camera frames          %llu passed over (stale), %llu dropped by the driver\n",
                static_cast<unsigned long long>(source.skipped()),
                static_cast<unsigned long long>(source.dropped()));
    if (source.bad() > 0) {
      std::printf("  corrupt frames         %llu\n", static_cast<unsigned long long>(source.bad()));
    }
  }
  std::printf("  throughput             %.1f frames/s (%s included)\n", frames / wall_s,
              source.live() ? "capture" : "decoding");
  if (args.has("out")) std::printf("  keypoints              %s\n", args.get("out").c_str());
  if (annotate) std::printf("  annotated video        %s\n", args.get("annotated").c_str());
  return exit_code;
}

}  // namespace ace::cmd
