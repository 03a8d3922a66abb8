// `ace run` with `hand.source: camera` on vivid: the pipeline's hand stage takes its frames from
// the V4L2 device through its feeder thread (capture, YUYV to RGB, the driver's stamps), the
// tracker finds no hand in the test pattern, and the loops allocate nothing. vivid's
// "Disconnect" mid-run raises camera_lost without a crash, and capture resumes once the node is
// back. The lite models at 320x180 keep the emulated guest's inference time down.

#include <sys/mount.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

#include "app/run/pipeline.hpp"
#include "test/common/sanitizer.hpp"
#include "test/vm_v4l2/hand_models.hpp"
#include "test/vm_v4l2/vivid_util.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace ace;

namespace {

// The exoskeleton emulator talks over a pseudo-terminal; the test VM's init mounts no devpts, so
// the test does (as root in the guest; it stays for the rest of the boot, harmlessly).
std::string ensure_ptys() {
  struct stat st {};
  if (::stat("/dev/pts/ptmx", &st) == 0) return "";
  ::mkdir("/dev/pts", 0755);
  if (::mount("devpts", "/dev/pts", "devpts", 0, "ptmxmode=0666,mode=0620") != 0)
    return "mounting devpts on /dev/pts failed";
  return "";
}

app::RunConfig vivid_run_config(const std::string& node) {
  app::RunConfig c = app::default_run_config();
  c.backend = app::BackendKind::sim;
  c.rate_hz = 250.0;  // the emulated guest: a light control loop beside the tracker
  c.command_rate_hz = 250.0;
  c.vision_rate_hz = 25.0;
  c.mapping.hold_cycles = 25;
  c.mapping.ramp_cycles = 25;
  c.telemetry_file.clear();
  c.hand_source = app::HandSource::camera;
  c.hand_model = app::HandModel::lite;
  c.model_dir = ace::vm_test::hand_model_dir();
  app::HandInputSettings& in = c.hand_input[1];
  in.device = node;
  in.width = 320;
  in.height = 180;
  in.fps = 25;
  return c;
}

// Waits (bounded) until `done()`; sleeps 50 ms between looks.
// Under a sanitizer a palm-detection frame in the emulated guest took 33 s (measured with ASan;
// 1 to 2 s without): the tests then ask for one tracked frame, not two, and wait three times as
// long for what waits on a detection in flight.
constexpr std::uint64_t kTrackedFrames = ace::test_support::sanitized_build() ? 1 : 2;
constexpr int kDetectionWaitMs = ace::test_support::sanitized_build() ? 150000 : 60000;

template <typename F>
bool wait_until(F done, int timeout_ms) {
  for (int t = 0; t < timeout_ms; t += 50) {
    if (done()) return true;
    ::usleep(50 * 1000);
  }
  return done();
}

// The pipeline of vivid_run_config() on vivid's capture node, built and started.
std::unique_ptr<app::Pipeline> started_pipeline() {
  const std::string pty = ensure_ptys();
  CHECK_TRUE_TEXT(pty.empty(), pty.c_str());
  auto p = std::make_unique<app::Pipeline>();
  Status s = p->build(vivid_run_config(camera::test::vivid_capture_node()));
  CHECK_TRUE_TEXT(s.is_ok(), s.message().c_str());
  s = p->start();
  CHECK_TRUE_TEXT(s.is_ok(), s.message().c_str());
  return p;
}

}  // namespace

TEST_GROUP(VividRun){
    // The feeder thread and the tracker's set-up allocate while CppUTest switches its per-test
    // accounting; the loops count their own allocations instead.
    void setup() override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(VividRun, TheCameraFeedsTheHandStageAndTheLoopsAllocateNothing) {
  if (!ace::vm_test::hand_tracker_possible("VividRun.TheCameraFeedsTheHandStage")) return;
  const std::unique_ptr<app::Pipeline> p = started_pipeline();
  CHECK(p->hand_stage(0) == nullptr);  // no device for the left arm
  const app::HandStage& hand = *p->hand_stage(1);
  STRCMP_CONTAINS("YUYV 320x180, 25 fps", hand.feeder()->description().c_str());
  // A few tracked frames (palm detection takes long in the emulated guest), within a bound.
  CHECK(wait_until([&] { return hand.feeder()->counters().offered >= 10; }, 20000));
  const bool tracked = wait_until(
      [&] { return p->hand_stage(1)->tracking().frames >= kTrackedFrames; }, kDetectionWaitMs);
  {
    const app::HandTrackingCounters t = hand.tracking();
    const app::FrameFeederCounters f = hand.feeder()->counters();
    const std::string seen = "tracked " + std::to_string(t.frames) + " (" +
                             std::to_string(t.detections) + " detections, slowest " +
                             std::to_string(t.tracker_max / 1000000) + " ms); offered " +
                             std::to_string(f.offered) + ", written " + std::to_string(f.written) +
                             ", superseded " + std::to_string(f.superseded);
    CHECK_TEXT(tracked, seen.c_str());
  }
  p->stop();
  const app::HandTrackingCounters& t = hand.tracking();
  const app::FrameFeederCounters f = hand.feeder()->counters();
  CHECK(t.frames >= kTrackedFrames);
  LONGS_EQUAL(0, t.with_hand);  // colour bars: no hand
  CHECK(t.detections >= 1);
  CHECK(f.offered >= 10);
  LONGS_EQUAL(0, f.corrupt);
  LONGS_EQUAL(0, f.lost);
  CHECK_FALSE(p->faults().latched(app::AppFault::CameraLost));
  LONGS_EQUAL(0, p->allocations_after_start());
}

TEST(VividRun, AnUnpluggedCameraRaisesCameraLostAndCaptureResumes) {
  if (!ace::vm_test::hand_tracker_possible("VividRun.AnUnpluggedCameraRaisesCameraLost")) return;
  const std::unique_ptr<app::Pipeline> p = started_pipeline();
  const std::string node = camera::test::vivid_capture_node();
  const app::FrameFeeder& feeder = *p->hand_stage(1)->feeder();
  CHECK(wait_until([&] { return feeder.counters().offered >= 5; }, 20000));
  // vivid's "Disconnect" button: every call fails until the feeder (the node's only user)
  // closes it; the node then registers again and the HAL reopens it.
  const std::string err = camera::test::set_control_by_name(node, "Disconnect", 0);
  CHECK_TRUE_TEXT(err.empty(), err.c_str());
  CHECK(wait_until([&] { return feeder.camera_lost(); }, 5000));
  // The vision loop sees it within its cycle, after any palm detection in flight.
  CHECK(wait_until([&] { return p->faults().latched(app::AppFault::CameraLost); },
                   kDetectionWaitMs / 2));
  CHECK_FALSE(camera::test::wait_for_capture_node(5 * kNanosPerSecond).empty());
  const std::uint64_t before = feeder.counters().offered;
  CHECK(wait_until([&] { return !feeder.camera_lost() && feeder.counters().offered > before; },
                   10000));
  p->stop();
  const app::FrameFeederCounters f = feeder.counters();
  CHECK(f.lost >= 1);
  CHECK(f.reconnects >= 1);
  LONGS_EQUAL(0, p->allocations_after_start());
}
