#pragma once
// The recorder's place in the control loop: the last stage of the loop, offering what the
// stages before it produced this cycle. They fill the RecordFrame directly (same thread, fixed
// order, so no channel is needed) and mark exoskeleton and hand readings fresh when a new one
// arrived; this stage copies them into the recorder's rings. It never waits on disk: a full
// ring drops the record and counts it.

#include "firmware_like/stage.hpp"
#include "pipeline/recorder/record_sink.hpp"

namespace ace::recorder {

struct RecordFrame {
  ControlRecord control;  // every cycle; stamp_ns 0 means "stamp with the cycle start"
  ExoRecord exo;
  bool exo_fresh = false;
  HandRecord hand;
  bool hand_fresh = false;
};

class RecorderStage final : public Stage {
 public:
  explicit RecorderStage(RecordSink& sink) : sink_(sink) {}
  const char* name() const noexcept override { return "recorder"; }
  void step(const CycleInfo& cycle) noexcept override;

  // Filled by the stages that run before this one in the same loop.
  RecordFrame& frame() noexcept { return frame_; }

 private:
  RecordSink& sink_;
  RecordFrame frame_;
};

}  // namespace ace::recorder
