// `ace hand` on the host, where no camera exists: the file sources (a video and the same frames
// as an image folder give the same keypoints), --show without a display and with Qt's offscreen
// platform, the annotator's drawing, and the errors for bad sources and options.

#include <signal.h>
#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/cli/hand_annotator.hpp"
#include "app/cli/hand_window.hpp"
#include "test/common/sanitizer.hpp"
#include "test/hand/run_hand.hpp"
#include "test/hand/test_data.hpp"

#include <CppUTest/TestHarness.h>

using ace::hand::test::HandRun;
using ace::hand::test::run_hand;

namespace {

constexpr int kFrames = 3;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int count_lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n' ? 1 : 0;
  return n;
}

std::string model_dir() {
  const char* v = std::getenv("ACE_MODEL_DIR");
  return v != nullptr && *v != '\0' ? v : "build/models";
}

// The reference video and the models; "" (with the skip notice printed) when either is missing.
std::string video_for(const char* test) {
  std::string why;
  const std::string video = ace::hand::test::reference_video(why);
  if (video.empty()) {
    ace::hand::test::skip_because(test, why);
  } else if (ace::hand::test::model_path("hand_landmark_full.tflite").empty()) {
    ace::hand::test::skip_because(test, "no hand models (scripts/fetch-models)");
  } else if (ace::hand::test::inference_available(test)) {
    return video;
  }
  return "";
}

// Without any display: the variables Qt and the display check read, all removed.
const std::vector<std::pair<std::string, std::string>> kNoDisplay = {
    {"DISPLAY", ""}, {"WAYLAND_DISPLAY", ""}, {"QT_QPA_PLATFORM", ""}};

}  // namespace

TEST_GROUP(CmdHand) {
  std::string dir;
  void setup() override {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp != nullptr ? tmp : "/tmp") + "/ace_cmd_hand.XXXXXX";
    CHECK_TRUE(::mkdtemp(pattern.data()) != nullptr);
    dir = pattern;
  }
  void teardown() override {
    CHECK_EQUAL(0, std::system(("rm -rf '" + dir + "'").c_str()));
  }
};

TEST(CmdHand, AnImageFolderGivesTheKeypointsOfTheSameVideoFrames) {
  const std::string video = video_for("CmdHand.AnImageFolderGivesTheKeypointsOfTheSameVideoFrames");
  if (video.empty()) return;
  if (!ace::cmd::HandAnnotator::available()) return;  // no OpenCV: no folder source either
  const std::string folder = dir + "/frames";
  CHECK_EQUAL(0, ::mkdir(folder.c_str(), 0700));
  // PNG is lossless, so the folder holds exactly the RGB frames ffmpeg decodes for --video.
  const std::string extract = "ffmpeg -nostdin -v error -i '" + video + "' -frames:v " +
                              std::to_string(kFrames) + " '" + folder + "/%03d.png'";
  CHECK_EQUAL(0, std::system(extract.c_str()));

  const HandRun from_video = run_hand({"--video", video, "--frames", std::to_string(kFrames),
                                       "--models", model_dir(), "--out", dir + "/video.csv"});
  CHECK_EQUAL_TEXT(0, from_video.exit_code, from_video.output.c_str());
  const HandRun from_folder = run_hand({"--source", folder, "--models", model_dir(), "--out",
                                        dir + "/folder.csv", "--annotated", dir + "/a.mp4"});
  CHECK_EQUAL_TEXT(0, from_folder.exit_code, from_folder.output.c_str());
  CHECK_TRUE_TEXT(from_folder.has("frames                 3 (1280x720)"),
                  from_folder.output.c_str());
  // The reference video shows the right hand in every frame.
  CHECK_TRUE_TEXT(from_folder.has("hand present           3 (100.0%)"), from_folder.output.c_str());
  const std::string video_csv = read_file(dir + "/video.csv");
  CHECK_EQUAL(1 + kFrames, count_lines(video_csv));
  STRCMP_EQUAL(video_csv.c_str(), read_file(dir + "/folder.csv").c_str());
  CHECK_TRUE(read_file(dir + "/a.mp4").size() > 1000);
}

TEST(CmdHand, ShowWithoutADisplaySaysSoAndTracksAnyway) {
  const std::string video = video_for("CmdHand.ShowWithoutADisplaySaysSoAndTracksAnyway");
  if (video.empty()) return;
  const HandRun run = run_hand(
      {"--source", video, "--frames", "2", "--show", "--models", model_dir(), "--model", "lite"},
      kNoDisplay);
  CHECK_EQUAL_TEXT(0, run.exit_code, run.output.c_str());
  CHECK_TRUE_TEXT(run.has("--show: no display (neither DISPLAY nor WAYLAND_DISPLAY is set); "
                          "continuing without the window") ||
                      run.has("--show: this build has no OpenCV highgui"),
                  run.output.c_str());
  CHECK_TRUE_TEXT(run.has("frames                 2 (1280x720)"), run.output.c_str());
}

TEST(CmdHand, ShowOnQtsOffscreenPlatformShowsEveryFrame) {
  if (!ace::cmd::HandWindow::available()) {
    return ace::hand::test::skip_because("CmdHand.ShowOnQtsOffscreenPlatform", "no highgui");
  }
  const std::string video = video_for("CmdHand.ShowOnQtsOffscreenPlatformShowsEveryFrame");
  if (video.empty()) return;
  const HandRun run =
      run_hand({"--source", video, "--frames", std::to_string(kFrames), "--show", "--models",
                model_dir(), "--model", "lite", "--annotated", dir + "/shown.mp4"},
               {{"DISPLAY", ""}, {"WAYLAND_DISPLAY", ""}, {"QT_QPA_PLATFORM", "offscreen"}});
  CHECK_EQUAL_TEXT(0, run.exit_code, run.output.c_str());
  CHECK_FALSE_TEXT(run.has("without the window"), run.output.c_str());
  // A window reported closed would have ended the run after its first frame.
  CHECK_TRUE_TEXT(run.has("frames                 3 (1280x720)\n"), run.output.c_str());
  CHECK_TRUE(read_file(dir + "/shown.mp4").size() > 1000);
}

TEST(CmdHand, DisplayCheckNamesWhatIsMissing) {
  const auto saved = [](const char* n) {
    const char* v = std::getenv(n);
    return v != nullptr ? std::string(v) : std::string();
  };
  const std::string display = saved("DISPLAY"), wayland = saved("WAYLAND_DISPLAY"),
                    qpa = saved("QT_QPA_PLATFORM");
  const auto put = [](const char* n, const std::string& v) {
    if (v.empty()) {
      ::unsetenv(n);
    } else {
      ::setenv(n, v.c_str(), 1);
    }
  };
  put("DISPLAY", "");
  put("WAYLAND_DISPLAY", "");
  put("QT_QPA_PLATFORM", "");
  ace::cmd::DisplayCheck c = ace::cmd::find_display();
  CHECK_FALSE(c.usable);
  STRCMP_EQUAL("neither DISPLAY nor WAYLAND_DISPLAY is set", c.why.c_str());
  // No X server listens on display 97 here: its socket file does not exist.
  put("DISPLAY", ":97");
  c = ace::cmd::find_display();
  CHECK_FALSE(c.usable);
  STRCMP_EQUAL("DISPLAY=:97 but no X server answers at /tmp/.X11-unix/X97", c.why.c_str());
  put("DISPLAY", "");
  put("WAYLAND_DISPLAY", "wayland-0");
  c = ace::cmd::find_display();
  CHECK_FALSE(c.usable);
  CHECK_TRUE_TEXT(c.why.find("only WAYLAND_DISPLAY is set") == 0, c.why.c_str());
  put("QT_QPA_PLATFORM", "offscreen");
  c = ace::cmd::find_display();
  CHECK_TRUE(c.usable);
  STRCMP_EQUAL("QT_QPA_PLATFORM=offscreen", c.why.c_str());
  put("DISPLAY", display);
  put("WAYLAND_DISPLAY", wayland);
  put("QT_QPA_PLATFORM", qpa);
}

TEST(CmdHand, TheAnnotatorDrawsLandmarksBonesAndTheRoi) {
  if (!ace::cmd::HandAnnotator::available()) {
    return ace::hand::test::skip_because("CmdHand.TheAnnotator", "no OpenCV");
  }
  constexpr int kW = 200, kH = 160;
  std::vector<std::uint8_t> rgb(static_cast<std::size_t>(kW * kH * 3), 0);
  ace::hand::HandResult r;
  r.hand_present = true;
  // Every landmark on (150, 120) except the wrist at (150, 100): one bone from 100 to 120.
  for (auto& p : r.image) p = {150.f, 120.f, 0.f};
  r.image[0] = {150.f, 100.f, 0.f};
  r.roi = {100.f, 80.f, 100.f, 100.f, 0.f};  // corners (50,30) and (150,130)
  ace::cmd::HandAnnotator annotator;
  const ace::camera::Frame f = annotator.draw({rgb.data(), kW, kH, kW * 3u}, r, "");
  CHECK_EQUAL(kW, f.width);
  CHECK_EQUAL(kH, f.height);
  CHECK_TRUE(f.format == ace::camera::PixelFormat::Bgr24);
  const auto px = [&](int x, int y) { return f.data + y * f.stride + 3 * x; };
  // A landmark: filled red (BGR 0,0,255).
  CHECK_EQUAL(0, px(150, 120)[0]);
  CHECK_EQUAL(255, px(150, 120)[2]);
  // Halfway along the bone: green.
  CHECK_EQUAL(220, px(150, 110)[1]);
  CHECK_EQUAL(0, px(150, 110)[2]);
  // The ROI's left edge, x = 50: blue-orange (BGR 255,160,0).
  CHECK_EQUAL(255, px(50, 80)[0]);
  CHECK_EQUAL(160, px(50, 80)[1]);
  // Inside the ROI, away from every line and the text: untouched black.
  CHECK_EQUAL(0, px(100, 140)[0] + px(100, 140)[1] + px(100, 140)[2]);
}

// ace run's detection options, tried from ace hand: the lite palm model, split from the
// landmark model, still tracks the hand (from the second frame: the first one finds the palm).
TEST(CmdHand, TheLiteDetectorSplitFromTheLandmarksTracksTheVideo) {
  const std::string video = video_for("TheLiteDetectorSplitFromTheLandmarksTracksTheVideo");
  if (video.empty()) return;
  const std::string csv = dir + "/split.csv";
  HandRun run = run_hand({"--source", video, "--frames", "6", "--models", model_dir(), "--detector",
                          "lite", "--split-detection", "--out", csv});
  CHECK_EQUAL_TEXT(0, run.exit_code, run.output.c_str());
  CHECK_TRUE_TEXT(run.has("detector lite (split frames)"), run.output.c_str());
  CHECK_TRUE_TEXT(run.has("hand present           5 (83.3%)"), run.output.c_str());
  run =
      run_hand({"--source", video, "--frames", "1", "--models", model_dir(), "--detector", "tiny"});
  CHECK_EQUAL(2, run.exit_code);
  CHECK_TRUE_TEXT(run.has("--detector: full or lite"), run.output.c_str());
}

TEST(CmdHand, BadSourcesAndOptionsAreClearErrors) {
  HandRun run = run_hand({"--source", "/dev/video63"});
  CHECK_EQUAL(2, run.exit_code);
  CHECK_TRUE_TEXT(run.has("/dev/video63: cannot open: No such file or directory"),
                  run.output.c_str());
  run = run_hand({"--source", dir + "/missing.mp4"});
  CHECK_EQUAL(2, run.exit_code);
  CHECK_TRUE_TEXT(run.has("missing.mp4: no such file or device"), run.output.c_str());
  run = run_hand({"--source", dir, "--size", "320x240"});
  CHECK_EQUAL(2, run.exit_code);
  CHECK_TRUE_TEXT(run.has("--size sets up a camera"), run.output.c_str());
  run = run_hand({"--source", "/dev/video63", "--size", "640"});
  CHECK_EQUAL(2, run.exit_code);
  CHECK_TRUE_TEXT(run.has("--size: WIDTHxHEIGHT"), run.output.c_str());
  run = run_hand({"--source", "/dev/video63", "--format", "rgb"});
  CHECK_EQUAL(2, run.exit_code);
  CHECK_TRUE_TEXT(run.has("--format: yuyv or mjpeg"), run.output.c_str());
  run = run_hand({"--source", "a.mp4", "--video", "b.mp4"});
  CHECK_EQUAL(2, run.exit_code);
  CHECK_TRUE_TEXT(run.has("give one"), run.output.c_str());
  run = run_hand({});
  CHECK_EQUAL(2, run.exit_code);
  CHECK_TRUE_TEXT(run.has("--source SRC is required"), run.output.c_str());
  run = run_hand({"--help"});
  CHECK_EQUAL(0, run.exit_code);
  CHECK_TRUE_TEXT(run.has("usage: ace hand --source"), run.output.c_str());
}

TEST(CmdHand, CtrlCStopsARunAndItStillReports) {
#ifdef ACE_TEST_UNDER_TSAN
  // TSan holds an asynchronous signal back until the thread enters one of its interceptors;
  // the forked command's tracking loop (allocation-free, in uninstrumented XNNPACK and FFmpeg)
  // enters none, so SIGINT is seen only at the video's end. Release and ASan run this test.
  return ace::hand::test::skip_because("CmdHand.CtrlCStopsARunAndItStillReports",
                                       "TSan defers the signal to the video's end");
#endif
  const std::string video = video_for("CmdHand.CtrlCStopsARunAndItStillReports");
  if (video.empty()) return;
  const std::string csv = dir + "/interrupted.csv";
  ace::hand::test::HandChild child =
      ace::hand::test::start_hand({"--source", video, "--models", model_dir(), "--out", csv});
  CHECK_TRUE(child.pid > 0);
  // Some frames are through once the keypoint file's buffer has been flushed a first time.
  for (int i = 0; i < 1000 && read_file(csv).size() < 8192; ++i) ::usleep(20 * 1000);
  CHECK_EQUAL(0, ::kill(child.pid, SIGINT));
  const HandRun run = child.finish();
  CHECK_EQUAL_TEXT(0, run.exit_code, run.output.c_str());
  CHECK_TRUE_TEXT(run.has(", stopped by a signal"), run.output.c_str());
  CHECK_TRUE_TEXT(run.has("throughput"), run.output.c_str());
  // Stopped well before the video's 621 frames, and every tracked frame is in the file.
  const int lines = count_lines(read_file(csv));
  CHECK_TRUE(lines > 1 && lines < 1 + 621);
  CHECK_TRUE_TEXT(run.has("frames                 " + std::to_string(lines - 1) + " "),
                  run.output.c_str());
}
