#pragma once
// Vision loop: one camera's hand. Takes a frame's wrist-frame keypoints (the scripted operator
// hand, or the tracker on a video), retargets them onto the robot hand when the arm carries one
// (published as each joint's opening, 0 closed .. 1 open, as the hand backends take it),
// and publishes the newest result, stamped with the capture time, on a latest-value channel the
// control loop reads without waiting. A frame without a hand publishes present = false; the
// control loop then holds the hand's last target.
//
// Sources: scripted (app/run/scripted_hand.hpp, one message per cycle), video or camera:
// the hand tracker (pipeline/hand/hand_tracker.hpp) on the newest frame of this stage's own
// FrameFeeder, at most one tracker pass per cycle, one message per new frame, stamped with the
// frame's capture time. The models load, the camera opens and the feeder's ring is allocated at
// configure(); step() allocates nothing. While a live camera is lost the stage raises
// camera_lost (and publishes nothing: the hand goes stale and holds).
//
// Recording (record_frames()): each frame the tracker takes is also offered, scaled to the
// recording size by the feeder's thread, to one camera stream of the recorder; the vision loop
// is that stream's only producer, and a full ring drops the frame and counts it.

#include <atomic>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/run/app_faults.hpp"
#include "app/run/frame_feeder.hpp"
#include "app/run/latency.hpp"
#include "app/run/messages.hpp"
#include "app/run/run_config.hpp"
#include "firmware_like/stage.hpp"
#include "pipeline/hand/hand_tracker.hpp"
#include "pipeline/retarget/vector_retargeter.hpp"

namespace ace::app {

struct HandStageConfig {
  const char* name = "hand";
  HandSource source = HandSource::scripted;
  EndEffector effector = EndEffector::none;  // of the robot arm this hand drives
  bool robot_left = false;                   // which robot hand model to retarget onto
  double phase_s = 2.0;
  double script_offset_s = 0.0;  // the two scripted hands need not move in step
  // source video or camera: input.video, or input.device in its mode
  HandInputSettings input;
  std::string model_dir;  // "": the models installed with ace (resolve_model_dir)
  HandModel model = HandModel::full;
  std::optional<HandModel> detector;                   // the palm detector's model; unset: `model`
  bool split_detection = false;                        // HandTrackerOptions::split_detection
  int threads = 1;                                     // inference threads of the tracker
  hand::Precision precision = hand::Precision::kFp32;  // the landmark model's (hand.precision)
  bool custom_models = false;                          // skip the model files' SHA-256 check
  AppFaults* faults = nullptr;                         // camera_lost goes here (optional)
  // Where this camera reports camera_lost among the run's cameras (with `faults`).
  FaultSiteMask* lost_cameras = nullptr;
  unsigned camera_site = 0;
  Latency latency = Latency::hand_right;  // this camera's own channel: one thread records each
  hand::HandSide tracked_side = hand::HandSide::kRight;
  int ring_capacity = 6;  // frames: 5 queued (167 ms at 30 fps) while the vision loop is held up
};

struct HandTrackingCounters {
  std::uint64_t frames = 0;     // camera frames tracked
  std::uint64_t with_hand = 0;  // of which gave a usable hand
  std::uint64_t detections = 0;
  Nanos tracker_total = 0;  // time in the tracker, summed over the frames
  Nanos tracker_max = 0;
};

class HandStage final : public Stage {
 public:
  HandStage(HandStageConfig config, HandChannel& out, LatencyTelemetry& telemetry)
      : config_(config), out_(out), telemetry_(telemetry) {}
  const char* name() const noexcept override { return config_.name; }
  Status configure() override;
  Status activate() override;
  void step(const CycleInfo& cycle) noexcept override;
  void deactivate() noexcept override;
  void shutdown() noexcept override;

  // Any thread: the operator's hand leaves (false) or enters (true) the camera's view.
  void set_hand_visible(bool visible) noexcept {
    visible_.store(visible, std::memory_order_relaxed);
  }
  // Before configure() (RecordBridge::start), source video or camera: the frames this stage tracks
  // go to camera `camera` of `sink`, scaled to width x height.
  void record_frames(recorder::RecordSink& sink, std::size_t camera, int width,
                     int height) noexcept {
    record_sink_ = &sink;
    record_camera_ = camera;
    record_width_ = width;
    record_height_ = height;
  }
  // Before start, source video or camera: a preview of the tracked frames with their landmarks
  // goes to `channel`, at most one per `interval`.
  void set_preview_channel(PreviewChannel* channel, Nanos interval) noexcept {
    preview_channel_ = channel;
    preview_interval_ = interval;
  }
  const HandStageConfig& settings() const noexcept { return config_; }
  int joint_count() const noexcept { return joints_; }
  const retarget::VectorRetargeter* retargeter() const noexcept { return retargeter_.get(); }
  // Source video or camera (null otherwise). Counters: the vision loop's thread, or after stop.
  const FrameFeeder* feeder() const noexcept { return feeder_.get(); }
  const HandTrackingCounters& tracking() const noexcept { return tracking_; }
  // The tracker's result on the last camera frame (wrist-frame keypoints, presence).
  const hand::HandResult& last_result() const noexcept { return result_; }

 private:
  void step_scripted(const CycleInfo& cycle) noexcept;
  void step_tracked() noexcept;
  // Fills the keypoints from keypoints_ and the retargeted joints; present false when the
  // retargeting fails.
  void fill(HandFrame& f) noexcept;
  void publish(HandMsg& msg, Nanos cycle_start, Nanos capture) noexcept;
  void publish_preview(const FeedFrame& frame) noexcept;

  HandStageConfig config_;
  HandChannel& out_;
  LatencyTelemetry& telemetry_;
  std::unique_ptr<retarget::VectorRetargeter> retargeter_;
  retarget::HandConfig q_;
  int joints_ = 0;
  std::atomic<bool> visible_{true};
  Nanos t0_ = 0;
  bool started_ = false;
  SequenceCounter seq_;
  hand::HandPoints keypoints_{};
  std::unique_ptr<FrameFeeder> feeder_;
  std::uint64_t losses_seen_ = 0;
  std::unique_ptr<hand::HandTracker> tracker_;
  hand::HandResult result_;
  HandTrackingCounters tracking_;
  recorder::RecordSink* record_sink_ = nullptr;
  std::size_t record_camera_ = 0;
  int record_width_ = 0, record_height_ = 0;
  PreviewChannel* preview_channel_ = nullptr;
  Nanos preview_interval_ = 0;
  Nanos last_preview_ = 0;
  std::unique_ptr<CameraPreview> preview_;  // made at configure: too large for the loop's stack
};

// One summary line for a camera-fed hand stage (video or live): frames, hands found, tracker
// time, ring counters; for a live camera also driver drops, corrupt frames, losses, reconnects.
void print_camera_summary(std::FILE* out, const HandStage& stage);

}  // namespace ace::app
