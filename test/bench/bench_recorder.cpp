// Bench `recorder`: a 1 kHz control loop recording a bimanual episode (14 joints of state and
// command each cycle, 12 exoskeleton joints and both wrist poses at 1 kHz, hand keypoints at
// 30 Hz) while two camera threads offer 640x480 RGB frames at 30 Hz, written to disk as raw
// frames and, separately, as JPEG. Reports what was dropped, the rate the file grew at, and the
// longest control-loop period while recording next to the same loop without a recorder.
//
// Files go to $ACE_BENCH_DIR (default build/bench/recorder_tmp), deleted after each run.

#include <sys/stat.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "firmware_like/clock.hpp"
#include "firmware_like/loop.hpp"
#include "firmware_like/rt_setup.hpp"
#include "pipeline/recorder/recorder.hpp"
#include "pipeline/recorder/recorder_stage.hpp"
#include "test/bench/bench_json.hpp"

namespace {

using namespace ace::recorder;

constexpr std::size_t kJoints = 14;
constexpr std::size_t kExoJoints = 12;
constexpr std::size_t kWidth = 640, kHeight = 480;
constexpr int kCameras = 2;

// Stands in for the pipeline stages before the recorder: fills the record frame each cycle,
// and measures the interval between its own cycle starts.
class PipelineStage final : public ace::Stage {
 public:
  PipelineStage(RecordFrame& frame, ace::Clock& clock) : frame_(frame), clock_(clock) {}
  const char* name() const noexcept override { return "pipeline"; }
  void step(const ace::CycleInfo& c) noexcept override {
    const ace::Nanos now = clock_.now();
    if (last_ != 0) max_period_ = std::max(max_period_, now - last_);
    last_ = now;
    for (std::size_t j = 0; j < kJoints; ++j) {
      frame_.control.qpos[j] =
          std::sin(1e-3 * static_cast<double>(c.cycle) + static_cast<double>(j));
      frame_.control.action[j] = frame_.control.qpos[j] + 0.01;
    }
    frame_.exo.stamp_ns = now;
    for (std::size_t j = 0; j < kExoJoints; ++j) frame_.exo.exo_joints[j] = frame_.control.qpos[j];
    frame_.exo_fresh = true;
    if (c.cycle % 33 == 0) {
      frame_.hand.stamp_ns = now;
      frame_.hand_fresh = true;
    }
  }
  ace::Nanos max_period() const noexcept { return max_period_; }

 private:
  RecordFrame& frame_;
  ace::Clock& clock_;
  ace::Nanos last_ = 0;
  ace::Nanos max_period_ = 0;
};

struct Run {
  std::uint64_t frames_offered = 0;
  std::string drops_by_stream;       // "control 0, exo 0, ..." for the log
  std::uint64_t frames_dropped = 0;  // over every stream
  double write_mb_s = 0;
  double max_period_us = 0;
  bool ok = false;
};

const char* stream_name(std::size_t i) {
  static const char* const kNames[kStreamCount] = {"control", "exo",     "hand",   "camera0",
                                                   "camera1", "camera2", "camera3"};
  return kNames[i];
}

Run run(double seconds, bool record, int jpeg_quality, int fifo_priority,
        const std::string& folder) {
  Run result;
  auto recorder = std::make_unique<Recorder>();
  const std::string path = folder + "/bench_episode.hdf5";
  EpisodeConfig config;
  config.path = path;
  config.overwrite = true;
  config.qpos_dim = kJoints;
  config.action_dim = kJoints;
  config.exo_dim = kExoJoints;
  config.record_hand = true;
  config.jpeg_quality = jpeg_quality;
  config.cameras = {{"left_wrist", kWidth, kHeight}, {"right_wrist", kWidth, kHeight}};
  config.metadata = {"bench", "-", "-", "-", "bench", "-"};
  if (record) {
    if (ace::Status s = recorder->start(config); !s) {
      std::fprintf(stderr, "bench recorder: %s\n", s.message().c_str());
      return result;
    }
  }

  const ace::Nanos t_start = ace::monotonic_now();
  std::atomic<bool> stop{false};
  std::vector<std::thread> cameras;
  if (record) {
    for (int cam = 0; cam < kCameras; ++cam) {
      cameras.emplace_back([&, cam] {
        // A few frames of a moving pattern, made before the clock starts: content for the JPEG
        // encoder without making the camera thread itself a CPU load.
        constexpr std::size_t kLoop = 4;
        std::vector<std::unique_ptr<ImageRecord>> frames;
        for (std::size_t n = 0; n < kLoop; ++n) {
          frames.push_back(std::make_unique<ImageRecord>());
          for (std::size_t r = 0; r < kHeight; ++r)
            for (std::size_t c = 0; c < kWidth; ++c) {
              std::uint8_t* p = frames.back()->rgb + (r * kWidth + c) * 3;
              p[0] = static_cast<std::uint8_t>(c + 8 * n);
              p[1] = static_cast<std::uint8_t>(r + 16 * n);
              p[2] = static_cast<std::uint8_t>((r ^ c) + cam);
            }
        }
        ace::MonotonicClock clock;
        ace::Nanos next = clock.now();
        for (std::uint64_t n = 0; !stop.load(std::memory_order_relaxed); ++n) {
          ImageRecord& frame = *frames[n % kLoop];
          frame.stamp_ns = clock.now();
          (void)recorder->sink().offer_image(static_cast<std::size_t>(cam), frame);
          next += ace::kNanosPerSecond / 30;
          clock.sleep_until(next);
        }
      });
    }
  }

  ace::Nanos max_period = 0;
  std::thread loop_thread([&] {
    (void)ace::rt::set_timer_slack(1);
    if (fifo_priority > 0 && !ace::rt::set_fifo_priority(fifo_priority).ok) return;
    ace::MonotonicClock clock;
    ace::Loop loop({"control", ace::kNanosPerMilli}, clock);
    RecorderStage recorder_stage(recorder->sink());
    PipelineStage stage(recorder_stage.frame(), clock);
    (void)loop.add(stage);
    if (record) (void)loop.add(recorder_stage);
    if (!loop.configure() || !loop.activate()) return;
    loop.run_cycles(static_cast<std::uint64_t>(seconds * 1000));
    loop.deactivate();
    loop.shutdown();
    max_period = stage.max_period();
  });
  loop_thread.join();
  stop = true;
  for (auto& t : cameras) t.join();
  result.max_period_us = static_cast<double>(max_period) * 1e-3;

  if (max_period == 0) return result;  // the loop did not run (SCHED_FIFO refused)
  if (record) {
    const ace::Status s = recorder->stop();
    const double elapsed_s = static_cast<double>(ace::monotonic_now() - t_start) * 1e-9;
    if (!s) {
      std::fprintf(stderr, "bench recorder: %s\n", s.message().c_str());
      return result;
    }
    for (std::size_t i = 0; i < kStreamCount; ++i) {
      const StreamCounts c = recorder->counts(i);
      result.frames_dropped += c.dropped;
      if (c.offered > 0)
        result.drops_by_stream += std::string(result.drops_by_stream.empty() ? "" : ", ") +
                                  stream_name(i) + " " + std::to_string(c.dropped);
      if (i >= stream_index(Stream::Camera0)) result.frames_offered += c.offered;
    }
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0)
      result.write_mb_s = static_cast<double>(st.st_size) / 1e6 / elapsed_s;
    std::filesystem::remove(path);
  }
  result.ok = true;
  return result;
}

}  // namespace

struct Series {
  std::vector<double> baseline_stall, stall, dropped, mb_s, jpeg_stall, jpeg_dropped, jpeg_mb_s;
};

// Returns false when the loop could not run with that policy.
bool measure(double seconds, int repeats, int fifo_priority, const std::string& folder,
             Series& out) {
  for (int r = 0; r < repeats; ++r) {
    const Run base = run(seconds, false, 0, fifo_priority, folder);
    if (!base.ok) return false;
    const Run raw = run(seconds, true, 0, fifo_priority, folder);
    const Run jpeg = run(seconds, true, 90, fifo_priority, folder);
    if (!raw.ok || !jpeg.ok) return false;
    out.baseline_stall.push_back(base.max_period_us);
    out.stall.push_back(raw.max_period_us);
    out.dropped.push_back(static_cast<double>(raw.frames_dropped));
    out.mb_s.push_back(raw.write_mb_s);
    out.jpeg_stall.push_back(jpeg.max_period_us);
    out.jpeg_dropped.push_back(static_cast<double>(jpeg.frames_dropped));
    out.jpeg_mb_s.push_back(jpeg.write_mb_s);
    std::printf("recorder: %s run %d: %llu camera frames offered; dropped raw (%s), jpeg (%s)\n",
                fifo_priority > 0 ? "SCHED_FIFO" : "default", r,
                static_cast<unsigned long long>(raw.frames_offered), raw.drops_by_stream.c_str(),
                jpeg.drops_by_stream.c_str());
  }
  return true;
}

void report(const std::string& prefix, const Series& s) {
  using ace::bench::emit;
  using ace::bench::median;
  const double base = median(s.baseline_stall);
  emit("recorder", prefix + "max_loop_stall_us", median(s.stall), "us", base,
       median(s.stall) / base);
  emit("recorder", prefix + "jpeg_max_loop_stall_us", median(s.jpeg_stall), "us", base,
       median(s.jpeg_stall) / base);
  if (!prefix.empty()) return;
  emit("recorder", "frames_dropped", median(s.dropped), "count");
  emit("recorder", "write_mb_s", median(s.mb_s), "MB/s");
  emit("recorder", "jpeg_frames_dropped", median(s.jpeg_dropped), "count");
  emit("recorder", "jpeg_write_mb_s", median(s.jpeg_mb_s), "MB/s");
}

int main() {
  const bool quick = std::getenv("ACE_BENCH_QUICK") != nullptr;
  const double seconds = quick ? 1.5 : 8.0;
  const int repeats = quick ? 1 : 3;
  const char* dir_env = std::getenv("ACE_BENCH_DIR");
  const std::string folder =
      dir_env != nullptr && *dir_env != '\0' ? dir_env : "build/bench/recorder_tmp";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);

  Series normal, fifo;
  if (!measure(seconds, repeats, 0, folder, normal)) return 1;
  report("", normal);
  // The control loop as deployed with real-time rights: above the writer and camera threads.
  if (measure(seconds, repeats, 80, folder, fifo)) {
    report("fifo_", fifo);
  } else {
    std::printf("recorder: SCHED_FIFO not permitted here; FIFO figures skipped\n");
  }
  std::filesystem::remove(folder, ec);
  return 0;
}
