#include "pipeline/recorder/recorder_stage.hpp"

namespace ace::recorder {

void RecorderStage::step(const CycleInfo& cycle) noexcept {
  const bool fresh_exo = frame_.exo_fresh, fresh_hand = frame_.hand_fresh;
  // Freshness is per cycle whether or not an episode is running.
  frame_.exo_fresh = frame_.hand_fresh = false;
  if (!sink_.recording()) return;
  const Nanos stamp = frame_.control.stamp_ns != 0 ? frame_.control.stamp_ns : cycle.start;
  const Nanos given = frame_.control.stamp_ns;
  frame_.control.stamp_ns = stamp;
  (void)sink_.offer(frame_.control);
  frame_.control.stamp_ns = given;
  if (fresh_exo) (void)sink_.offer(frame_.exo);
  if (fresh_hand) (void)sink_.offer(frame_.hand);
}

}  // namespace ace::recorder
