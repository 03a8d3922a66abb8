// `ace run --render DIR`: a short run on the simulated robot writes numbered PNG frames of both
// arms and a frame list, the arms move between the first and the last frame, the loops stay
// allocation-free; no EGL and bad options are clear errors before the loops run.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "test/app/run_child.hpp"
#include "test/common/emulated.hpp"
#include "test/common/rgb_checks.hpp"
#include "test/common/sanitizer.hpp"
#include "test/recorder/temp_dir.hpp"

#ifdef ACE_HAVE_MUJOCO
#include <png.h>
#endif

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using ace::app_test::RunChild;

namespace {

[[maybe_unused]] std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

// The number in the output after `label`, e.g. "render: 12 frames" -> 12; -1 when absent.
[[maybe_unused]] long number_after(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  if (at == std::string::npos) return -1;
  return std::strtol(text.c_str() + at + label.size(), nullptr, 10);
}

}  // namespace

TEST_GROUP(RunRender){// The child inherits plain new/delete (see run_child.hpp).
                      void setup()
                          override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(RunRender, BadOptionsAreRefusedBeforeTheRun) {
  const std::vector<std::vector<std::string>> cases = {
      {"--render", "/tmp/x", "--render-size", "640"},
      {"--render", "/tmp/x", "--render-size", "10x480"},
      {"--render", "/tmp/x", "--render-fps", "0"},
      {"--render-fps", "5"},
  };
  const char* expected[] = {"expected WIDTHxHEIGHT", "each 16..4096", "--render-fps must be",
                            "go with --render DIR"};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    RunChild child;
    CHECK_TRUE(child.start(cases[i], false));
    CHECK_EQUAL(2, child.wait_exit(10));
    CHECK_TEXT(child.output().find(expected[i]) != std::string::npos, child.output().c_str());
    CHECK_TRUE(child.output().find("running") == std::string::npos);
  }
}

#if defined(ACE_HAVE_MUJOCO) && !defined(ACE_TEST_UNDER_TSAN)
// Left out under TSan, as the renderer tests in test/sim: EGL loads and unloads Mesa's
// uninstrumented driver, and TSan stops a process that unloads such a library. The child ends
// with _exit, so LeakSanitizer never sees llvmpipe's process-wide allocations.

namespace {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;
};

Image read_png(const std::string& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  Image im;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) return im;
  png.format = PNG_FORMAT_RGB;
  std::vector<unsigned char> rgb(PNG_IMAGE_SIZE(png));
  if (png_image_finish_read(&png, nullptr, rgb.data(), 0, nullptr) == 0) return im;
  im.width = static_cast<int>(png.width);
  im.height = static_cast<int>(png.height);
  im.rgb = std::move(rgb);
  return im;
}

// The simulated rig on the simulated robot, mapping without the long hold so the arms move
// within the run.
std::string sim_config(ace::recorder::test::TempDir& dir) {
  const std::string path = dir.file("render_sim.yaml");
  std::ofstream(path) << "platform: render_test\n"
                         "robot: {backend: sim}\n"
                         "mapping: {hold_cycles: 50, ramp_cycles: 50}\n";
  return path;
}

}  // namespace

TEST(RunRender, FramesOfTheMovingArmsAndTheLoopsStayAllocationFree) {
  ace::recorder::test::TempDir dir;
  const std::string frames = dir.file("frames");
  RunChild child;
  // Under qemu-aarch64 the renderer is Mesa's softpipe, interpreted: a frame takes about a
  // second there, so the run is longer to write at least two.
  const char* seconds = ace::test_support::under_emulator() ? "8" : "2.5";
  CHECK_TRUE(
      child.start({"--config", sim_config(dir), "--duration", seconds, "--no-gesture", "--quiet",
                   "--render", frames, "--render-fps", "5", "--render-size", "160x120"},
                  false));
  const int rc = child.wait_exit(120);  // llvmpipe under a sanitizer renders slowly
  const std::string& out = child.output();
  if (rc != 0) FAIL(("exit " + std::to_string(rc) + ": " + out).c_str());
  CHECK_TRUE(out.find("backend sim") != std::string::npos);
  CHECK_EQUAL(0, number_after(out, "heap allocations inside the loops after start: "));
  const long written = number_after(out, "render: ");
  CHECK_TEXT(written >= 2, out.c_str());
  CHECK_TRUE(number_after(out, "(160x120), ") >= 0);  // the skipped count

  // Exactly the frames the summary counts, numbered from 0 without gaps.
  char name[32];
  for (long i = 0; i < written; ++i) {
    std::snprintf(name, sizeof name, "/frame_%06ld.png", i);
    CHECK_TEXT(std::filesystem::exists(frames + name), name);
  }
  std::snprintf(name, sizeof name, "/frame_%06ld.png", written);
  CHECK_FALSE(std::filesystem::exists(frames + name));

  const Image first = read_png(frames + "/frame_000000.png");
  std::snprintf(name, sizeof name, "/frame_%06ld.png", written - 1);
  const Image last = read_png(frames + name);
  CHECK_EQUAL(160, first.width);
  CHECK_EQUAL(120, first.height);
  CHECK_EQUAL(160u * 120u * 3u, first.rgb.size());
  CHECK_EQUAL(first.rgb.size(), last.rgb.size());
  const double fg = ace::test_image::foreground_fraction(first.rgb);
  CHECK_TEXT(fg > 0.02 && fg < 0.98, std::to_string(fg).c_str());
  // The operator's motion moved the arms between the first and the last frame.
  const std::size_t moved = ace::test_image::differing_pixels(first.rgb, last.rgb);
  CHECK_TEXT(moved > 100, std::to_string(moved).c_str());

  // The frame list names every frame once (and the last again, as the concat demuxer needs).
  const std::string list = slurp(frames + "/frames.ffconcat");
  CHECK_TRUE(list.rfind("ffconcat version 1.0\n", 0) == 0);
  std::size_t files = 0;
  for (std::size_t at = list.find("file '"); at != std::string::npos;
       at = list.find("file '", at + 1)) {
    ++files;
  }
  CHECK_EQUAL(static_cast<std::size_t>(written) + 1, files);
}

TEST(RunRender, NoEglIsAClearErrorBeforeTheLoopsRun) {
  ace::recorder::test::TempDir dir;
  // glvnd then finds no EGL vendor library, as on a machine without Mesa's EGL.
  setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl_vendor.json", 1);
  RunChild child;
  const bool started = child.start(
      {"--duration", "5", "--no-gesture", "--quiet", "--no-keys", "--render", dir.file("frames")},
      false);
  unsetenv("__EGL_VENDOR_LIBRARY_FILENAMES");
  CHECK_TRUE(started);
  const int rc = child.wait_exit(15);
  const std::string& out = child.output();
  CHECK_EQUAL_TEXT(1, rc, out.c_str());
  CHECK_TEXT(out.find("--render: cannot draw") != std::string::npos, out.c_str());
  CHECK_TEXT(out.find("EGL") != std::string::npos, out.c_str());
  CHECK_TRUE(out.find("summary") == std::string::npos);  // the loops never ran
}

#endif
