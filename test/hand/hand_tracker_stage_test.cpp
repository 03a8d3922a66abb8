// The tracker stage behind the camera stage: frames of the reference video (then blank ones)
// come from an in-memory camera source, the stage publishes stamped keypoints to a
// latest-value channel, raises hand_lost when the hand goes, and its step allocates nothing.

#include <memory>
#include <string>
#include <vector>

#include "firmware_like/alloc_guard.hpp"
#include "hal/camera/camera_stage.hpp"
#include "pipeline/hand/hand_tracker_stage.hpp"
#include "pipeline/hand/video_frames.hpp"
#include "test/hand/test_data.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;
using ace::CycleInfo;
using ace::Nanos;
using ace::Status;

namespace {

// Serves preloaded RGB24 frames, one per poll, stamped 1 ms apart from a fixed start.
class MemorySource final : public ace::camera::CameraSource {
 public:
  std::vector<std::vector<std::uint8_t>> frames;
  int width = 0, height = 0;

  Status configure(const ace::camera::CameraConfig&) override {
    negotiated_.width = width;
    negotiated_.height = height;
    negotiated_.stride = 3 * width;
    negotiated_.format = ace::camera::PixelFormat::Rgb24;
    return Status::ok();
  }
  Status start() override {
    next_ = 0;
    streaming_ = true;
    return Status::ok();
  }
  void stop() noexcept override { streaming_ = false; }
  ace::camera::CaptureResult poll(ace::camera::Frame& f) noexcept override {
    if (!streaming_) return ace::camera::CaptureResult::NotStreaming;
    if (next_ >= frames.size()) return ace::camera::CaptureResult::EndOfStream;
    f.format = ace::camera::PixelFormat::Rgb24;
    f.width = width;
    f.height = height;
    f.stride = 3 * width;
    f.bytes = frames[next_].size();
    f.data = frames[next_].data();
    f.timestamp = kStart + static_cast<Nanos>(next_) * ace::kNanosPerMilli;
    f.sequence = static_cast<std::uint32_t>(next_);
    ++next_;
    return ace::camera::CaptureResult::Frame;
  }
  ace::camera::CaptureResult wait(ace::camera::Frame& f, Nanos) noexcept override {
    return poll(f);
  }
  const ace::camera::Negotiated& negotiated() const noexcept override { return negotiated_; }
  ace::camera::CameraError last_error() const noexcept override {
    return ace::camera::CameraError::None;
  }

  static constexpr Nanos kStart = 5'000'000'000;

 private:
  ace::camera::Negotiated negotiated_;
  std::size_t next_ = 0;
  bool streaming_ = false;
};

constexpr int kHandFrames = 8;
constexpr int kBlankFrames = 3;

}  // namespace

TEST_GROUP(HandTrackerStage){};

TEST(HandTrackerStage, PublishesStampedKeypointsAndRaisesHandLost) {
  const char* test = "PublishesStampedKeypointsAndRaisesHandLost";
  if (!ace::hand::test::inference_available(test)) return;
  if (ace::hand::test::model_path("hand_landmark_full.tflite").empty()) {
    ace::hand::test::skip_because(test, "models absent: run scripts/fetch-models");
    return;
  }
  std::string why;
  const std::string video_path = ace::hand::test::reference_video(why);
  if (video_path.empty()) {
    ace::hand::test::skip_because(test, why);
    return;
  }
  auto source = std::make_unique<MemorySource>();
  VideoFrames video;
  CHECK(video.open(video_path).is_ok());
  for (int i = 0; i < kHandFrames; ++i) {
    CHECK(video.next());
    const RgbImageView v = video.frame();
    source->frames.emplace_back(v.data, v.data + v.stride * static_cast<std::size_t>(v.height));
    source->width = v.width;
    source->height = v.height;
  }
  for (int i = 0; i < kBlankFrames; ++i) source->frames.emplace_back(source->frames[0].size(), 90);

  ace::camera::CameraStageOptions copt;
  copt.output = ace::camera::PixelFormat::Rgb24;
  copt.drain = false;
  ace::camera::CameraStage camera(*source, ace::camera::CameraConfig{}, copt);
  auto channel = std::make_unique<ace::LatestValue<HandKeypointsMessage>>();
  HandStageConfig config;
  if (const char* dir = std::getenv("ACE_MODEL_DIR"); dir != nullptr && *dir != '\0') {
    config.model_dir = dir;
  }
  auto stage = std::make_unique<HandTrackerStage>(camera, *channel, config);
  STRCMP_EQUAL("hand", stage->name());
  Status s = camera.configure();
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  s = stage->configure();
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  CHECK(camera.activate().is_ok());
  CHECK(stage->activate().is_ok());
  CHECK(stage->fault(HandFault::Lost));  // nothing seen yet

  auto message = std::make_unique<HandKeypointsMessage>();
  CycleInfo cycle;
  for (int i = 0; i < kHandFrames + kBlankFrames; ++i) {
    cycle.start = ace::monotonic_now();
    camera.step(cycle);
    CHECK(camera.fresh());
    std::uint64_t allocations = 0;
    {
      const ace::alloc::Scope scope;
      stage->step(cycle);
      allocations = scope.allocations();
    }
    LONGS_EQUAL(0, allocations);
    CHECK(channel->read_new(*message));
    const Nanos stamp = MemorySource::kStart + i * ace::kNanosPerMilli;
    LONGS_EQUAL(stamp, message->header.stamp_ns);  // the capture time, not the step time
    LONGS_EQUAL(i + 1, message->header.seq);
    LONGS_EQUAL(i, message->payload.camera_sequence);
    const HandKeypoints& k = message->payload;
    if (i < kHandFrames) {
      CHECK_FALSE(k.hold);
      CHECK(k.present);
      CHECK_FALSE(stage->fault(HandFault::Lost));
      LONGS_EQUAL(0, k.faults);
      DOUBLES_EQUAL(0, k.wrist[0].x, 1e-6);
      // Middle MCP about 8-10 cm from the wrist.
      const double d = std::sqrt(k.wrist[9].x * k.wrist[9].x + k.wrist[9].y * k.wrist[9].y +
                                 k.wrist[9].z * k.wrist[9].z);
      DOUBLES_EQUAL(0.09, d, 0.025);
    } else {
      CHECK(k.hold);
      CHECK_FALSE(k.present);
      CHECK(stage->fault(HandFault::Lost));
      CHECK((k.faults & hand_fault_bit(HandFault::Lost)) != 0);
      // The last good keypoints stay in the message.
      CHECK(k.wrist[9].z != 0 || k.wrist[9].x != 0);
    }
    // Nothing new until the next frame.
    CHECK_FALSE(channel->read_new(*message));
  }
  const HandStageCounters& c = stage->counters();
  LONGS_EQUAL(kHandFrames + kBlankFrames, c.frames);
  LONGS_EQUAL(kHandFrames, c.with_hand);
  LONGS_EQUAL(1, c.lost_events);
  CHECK(c.detections >= 1 + kBlankFrames - 1);  // the first frame and the blank ones after the loss
  // No frame: the stage does nothing.
  cycle.start = ace::monotonic_now();
  camera.step(cycle);
  CHECK_FALSE(camera.fresh());
  stage->step(cycle);
  CHECK_FALSE(channel->read_new(*message));
  CHECK(stage->latched_faults() & hand_fault_bit(HandFault::Lost));
}

TEST(HandTrackerStage, FaultNamesAndConfigureErrors) {
  char buf[96];
  format_hand_faults(0, buf, sizeof buf);
  STRCMP_EQUAL("none", buf);
  format_hand_faults(hand_fault_bit(HandFault::Lost) | hand_fault_bit(HandFault::NoFrame), buf,
                     sizeof buf);
  STRCMP_EQUAL("hand_lost,hand_no_frame", buf);
  STRCMP_EQUAL("hand_wrong_side", hand_fault_info(HandFault::WrongSide).name);
  format_hand_faults(7, buf, 6);
  STRCMP_EQUAL("hand_", buf);

  MemorySource source;
  ace::camera::CameraStage camera(source, ace::camera::CameraConfig{});
  ace::LatestValue<HandKeypointsMessage> channel;
  HandStageConfig config;
  config.model_dir = "/nonexistent";
  HandTrackerStage stage(camera, channel, config);
  const Status s = stage.configure();
  CHECK_FALSE(s.is_ok());
  CHECK_TEXT(s.message().find("stage 'hand'") != std::string::npos, s.message().c_str());
}
