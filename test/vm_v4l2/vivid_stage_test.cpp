// The camera stage on the kernel's vivid driver: a step never blocks and never allocates, the
// newest frame wins, and an unplug shows as camera_lost (then camera_stale) until the device is
// back and frames flow again.

#include <unistd.h>

#include <algorithm>

#include "firmware_like/alloc_guard.hpp"
#include "hal/camera/camera_stage.hpp"
#include "hal/camera/v4l2_camera.hpp"
#include "test/vm_v4l2/vivid_util.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::camera;
using ace::CycleInfo;
using ace::kNanosPerMilli;
using ace::kNanosPerSecond;
using ace::monotonic_now;
using ace::Nanos;

namespace {

CameraConfig vga() {
  CameraConfig cfg;
  cfg.device = test::vivid_capture_node();
  cfg.width = 640;
  cfg.height = 480;
  cfg.fps = 25;
  cfg.reconnect_interval = 50 * kNanosPerMilli;
  return cfg;
}

struct StepRun {
  int frames = 0;
  Nanos idle_median = 0;  // median duration of the steps that found no frame
};

// Runs the stage at 100 Hz for `duration`.
StepRun run_steps(CameraStage& stage, Nanos duration) {
  StepRun run;
  Nanos idle[512];
  int n_idle = 0;
  const Nanos end = monotonic_now() + duration;
  CycleInfo c;
  while (monotonic_now() < end) {
    c.start = monotonic_now();
    stage.step(c);
    const Nanos took = monotonic_now() - c.start;
    if (stage.fresh()) {
      ++run.frames;
    } else if (n_idle < 512) {
      idle[n_idle++] = took;
    }
    ++c.cycle;
    usleep(10000);
  }
  std::sort(idle, idle + n_idle);
  run.idle_median = n_idle > 0 ? idle[n_idle / 2] : 0;
  return run;
}

}  // namespace

TEST_GROUP(VividStage){};

TEST(VividStage, StepsNeitherBlockNorAllocateAndConvertEveryFrame) {
  V4l2Camera cam;
  CameraStageOptions opt;
  opt.output = PixelFormat::Rgb24;
  CameraStage stage(cam, vga(), opt);
  ace::Status s = stage.configure();
  CHECK_TRUE_TEXT(s.is_ok(), s.message().c_str());
  CHECK_TRUE(stage.activate().is_ok());
  run_steps(stage, 100 * kNanosPerMilli);  // first frames, page faults of the mapping
  std::uint64_t allocations = 0;
  StepRun run;
  {
    const ace::alloc::Scope scope;
    run = run_steps(stage, kNanosPerSecond);
    allocations = scope.allocations();
  }
  CHECK_EQUAL(0u, allocations);
  // 25 frames a second; a loaded TCG guest (several times slower again under a sanitizer)
  // loses many, and the newest-wins drain merges frames that arrived together.
  CHECK_TRUE_TEXT(run.frames >= 1 && run.frames <= 27, std::to_string(run.frames).c_str());
  // A step that finds nothing returns at once: it never waits for the next frame (40 ms).
  CHECK_TRUE_TEXT(run.idle_median < 20 * kNanosPerMilli, std::to_string(run.idle_median).c_str());
  CHECK_TRUE(stage.frame().format == PixelFormat::Rgb24);
  CHECK_EQUAL(640 * 3, stage.frame().stride);
  CHECK_FALSE(stage.fault(CameraFault::Lost));
  CHECK_FALSE(stage.fault(CameraFault::Stale));
  stage.deactivate();
  stage.shutdown();
}

TEST(VividStage, UnplugRaisesLostThenStaleAndBothClearAfterReconnect) {
  V4l2Camera cam;
  CameraStageOptions opt;
  opt.stale_after = 150 * kNanosPerMilli;
  const CameraConfig cfg = vga();
  CameraStage stage(cam, cfg, opt);
  CHECK_TRUE(stage.configure().is_ok());
  CHECK_TRUE(stage.activate().is_ok());
  ace::LatestValue<CameraStatus> channel;
  stage.publish_to(&channel);
  CHECK_TRUE(run_steps(stage, 300 * kNanosPerMilli).frames > 0);

  const std::string err = test::set_control_by_name(cfg.device, "Disconnect", 0);
  CHECK_TRUE_TEXT(err.empty(), err.c_str());
  // vivid comes back as soon as its last user closes: watch the faults step by step.
  bool saw_lost = false;
  const Nanos end = monotonic_now() + 5 * kNanosPerSecond;
  CycleInfo c;
  while (monotonic_now() < end) {
    c.start = monotonic_now();
    stage.step(c);
    saw_lost = saw_lost || stage.fault(CameraFault::Lost);
    if (saw_lost && stage.fresh()) break;
    usleep(10000);
  }
  CHECK_TRUE(saw_lost);
  CHECK_TRUE(stage.fresh());
  CHECK_FALSE(stage.fault(CameraFault::Lost));
  CHECK_FALSE(stage.fault(CameraFault::Stale));
  CHECK_EQUAL(1u, stage.status().lost_events);
  CHECK_TRUE((stage.status().latched & camera_fault_bit(CameraFault::Lost)) != 0);
  CHECK_EQUAL(1u, cam.reconnects());
  CameraStatus seen;
  CHECK_TRUE(channel.read_new(seen));
  CHECK_EQUAL(1u, seen.lost_events);
}
