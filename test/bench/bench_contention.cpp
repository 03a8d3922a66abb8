// contention: does the control loop keep its rate and jitter when everything else competes for
// the cores? Runs `ace run` (this build's binary) on the simulated rig, 20 s each
// (ACE_BENCH_QUICK=1: 4 s):
//   idle      the rig alone;
//   loaded    the rig with two trackers on the reference video (--video, --video-left), the
//             recorder writing both image streams, the renderer, and a CPU hog per core (a busy
//             process at normal priority);
//   no_record the loaded run without the recorder;
//   loaded_flat the loaded run without the priority plan (loops.thread_plan: flat),
// and reads each run's latency telemetry and summary. Metrics: idle_p99_us, loaded_p99_us,
// p99_ratio (loaded over idle, goal <= 2), loaded_rate_hz, overruns_per_s (goal <= 1; beside it
// idle_overruns_per_s, the same count with nothing else running), and
// max_loop_stall_us with recording against the same load without (ratio, goal <= 1.2); the
// loaded runs with and without recording alternate five times (medians).
// p99_ratio's baseline is the idle p99 but at least 10 us (1 % of the period): see main().
// No scheduling options: the priority plan (firmware_like/thread_plan.hpp) decides; as root or
// with an rtprio limit that includes SCHED_FIFO for the control loop (each summary says).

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

// Each figure's median over the runs (not ok if any run failed).
RunFigures median_of(const std::vector<RunFigures>& runs) {
  RunFigures m;
  m.ok = !runs.empty();
  std::vector<double> p99, p999, mx, cycles, overruns;
  for (const RunFigures& r : runs) {
    m.ok = m.ok && r.ok;
    p99.push_back(r.p99_us);
    p999.push_back(r.p999_us);
    mx.push_back(r.max_us);
    cycles.push_back(r.cycles);
    overruns.push_back(r.overruns);
  }
  if (!m.ok) return m;
  m.p99_us = ace::bench::median(p99);
  m.p999_us = ace::bench::median(p999);
  m.max_us = ace::bench::median(mx);
  m.cycles = ace::bench::median(cycles);
  m.overruns = ace::bench::median(overruns);
  m.seconds = runs.front().seconds;
  return m;
}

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
  // A worst stall is one event: the loaded runs with and without recording alternate, `pairs`
  // times, and each condition's figures are the median over its runs. Three pairs gave stall
  // ratios from 0.45 to 2.09 on this VM (the maxima are the host's more than the recorder's);
  // five make the medians steadier.
  const int pairs = (quick != nullptr && *quick == '1') ? 1 : 5;
  std::vector<RunFigures> with_recording, without_recording;
  for (int i = 0; i < pairs; ++i) {
    with_recording.push_back(run_ace(ace, recorded, work, "loaded", seconds));
    without_recording.push_back(run_ace(ace, load, work, "no_record", seconds));
    std::printf("(info) pair %d: worst stall %.0f us recording, %.0f us not; overruns %.0f, %.0f\n",
                i + 1, with_recording.back().max_us, without_recording.back().max_us,
                with_recording.back().overruns, without_recording.back().overruns);
  }
  const RunFigures loaded = median_of(with_recording);
  const RunFigures no_record = median_of(without_recording);
  // The same load without the plan: every thread of the run at normal priority (the "before").
  std::ofstream(work + "/flat.yaml") << "loops: {thread_plan: flat}\n";
  std::vector<std::string> flat = {"--config", work + "/flat.yaml"};
  flat.insert(flat.end(), recorded.begin(), recorded.end());
  const RunFigures loaded_flat = run_ace(ace, flat, work, "loaded_flat", seconds);
  stop_hogs(hogs);
  std::error_code ec;
  std::filesystem::remove_all(work, ec);
  if (!idle.ok || !loaded.ok || !no_record.ok || !loaded_flat.ok) return 1;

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
  // "baseline": the same load under the flat plan, in the same run.
  emit("contention", "loaded_rate_hz", loaded.cycles / loaded.seconds, "Hz",
       loaded_flat.cycles / loaded_flat.seconds, loaded.cycles / loaded_flat.cycles);
  emit("contention", "overruns_per_s", loaded.overruns / loaded.seconds, "1/s",
       loaded_flat.overruns / loaded_flat.seconds,
       loaded_flat.overruns > 0 ? loaded.overruns / loaded_flat.overruns : 0.0);
  // The machine's own floor: overruns with nothing else running (on a VM, a halted vCPU's
  // wake-up or a host preemption; none of the load's doing).
  emit("contention", "idle_overruns_per_s", idle.overruns / idle.seconds, "1/s");
  emit("contention", "flat_loaded_p99_us", loaded_flat.p99_us, "us");
  emit("contention", "flat_loaded_p999_us", loaded_flat.p999_us, "us");
  emit("contention", "flat_loaded_rate_hz", loaded_flat.cycles / loaded_flat.seconds, "Hz");
  emit("contention", "flat_overruns_per_s", loaded_flat.overruns / loaded_flat.seconds, "1/s");
  emit("contention", "max_loop_stall_us", loaded.max_us, "us", no_record.max_us,
       loaded.max_us / no_record.max_us);
  return 0;
}
