// The camera stage over the file source (an image folder): lifecycle, conversion to RGB,
// one frame per step or newest-wins draining, the stale fault and end of stream, and the
// published status. The V4L2 side (lost device, allocation-free steps) runs in test/vm_v4l2.

#include <string>

#include "hal/camera/camera_stage.hpp"
#include "hal/camera/file_source.hpp"
#include "test/camera/camera_test_util.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::camera;
using ace::CycleInfo;
using ace::kNanosPerMilli;
using ace::Nanos;

namespace {

CycleInfo at(Nanos t) {
  CycleInfo c;
  c.start = t;
  return c;
}

}  // namespace

TEST_GROUP(CameraStage) {
  std::string dir;
  void setup() override {
    dir = test::make_temp_dir();
    CHECK_FALSE(dir.empty());
    // Three frames: red, green, blue (PPM is RGB on disk).
    CHECK_TRUE(test::write_ppm(dir + "/0.ppm", 32, 16, 200, 10, 10));
    CHECK_TRUE(test::write_ppm(dir + "/1.ppm", 32, 16, 10, 200, 10));
    CHECK_TRUE(test::write_ppm(dir + "/2.ppm", 32, 16, 10, 10, 200));
  }
  void teardown() override {
    test::remove_tree(dir);
  }
  CameraConfig config() const {
    CameraConfig cfg;
    cfg.device = dir;
    cfg.width = 0;
    cfg.height = 0;
    cfg.native_rate = false;
    return cfg;
  }
};

TEST(CameraStage, OneFramePerStepConvertedToRgbThenEndOfStreamGoesStale) {
  if (!FileSource::available()) return test::skip_because("CameraStage", "no OpenCV");
  FileSource src;
  CameraStageOptions opt;
  opt.output = PixelFormat::Rgb24;
  opt.drain = false;
  opt.stale_after = 100 * kNanosPerMilli;
  CameraStage stage(src, config(), opt);
  STRCMP_EQUAL("camera", stage.name());
  ace::Status s = stage.configure();
  CHECK_TRUE_TEXT(s.is_ok(), s.message().c_str());
  CHECK_TRUE(stage.activate().is_ok());
  ace::LatestValue<CameraStatus> channel;
  stage.publish_to(&channel);
  const Nanos t0 = ace::monotonic_now();
  const int red[3] = {200, 10, 10}, green[3] = {10, 200, 10}, blue[3] = {10, 10, 200};
  const int* expected[3] = {red, green, blue};
  for (int i = 0; i < 3; ++i) {
    stage.step(at(t0 + i * kNanosPerMilli));
    CHECK_TRUE(stage.fresh());
    const Frame& f = stage.frame();
    CHECK_TRUE(f.format == PixelFormat::Rgb24);
    CHECK_EQUAL(32, f.width);
    CHECK_EQUAL(static_cast<std::uint32_t>(i), f.sequence);
    for (int c = 0; c < 3; ++c) CHECK_EQUAL(expected[i][c], f.data[5 * f.stride + 7 * 3 + c]);
    CHECK_EQUAL(0u, stage.status().faults);
  }
  stage.step(at(t0 + 3 * kNanosPerMilli));
  CHECK_FALSE(stage.fresh());
  CHECK_TRUE(stage.status().end_of_stream);
  CHECK_FALSE(stage.fault(CameraFault::Stale));
  stage.step(at(t0 + 2 * kNanosPerMilli + 101 * kNanosPerMilli));
  CHECK_TRUE(stage.fault(CameraFault::Stale));
  CHECK_EQUAL(3u, stage.status().frames);
  CameraStatus seen;
  CHECK_TRUE(channel.read_new(seen));
  CHECK_EQUAL(3u, seen.frames);
  CHECK_EQUAL(camera_fault_bit(CameraFault::Stale), seen.faults);
  CHECK_EQUAL(5u, channel.writes());
  char names[64];
  format_camera_faults(seen.latched, names, sizeof names);
  STRCMP_EQUAL("camera_stale", names);
  stage.deactivate();
  stage.shutdown();
}

TEST(CameraStage, DrainingKeepsTheNewestReadyFrame) {
  if (!FileSource::available()) return test::skip_because("CameraStage", "no OpenCV");
  FileSource src;
  CameraStage stage(src, config());  // raw BGR frames, draining on
  CHECK_TRUE(stage.configure().is_ok());
  CHECK_TRUE(stage.activate().is_ok());
  stage.step(at(ace::monotonic_now()));
  CHECK_TRUE(stage.fresh());
  CHECK_EQUAL(2u, stage.frame().sequence);
  CHECK_TRUE(stage.frame().format == PixelFormat::Bgr24);
  CHECK_EQUAL(200, stage.frame().data[0]);  // blue, in BGR order
  CHECK_EQUAL(2u, stage.status().skipped);
  CHECK_EQUAL(1u, stage.status().frames);
}

TEST(CameraStage, ConfigureErrorsAreClear) {
  FileSource src;
  CameraConfig cfg = config();
  cfg.device = dir + "/missing";
  CameraStage stage(src, cfg);
  const ace::Status s = stage.configure();
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE_TEXT(s.message().find("missing") != std::string::npos, s.message().c_str());
  CameraStageOptions bad;
  bad.output = PixelFormat::Yuyv;
  CameraStage stage2(src, config(), bad);
  CHECK_FALSE(stage2.configure().is_ok());
}

TEST(CameraStage, FaultNamesAndMessages) {
  STRCMP_EQUAL("camera_lost", camera_fault_info(CameraFault::Lost).name);
  char out[80];
  format_camera_faults(camera_fault_bit(CameraFault::Lost) | camera_fault_bit(CameraFault::Dropped),
                       out, sizeof out);
  STRCMP_EQUAL("camera_lost,camera_dropped", out);
  format_camera_faults(0, out, sizeof out);
  STRCMP_EQUAL("none", out);
  format_camera_faults(camera_fault_bit(CameraFault::Corrupt), out, 8);
  STRCMP_EQUAL("camera_", out);
}
