// two_cameras_100hz: two wrist cameras at 100 frames per second, both tracked, both recorded, on
// this machine's cores, while the 1 kHz control loop keeps its jitter. The reference video is
// re-timed to 100 fps (the same 621 frames, 3.3 times faster) and scaled to 640x360 MJPEG, what a
// 100 fps USB webcam delivers; ffmpeg makes it once in a temporary folder. Two `ace run` runs of
// 20 s (ACE_BENCH_QUICK=1: 5 s) on the simulated rig:
//   idle     the rig alone (the control loop's baseline);
//   cameras  both arms' cameras on that video at 100 Hz (--vision-rate 100), recording both
//            image streams (--record, JPEG).
// Metrics: tracked_fps_left, tracked_fps_right (goal 100 each), control_p99_us, p99_ratio
// (cameras over idle, the idle p99 floored at 10 us as in bench contention; goal <= 2),
// frames_dropped (frames the recorder dropped, goal 0) and, for information, each camera's
// frames lost before tracking (ring full or superseded by a newer frame) and tracker time.
// HAND_MODEL=lite (environment) runs the lite landmark model instead (a config file).

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test/bench/ace_run_child.hpp"
#include "test/bench/bench_json.hpp"
#include "test/common/test_data.hpp"

using namespace ace::bench;

namespace {

constexpr double kJitterFloorUs = 10.0;

bool make_100hz_video(const std::string& reference, const std::string& out) {
  const std::string command = "ffmpeg -loglevel error -y -i '" + reference +
                              "' -vf 'setpts=PTS*0.3,scale=640:360' -r 100 -c:v mjpeg -q:v 3 "
                              "-an '" +
                              out + "'";
  return std::system(command.c_str()) == 0 && std::filesystem::exists(out);
}

// "  hand_left video: 248 frames tracked, ... tracker mean 34.05 ms, ... dropped 189 superseded
// 534, ..."
struct CameraFigures {
  double tracked = -1, tracker_ms = -1, dropped = -1, superseded = -1;
};

CameraFigures camera_figures(const std::string& out, const char* stage) {
  const std::string line = std::string("  ") + stage + " video:";
  CameraFigures c;
  c.tracked = number_in_line(out, line, "");
  c.tracker_ms = number_in_line(out, line, "tracker mean ");
  c.dropped = number_in_line(out, line, " dropped ");
  c.superseded = number_in_line(out, line, " superseded ");
  return c;
}

// The recorder's lines after the run, one per stream ("  right_wrist offered 2001, written
// 2001, dropped 0"): the drops of every stream summed; -1 when there are none.
double recorder_drops(const std::string& out) {
  double sum = 0;
  bool found = false;
  std::size_t at = 0;
  while (at < out.size()) {
    std::size_t end = out.find('\n', at);
    if (end == std::string::npos) end = out.size();
    const std::string line = out.substr(at, end - at);
    const std::size_t d = line.find(", dropped ");
    if (line.find(" offered ") != std::string::npos && d != std::string::npos) {
      sum += std::strtod(line.c_str() + d + 10, nullptr);
      found = true;
    }
    at = end + 1;
  }
  return found ? sum : -1;
}

}  // namespace

int main() {
  const char* quick = std::getenv("ACE_BENCH_QUICK");
  const double seconds = (quick != nullptr && *quick == '1') ? 5.0 : 20.0;
  const char* model = std::getenv("HAND_MODEL");
  const bool lite = model != nullptr && std::string(model) == "lite";
  const std::string ace = own_ace();
  const std::string reference =
      std::filesystem::absolute(ace::test_support::reference_video_path());
  if (!std::filesystem::exists(ace) || !std::filesystem::exists(reference)) {
    std::fprintf(stderr, "two_cameras_100hz: needs %s and %s\n", ace.c_str(), reference.c_str());
    return 1;
  }
  std::string work = "/tmp/ace-two-cameras-XXXXXX";
  if (mkdtemp(work.data()) == nullptr) return 1;
  const std::string video = work + "/hand_100fps.avi";
  if (!make_100hz_video(reference, video)) {
    std::fprintf(stderr, "two_cameras_100hz: ffmpeg could not make %s\n", video.c_str());
    return 1;
  }
  std::vector<std::string> words = {"--video",       video,  "--video-left", video,
                                    "--vision-rate", "100",  "--record",     work + "/ep",
                                    "--task",        "bench"};
  if (lite) {
    std::ofstream(work + "/lite.yaml") << "hand: {model: lite}\n";
    words.insert(words.begin(), {"--config", work + "/lite.yaml"});
  }
  const RunFigures idle = run_ace(ace, {}, work, "idle", seconds);
  const RunFigures cams = run_ace(ace, words, work, "cameras", seconds);
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
  if (!idle.ok || !cams.ok) return 1;

  const CameraFigures left = camera_figures(cams.output, "hand_left");
  const CameraFigures right = camera_figures(cams.output, "hand_right");
  const std::string b = lite ? "two_cameras_100hz_lite" : "two_cameras_100hz";
  emit(b, "tracked_fps_left", left.tracked / seconds, "fps");
  emit(b, "tracked_fps_right", right.tracked / seconds, "fps");
  emit(b, "control_p99_us", cams.p99_us, "us");
  const double baseline = std::max(idle.p99_us, kJitterFloorUs);
  emit(b, "p99_ratio", cams.p99_us / baseline, "ratio", baseline, cams.p99_us / baseline);
  emit(b, "control_rate_hz", cams.cycles / seconds, "Hz");
  emit(b, "frames_dropped", recorder_drops(cams.output), "frames");
  emit(b, "frames_lost_before_tracking",
       left.dropped + left.superseded + right.dropped + right.superseded, "frames");
  emit(b, "tracker_ms_left", left.tracker_ms, "ms");
  emit(b, "tracker_ms_right", right.tracker_ms, "ms");
  return 0;
}
