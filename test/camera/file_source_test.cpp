// The file source: the reference hand video (size, frame count and rate from ffprobe:
// 1280x720, 621 frames, 30/1 fps), image folders written here, pacing at the native rate, and
// its error messages. Without OpenCV in the build every test checks the stub's message instead.

#include <filesystem>
#include <string>

#include "firmware_like/clock.hpp"
#include "hal/camera/file_source.hpp"
#include "test/camera/camera_test_util.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace ace::camera;
using ace::Nanos;
namespace t = ace::camera::test;

namespace {

bool text_mentions(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

// OpenCV and FFmpeg build process-wide caches (codec registry, thread pool) on first use, which
// CppUTest's per-test accounting reports as leaks; make asan (LeakSanitizer) still checks ours.
bool opencv_or_skip(const char* test) {
  if (FileSource::available()) {
    MemoryLeakWarningPlugin::getFirstPlugin()->ignoreAllLeaksInTest();
    return true;
  }
  FileSource src;
  CameraConfig cfg;
  cfg.device = "anything.mp4";
  const ace::Status s = src.configure(cfg);
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(text_mentions(s.message(), "not built in"));
  t::skip_because(test, "this build has no OpenCV (the file source is a stub)");
  return false;
}

CameraConfig fast(const std::string& path) {
  CameraConfig cfg;
  cfg.device = path;
  cfg.width = 0;
  cfg.height = 0;
  cfg.native_rate = false;
  return cfg;
}

}  // namespace

TEST_GROUP(FileSourceVideo) {
  std::string video;
  bool ready = false;
  void setup() override {
    if (!opencv_or_skip("FileSourceVideo")) return;
    std::string why;
    video = t::reference_video(why);
    if (video.empty()) {
      t::skip_because("FileSourceVideo", why);
      return;
    }
    ready = true;
  }
};

TEST(FileSourceVideo, PlaysEveryFrameWithRisingTimestamps) {
  if (!ready) return;
  FileSource src;
  const ace::Status s = src.configure(fast(video));
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  const Negotiated& n = src.negotiated();
  CHECK_EQUAL(1280, n.width);
  CHECK_EQUAL(720, n.height);
  CHECK_EQUAL(1280 * 3, n.stride);
  CHECK_TRUE(n.format == PixelFormat::Bgr24);
  CHECK_TRUE(n.adjustments.empty());
  CHECK_EQUAL(621L, src.frame_count());
  DOUBLES_EQUAL(1.0 / 30.0, src.native_period(), 1e-6);
  CHECK_TRUE(src.start().is_ok());
  Frame f;
  long frames = 0;
  Nanos last = 0;
  CaptureResult r;
  while ((r = src.poll(f)) == CaptureResult::Frame) {
    CHECK_EQUAL(static_cast<std::uint32_t>(frames), f.sequence);
    CHECK_TRUE(f.timestamp > last);
    CHECK_TRUE(f.timestamp <= ace::monotonic_now());
    CHECK_EQUAL(1280 * 720 * 3u, f.bytes);
    last = f.timestamp;
    ++frames;
  }
  CHECK_TRUE(r == CaptureResult::EndOfStream);
  CHECK_EQUAL(621L, frames);
  // The end empties the view: nothing may read the last frame's buffer through it.
  CHECK_TRUE(src.poll(f) == CaptureResult::EndOfStream);
  CHECK_TRUE(f.data == nullptr);
  CHECK_EQUAL(0, f.width);
  src.stop();
  f.data = reinterpret_cast<const std::uint8_t*>(&src);
  CHECK_TRUE(src.wait(f, ace::monotonic_now()) == CaptureResult::NotStreaming);
  CHECK_TRUE(f.data == nullptr);
}

TEST(FileSourceVideo, ResizesToTheRequestedSizeAndRestartsOnStart) {
  if (!ready) return;
  FileSource src;
  CameraConfig cfg = fast(video);
  cfg.width = 320;
  cfg.height = 180;
  CHECK_TRUE(src.configure(cfg).is_ok());
  CHECK_TRUE(text_mentions(src.negotiated().adjustments, "1280x720 to 320x180"));
  Frame f;
  CHECK_TRUE(src.poll(f) == CaptureResult::NotStreaming);
  CHECK_TRUE(src.start().is_ok());
  for (int i = 0; i < 3; ++i) CHECK_TRUE(src.poll(f) == CaptureResult::Frame);
  CHECK_EQUAL(320, f.width);
  CHECK_EQUAL(180, f.height);
  CHECK_EQUAL(960, f.stride);
  CHECK_EQUAL(2u, f.sequence);
  src.stop();
  CHECK_TRUE(src.poll(f) == CaptureResult::NotStreaming);
  CHECK_TRUE(src.start().is_ok());
  CHECK_TRUE(src.poll(f) == CaptureResult::Frame);
  CHECK_EQUAL(0u, f.sequence);
}

TEST_GROUP(FileSourceFolder) {
  std::string dir;
  bool ready = false;
  void setup() override {
    if (!opencv_or_skip("FileSourceFolder")) return;
    dir = t::make_temp_dir();
    CHECK_FALSE(dir.empty());
    // Names sort as 0..4; colours encode the index in red.
    for (int i = 0; i < 5; ++i) {
      CHECK_TRUE(t::write_ppm(dir + "/img_" + std::to_string(i) + ".ppm", 8, 6,
                              static_cast<unsigned char>(10 * i + 10), 100, 200));
    }
    CHECK_TRUE(t::write_text(dir + "/notes.txt", "not an image\n"));  // ignored: not an image name
    ready = true;
  }
  void teardown() override {
    t::remove_tree(dir);
  }
};

TEST(FileSourceFolder, PlaysImagesInNameOrderAsBgr) {
  if (!ready) return;
  FileSource src;
  CameraConfig cfg = fast(dir);
  cfg.fps = 10;
  CHECK_TRUE(src.configure(cfg).is_ok());
  CHECK_EQUAL(5L, src.frame_count());
  DOUBLES_EQUAL(0.1, src.native_period(), 1e-9);
  CHECK_TRUE(src.start().is_ok());
  Frame f;
  for (int i = 0; i < 5; ++i) {
    CHECK_TRUE(src.poll(f) == CaptureResult::Frame);
    CHECK_EQUAL(8, f.width);
    CHECK_EQUAL(6, f.height);
    // BGR order: 200, 100, red.
    CHECK_EQUAL(200, f.data[0]);
    CHECK_EQUAL(100, f.data[1]);
    CHECK_EQUAL(10 * i + 10, f.data[2]);
    const std::uint8_t* last_pixel = f.data + 5 * f.stride + 7 * 3;
    CHECK_EQUAL(10 * i + 10, last_pixel[2]);
  }
  CHECK_TRUE(src.poll(f) == CaptureResult::EndOfStream);
}

TEST(FileSourceFolder, LoopsWhenAsked) {
  if (!ready) return;
  FileSource src;
  CameraConfig cfg = fast(dir);
  cfg.loop = true;
  CHECK_TRUE(src.configure(cfg).is_ok());
  CHECK_TRUE(src.start().is_ok());
  Frame f;
  for (int i = 0; i < 7; ++i) CHECK_TRUE(src.poll(f) == CaptureResult::Frame);
  CHECK_EQUAL(6u, f.sequence);
  CHECK_EQUAL(20, f.data[2]);  // the 7th frame is image 1 again
}

// Pacing, measured loosely: frame n is released no earlier than n periods after start(), and
// the whole run takes less than twice the nominal time.
TEST(FileSourceFolder, NativeRatePacing) {
  if (!ready) return;
  FileSource src;
  CameraConfig cfg = fast(dir);
  cfg.fps = 10;
  cfg.native_rate = true;
  CHECK_TRUE(src.configure(cfg).is_ok());
  const Nanos t0 = ace::monotonic_now();
  CHECK_TRUE(src.start().is_ok());
  Frame f;
  CHECK_TRUE(src.wait(f, t0 + ace::kNanosPerSecond) == CaptureResult::Frame);
  CHECK_TRUE(src.poll(f) == CaptureResult::None);  // the next one is 100 ms away
  for (int i = 1; i < 4; ++i) {
    CHECK_TRUE(src.wait(f, t0 + 5 * ace::kNanosPerSecond) == CaptureResult::Frame);
  }
  const Nanos elapsed = ace::monotonic_now() - t0;
  const Nanos nominal = 3 * 100 * ace::kNanosPerMilli;
  CHECK_TRUE(elapsed >= nominal);
  CHECK_TRUE(elapsed < 2 * nominal);
  // A deadline that comes before the next frame ends wait() with None.
  CHECK_TRUE(src.wait(f, ace::monotonic_now() + 10 * ace::kNanosPerMilli) == CaptureResult::None);
}

TEST(FileSourceFolder, ErrorMessages) {
  if (!ready) return;
  FileSource src;
  ace::Status s = src.configure(fast(dir + "/missing.mp4"));
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(text_mentions(s.message(), "no such file or folder"));
  const std::string empty = dir + "/empty";
  std::filesystem::create_directory(empty);
  s = src.configure(fast(empty));
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(text_mentions(s.message(), "holds no images"));
  s = src.configure(fast(dir + "/notes.txt"));
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(text_mentions(s.message(), "cannot open it as a video"));
  CHECK_FALSE(src.start().is_ok());
}
