#pragma once
// Vision loop: one camera's hand. Takes a frame's wrist-frame keypoints (the scripted operator
// hand, or the tracker on a video), retargets them onto the robot hand when the arm carries one
// (published as each joint's opening, 0 closed .. 1 open, as the hand backends take it),
// and publishes the newest result, stamped with the capture time, on a latest-value channel the
// control loop reads without waiting. A frame without a hand publishes present = false; the
// control loop then holds the hand's last target.

#include <atomic>
#include <memory>
#include <string>

#include "firmware_like/stage.hpp"
#include "pipeline/app/app_faults.hpp"
#include "pipeline/app/latency.hpp"
#include "pipeline/app/messages.hpp"
#include "pipeline/app/run_config.hpp"
#include "pipeline/retarget/vector_retargeter.hpp"

namespace ace::app {

struct HandStageConfig {
  const char* name = "hand";
  HandSource source = HandSource::scripted;
  EndEffector effector = EndEffector::none;  // of the robot arm this hand drives
  bool robot_left = false;                   // which robot hand model to retarget onto
  double phase_s = 2.0;
  double script_offset_s = 0.0;  // the two scripted hands need not move in step
};

class HandStage final : public Stage {
 public:
  HandStage(HandStageConfig config, HandChannel& out, LatencyTelemetry& telemetry)
      : config_(config), out_(out), telemetry_(telemetry) {}
  const char* name() const noexcept override { return config_.name; }
  Status configure() override;
  Status activate() override;
  void step(const CycleInfo& cycle) noexcept override;

  // Any thread: the operator's hand leaves (false) or enters (true) the camera's view.
  void set_hand_visible(bool visible) noexcept {
    visible_.store(visible, std::memory_order_relaxed);
  }
  int joint_count() const noexcept { return joints_; }
  const retarget::VectorRetargeter* retargeter() const noexcept { return retargeter_.get(); }

 private:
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
};

}  // namespace ace::app
