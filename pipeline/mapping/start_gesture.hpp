#pragma once
// Start gesture: every enabled arm's hand held flat and still for N consecutive frames. A hand
// is flat when the mean over the five fingers of the angle between (tip - wrist) and
// (base - wrist) lies inside (flat_min, flat_max); still when its wrist moved less than
// max_step_position and turned less than max_step_rotation since the previous frame. The wrist
// here is the exoskeleton's measured wrist pose, so the stillness test really tests stillness.

#include "pipeline/mapping/mapping_config.hpp"
#include "pipeline/mapping/pose.hpp"

namespace ace::mapping {

// Mean tip/base angle [rad] over tips 4, 8, 12, 16, 20 and bases 1, 5, 9, 13, 17 seen from
// landmark 0; NaN when a finger vector has zero length or a point is not finite.
double mean_finger_angle(const HandKeypoints& hand);

struct GestureArm {
  bool enabled = false;  // arm takes part in the gesture
  bool present = false;  // wrist pose and hand seen this frame
  Pose wrist;
  const HandKeypoints* hand = nullptr;
};

class StartGesture {
 public:
  // The config must have passed validate().
  explicit StartGesture(const StartGestureConfig& config = {}) : config_(config) {}
  void reset();
  // Returns true once the gesture is complete (and stays true until reset). Frames where an
  // enabled arm is missing are skipped: they neither count nor reset the progress.
  bool update(const GestureArm& left, const GestureArm& right);
  double progress() const { return static_cast<double>(accepted_) / config_.frames; }
  bool complete() const { return complete_; }

 private:
  bool arm_accepts(const GestureArm& arm, int index) const;

  StartGestureConfig config_;
  int accepted_ = 0;
  bool complete_ = false;
  bool have_previous_ = false;
  Pose previous_[2];
};

}  // namespace ace::mapping
