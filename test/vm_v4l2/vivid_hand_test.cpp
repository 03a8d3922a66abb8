// `ace hand --source` on vivid: the command negotiates the mode through the camera HAL, tracks
// the test pattern (no hand in any frame) and counts every frame; an unplugged camera and
// Ctrl-C end the run cleanly with the statistics. The lite models keep the emulated guest's
// inference time down.

#include <signal.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include "test/hand/run_hand.hpp"
#include "test/vm_v4l2/hand_models.hpp"
#include "test/vm_v4l2/vivid_util.hpp"

#include <CppUTest/TestHarness.h>

using ace::hand::test::HandRun;

namespace {

std::string tmp_path(const char* name) {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp != nullptr ? tmp : "/tmp") + "/" + name;
}

int count_lines(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) n += *it == '\n' ? 1 : 0;
  return n;
}

}  // namespace

TEST_GROUP(VividHand){};

TEST(VividHand, TracksEveryFrameOfTheTestPatternAndFindsNoHand) {
  if (!ace::vm_test::hand_tracker_possible("VividHand.TracksEveryFrameOfTheTestPattern")) return;
  const std::string node = ace::camera::test::vivid_capture_node();
  const std::string csv = tmp_path("vivid_hand.csv");
  const HandRun run = ace::hand::test::run_hand(
      {"--source", node, "--size", "320x180", "--fps", "25", "--frames", "3", "--model", "lite",
       "--models", ace::vm_test::hand_model_dir(), "--out", csv, "--show"},
      {{"DISPLAY", ""}, {"WAYLAND_DISPLAY", ""}, {"QT_QPA_PLATFORM", ""}});
  CHECK_EQUAL_TEXT(0, run.exit_code, run.output.c_str());
  CHECK_TRUE_TEXT(run.has("applied: " + node + ": YUYV 320x180, 1/25 s per frame (25 fps)"),
                  run.output.c_str());
  CHECK_TRUE_TEXT(run.has("--show: no display"), run.output.c_str());
  CHECK_TRUE_TEXT(run.has("frames                 3 (320x180)\n"), run.output.c_str());
  // Colour bars hold no hand: no frame has one, so every frame ran palm detection.
  CHECK_TRUE_TEXT(run.has("hand present           0 (0.0%)"), run.output.c_str());
  CHECK_TRUE_TEXT(run.has("palm detections run    3, hand lost 0 time(s)"), run.output.c_str());
  CHECK_TRUE_TEXT(run.has("capture to keypoints       3 frames"), run.output.c_str());
  CHECK_FALSE_TEXT(run.has("corrupt"), run.output.c_str());
  CHECK_EQUAL(1 + 3, count_lines(csv));
  std::remove(csv.c_str());
}

TEST(VividHand, AnUnpluggedCameraEndsTheRunWithAMessage) {
  if (!ace::vm_test::hand_tracker_possible("VividHand.AnUnpluggedCameraEndsTheRun")) return;
  const std::string node = ace::camera::test::vivid_capture_node();
  ace::hand::test::HandChild child =
      ace::hand::test::start_hand({"--source", node, "--size", "320x180", "--model", "lite",
                                   "--models", ace::vm_test::hand_model_dir()});
  CHECK_TRUE(child.pid > 0);
  CHECK_TRUE_TEXT(ace::hand::test::wait_for_output(child, "tracking: Ctrl-C stops", 60000),
                  child.output_so_far().c_str());
  // vivid's "Disconnect" button: the node fails every call until its last user (the command)
  // closes it, then it comes back for the next test.
  const std::string err = ace::camera::test::set_control_by_name(node, "Disconnect", 0);
  CHECK_TRUE_TEXT(err.empty(), err.c_str());
  const HandRun run = child.finish();
  CHECK_EQUAL_TEXT(1, run.exit_code, run.output.c_str());
  CHECK_TRUE_TEXT(run.has(node + ": disconnected"), run.output.c_str());
  CHECK_TRUE_TEXT(run.has("the camera is gone"), run.output.c_str());
  CHECK_TRUE(!ace::camera::test::wait_for_capture_node(5 * ace::kNanosPerSecond).empty());
}

TEST(VividHand, CtrlCStopsTheCameraRunAndItReports) {
  if (!ace::vm_test::hand_tracker_possible("VividHand.CtrlCStopsTheCameraRun")) return;
  const std::string node = ace::camera::test::vivid_capture_node();
  const std::string csv = tmp_path("vivid_hand_stop.csv");
  ace::hand::test::HandChild child =
      ace::hand::test::start_hand({"--source", node, "--size", "320x180", "--model", "lite",
                                   "--models", ace::vm_test::hand_model_dir(), "--out", csv});
  CHECK_TRUE(child.pid > 0);
  CHECK_TRUE_TEXT(ace::hand::test::wait_for_output(child, "tracking: Ctrl-C stops", 60000),
                  child.output_so_far().c_str());
  // A camera run flushes the keypoint file every frame: a second line means a tracked frame.
  for (int i = 0; i < 3000 && count_lines(csv) < 2; ++i) ::usleep(20 * 1000);
  CHECK_EQUAL(0, ::kill(child.pid, SIGINT));
  const HandRun run = child.finish();
  CHECK_EQUAL_TEXT(0, run.exit_code, run.output.c_str());
  CHECK_TRUE_TEXT(run.has(", stopped by a signal"), run.output.c_str());
  CHECK_TRUE_TEXT(run.has("hand present           0 (0.0%)"), run.output.c_str());
  CHECK_TRUE_TEXT(run.has("frames                 " + std::to_string(count_lines(csv) - 1) + " "),
                  run.output.c_str());
  std::remove(csv.c_str());
}
