// contention: does the control loop keep its rate and jitter when everything else competes for
// the cores? Runs `ace run` (this build's binary) on the simulated rig three times, 20 s each
// (ACE_BENCH_QUICK=1: 4 s):
//   idle      the rig alone;
//   loaded    the rig with two trackers on the reference video (--video, --video-left), the
//             recorder writing both image streams, the renderer, and a CPU hog per core (a busy
//             process at normal priority);
//   no_record the loaded run without the recorder,
// and reads each run's latency telemetry and summary. Metrics: idle_p99_us, loaded_p99_us,
// p99_ratio (loaded over idle, goal <= 2), loaded_rate_hz, overruns_per_s (goal <= 1), and
// max_loop_stall_us with recording against the same load without (ratio, goal <= 1.2).
// p99_ratio's baseline is the idle p99 but at least 10 us (1 % of the period): see main().
// Default scheduling, no privileges: the priority plan (firmware_like/thread_plan.hpp) decides.

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "test/bench/ace_run_child.hpp"
#include "test/bench/bench_json.hpp"
#include "test/common/test_data.hpp"

using namespace ace::bench;

namespace {
constexpr double kJitterFloorUs = 10.0;
}  // namespace

int main() {
  const char* quick = std::getenv("ACE_BENCH_QUICK");
  const double seconds = (quick != nullptr && *quick == '1') ? 4.0 : 20.0;
  const std::string ace = own_ace();
  const std::string video = std::filesystem::absolute(ace::test_support::reference_video_path());
  if (!std::filesystem::exists(ace) || !std::filesystem::exists(video)) {
    std::fprintf(stderr, "contention: needs %s and %s\n", ace.c_str(), video.c_str());
    return 1;
  }
  std::string work = "/tmp/ace-contention-XXXXXX";
  if (mkdtemp(work.data()) == nullptr) return 1;

  const RunFigures idle = run_ace(ace, {}, work, "idle", seconds);
  const int cpus = static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
  const std::vector<std::string> load = {
      "--video", video, "--video-left", video, "--render", work + "/frames", "--render-fps", "10"};
  std::vector<std::string> recorded = load;
  recorded.insert(recorded.end(), {"--record", work + "/episodes"});

  std::vector<pid_t> hogs = start_hogs(cpus);
  const RunFigures loaded = run_ace(ace, recorded, work, "loaded", seconds);
  const RunFigures no_record = run_ace(ace, load, work, "no_record", seconds);
  stop_hogs(hogs);
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
  if (!idle.ok || !loaded.ok || !no_record.ok) return 1;

  using ace::bench::emit;
  emit("contention", "idle_p99_us", idle.p99_us, "us");
  emit("contention", "idle_p999_us", idle.p999_us, "us");
  emit("contention", "loaded_p99_us", loaded.p99_us, "us");
  emit("contention", "loaded_p999_us", loaded.p999_us, "us");
  // With the control loop's spin margin an idle p99 is well under a microsecond (the cost of
  // reading the clock), and a ratio of two such readings says nothing about scheduling: the
  // baseline is the idle p99 or 1 % of the period (10 us), whichever is larger.
  const double baseline = std::max(idle.p99_us, kJitterFloorUs);
  emit("contention", "p99_ratio", loaded.p99_us / baseline, "ratio", baseline,
       loaded.p99_us / baseline);
  emit("contention", "loaded_rate_hz", loaded.cycles / loaded.seconds, "Hz");
  emit("contention", "overruns_per_s", loaded.overruns / loaded.seconds, "1/s");
  emit("contention", "max_loop_stall_us", loaded.max_us, "us", no_record.max_us,
       loaded.max_us / no_record.max_us);
  return 0;
}
