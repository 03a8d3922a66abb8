// mmap streaming from the kernel's vivid driver: frame contents and sizes, driver timestamps
// on CLOCK_MONOTONIC at the negotiated rate, sequence gaps counted as drops, and a capture loop
// that does not allocate once configured.

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "firmware_like/alloc_guard.hpp"
#include "hal/camera/frame_converter.hpp"
#include "hal/camera/v4l2_camera.hpp"
#include "test/vm_v4l2/vivid_util.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::camera;
using ace::kNanosPerMilli;
using ace::kNanosPerSecond;
using ace::monotonic_now;
using ace::Nanos;

namespace {

CameraConfig vga(int fps) {
  CameraConfig cfg;
  cfg.device = test::vivid_capture_node();
  cfg.width = 640;
  cfg.height = 480;
  cfg.fps = fps;
  cfg.buffer_count = 4;
  return cfg;
}

void configure_and_start(V4l2Camera& cam, const CameraConfig& cfg) {
  ace::Status s = cam.configure(cfg);
  CHECK_TRUE_TEXT(s.is_ok(), s.message().c_str());
  s = cam.start();
  CHECK_TRUE_TEXT(s.is_ok(), s.message().c_str());
}

CaptureResult next_frame(V4l2Camera& cam, Frame& f) {
  return cam.wait(f, monotonic_now() + 2 * kNanosPerSecond);
}

}  // namespace

TEST_GROUP(VividStreaming){};

TEST(VividStreaming, FramesArriveWithMonotonicDriverStampsAtTheNegotiatedRate) {
  V4l2Camera cam;
  configure_and_start(cam, vga(25));
  const Negotiated& n = cam.negotiated();
  const double period = test::period_seconds(n.interval_num, n.interval_den);
  DOUBLES_EQUAL(0.04, period, 1e-12);
  constexpr int kFrames = 30;
  Nanos first = 0, last = 0;
  std::uint32_t last_seq = 0;
  std::uint64_t dropped = 0;
  for (int i = 0; i < kFrames; ++i) {
    Frame f;
    CHECK_TRUE(next_frame(cam, f) == CaptureResult::Frame);
    const Nanos now = monotonic_now();
    CHECK_TRUE(f.format == PixelFormat::Yuyv);
    CHECK_EQUAL(640, f.width);
    CHECK_EQUAL(480, f.height);
    CHECK_EQUAL(1280, f.stride);
    CHECK_EQUAL(n.frame_bytes, f.bytes);
    CHECK_TRUE(f.timestamp_source == TimestampSource::Driver);
    CHECK_FALSE(f.corrupt);
    // vivid stamps a frame at its nominal end, ahead of the moment it hands it out, so a stamp
    // may lie up to two periods in the future (by design, tolerated); a late dequeue on a
    // loaded machine is only bounded loosely.
    CHECK_TRUE_TEXT(
        f.timestamp - now < static_cast<Nanos>(2.0 * period * 1e9),
        ("stamp " + std::to_string(f.timestamp) + " vs now " + std::to_string(now)).c_str());
    CHECK_TRUE(now - f.timestamp < kNanosPerSecond);
    if (i == 0) {
      first = f.timestamp;
    } else {
      CHECK_TRUE(f.timestamp > last);
      CHECK_EQUAL(last_seq + 1 + f.dropped, f.sequence);
    }
    dropped += f.dropped;
    last = f.timestamp;
    last_seq = f.sequence;
  }
  // The stamps advance one period per sequence step (drops included).
  const double mean = static_cast<double>(last - first) * 1e-9 /
                      static_cast<double>(kFrames - 1 + static_cast<int>(dropped));
  DOUBLES_EQUAL(period, mean, 0.05 * period);
  CHECK_EQUAL(0u, cam.non_monotonic_stamps());
}

TEST(VividStreaming, PixelsAreVividsColourBarsAfterConversion) {
  V4l2Camera cam;
  configure_and_start(cam, vga(25));
  FrameConverter conv;
  CHECK_TRUE(conv.configure(640, 480, PixelFormat::Yuyv, PixelFormat::Rgb24).is_ok());
  Frame f, rgb;
  CHECK_TRUE(next_frame(cam, f) == CaptureResult::Frame);
  CHECK_TRUE(conv.convert(f, rgb) == ConvertResult::Ok);
  // vivid's default pattern: eight 75 % colour bars, left to right white, yellow, cyan, green,
  // magenta, red, blue, black (75 % of 255 = 191). Sampled at each bar's centre, low in the
  // image, away from the text overlay at the top.
  const int expected[8][3] = {{191, 191, 191}, {191, 191, 0}, {0, 191, 191}, {0, 191, 0},
                              {191, 0, 191},   {191, 0, 0},   {0, 0, 191},   {0, 0, 0}};
  for (int bar = 0; bar < 8; ++bar) {
    const int x = bar * 80 + 40, y = 400;
    const std::uint8_t* p = rgb.data + y * rgb.stride + x * 3;
    for (int c = 0; c < 3; ++c) {
      CHECK_TRUE_TEXT(std::abs(p[c] - expected[bar][c]) <= 12,
                      ("bar " + std::to_string(bar) + " channel " + std::to_string(c) + " = " +
                       std::to_string(p[c]))
                          .c_str());
    }
  }
}

TEST(VividStreaming, NotDequeuingForAWhileCountsTheLostFramesAsDrops) {
  V4l2Camera cam;
  configure_and_start(cam, vga(25));
  Frame f;
  CHECK_TRUE(next_frame(cam, f) == CaptureResult::Frame);
  const std::uint32_t seq0 = f.sequence;
  const Nanos t0 = f.timestamp;
  // Hold off for 25 periods: the 3 free buffers fill, and the driver drops what follows.
  usleep(1000 * 1000);
  std::vector<std::uint32_t> seqs;
  std::uint64_t dropped_sum = 0;
  Nanos t_end = t0;
  for (int i = 0; i < 8; ++i) {
    CHECK_TRUE(next_frame(cam, f) == CaptureResult::Frame);
    seqs.push_back(f.sequence);
    dropped_sum += f.dropped;
    t_end = f.timestamp;
  }
  // Independent count: the gaps in the sequence numbers seen.
  std::uint64_t gaps = 0;
  std::uint32_t prev = seq0;
  for (std::uint32_t s : seqs) {
    gaps += s - prev - 1;
    prev = s;
  }
  CHECK_EQUAL(gaps, dropped_sum);
  CHECK_EQUAL(gaps, f.dropped_total);
  // The number lost follows from the elapsed time: periods that passed minus frames delivered.
  const double periods = static_cast<double>(t_end - t0) * 1e-9 / 0.04;
  DOUBLES_EQUAL(periods - 8.0, static_cast<double>(gaps), 2.0);
  CHECK_TRUE(gaps >= 15);
}

TEST(VividStreaming, TheCaptureLoopDoesNotAllocateOnceConfigured) {
  V4l2Camera cam;
  configure_and_start(cam, vga(25));
  FrameConverter conv;
  CHECK_TRUE(conv.configure(640, 480, PixelFormat::Yuyv, PixelFormat::Rgb24).is_ok());
  Frame f, rgb;
  CHECK_TRUE(next_frame(cam, f) == CaptureResult::Frame);
  int frames = 0, polls = 0;
  std::uint64_t allocations = 0;
  const Nanos end = monotonic_now() + 400 * kNanosPerMilli;
  {
    const ace::alloc::Scope scope;
    while (monotonic_now() < end) {
      ++polls;
      if (cam.poll(f) == CaptureResult::Frame) {
        ++frames;
        if (conv.convert(f, rgb) != ConvertResult::Ok) break;
      } else {
        usleep(2000);
      }
    }
    if (cam.wait(f, monotonic_now() + kNanosPerSecond) == CaptureResult::Frame) ++frames;
    allocations = scope.allocations();
  }
  CHECK_TRUE(ace::alloc::guard_active());
  CHECK_EQUAL(0u, allocations);
  CHECK_TRUE(frames >= 2);
  CHECK_TRUE(polls > frames);
}

TEST(VividStreaming, StopAndStartAgainRestartsTheSequence) {
  V4l2Camera cam;
  configure_and_start(cam, vga(25));
  Frame f;
  for (int i = 0; i < 3; ++i) CHECK_TRUE(next_frame(cam, f) == CaptureResult::Frame);
  cam.stop();
  CHECK_TRUE(cam.poll(f) == CaptureResult::NotStreaming);
  CHECK_TRUE(cam.start().is_ok());
  CHECK_TRUE(next_frame(cam, f) == CaptureResult::Frame);
  CHECK_EQUAL(0u, f.dropped_total);
  CHECK_TRUE(f.sequence <= 1);
}
