#pragma once
// Agreement of the tracker with reference landmarks, frame by frame: the hand/no-hand
// decision, and on frames where both see a hand the mean distance of the 21 image landmarks
// (pixels) and of the 21 world landmarks (millimetres).

#include "pipeline/hand/hand_tracker.hpp"
#include "pipeline/hand/reference_landmarks.hpp"

namespace ace::hand {

struct LandmarkAccuracy {
  int frames = 0;
  int presence_agreed = 0;
  int compared = 0;  // frames where both found a hand
  double px_sum = 0;
  double world_mm_sum = 0;
  double worst_px = 0;  // the largest per-frame mean
  double worst_world_mm = 0;

  void add(const HandResult& mine, const ReferenceFrame& ref, int width, int height);
  double mean_px() const { return compared > 0 ? px_sum / compared : 0; }
  double mean_world_mm() const { return compared > 0 ? world_mm_sum / compared : 0; }
  double presence_agreement() const {
    return frames > 0 ? static_cast<double>(presence_agreed) / frames : 0;
  }
};

}  // namespace ace::hand
