#include "pipeline/hand/landmark_accuracy.hpp"

#include <algorithm>
#include <cmath>

namespace ace::hand {

void LandmarkAccuracy::add(const HandResult& mine, const ReferenceFrame& ref, int width,
                           int height) {
  ++frames;
  if (mine.hand_present == ref.hand) ++presence_agreed;
  if (!mine.hand_present || !ref.hand) return;
  ++compared;
  double px = 0, mm = 0;
  for (std::size_t i = 0; i < kHandLandmarks; ++i) {
    const double dx = mine.image[i].x - ref.image[i].x * width;
    const double dy = mine.image[i].y - ref.image[i].y * height;
    px += std::sqrt(dx * dx + dy * dy);
    const double wx = mine.world[i].x - ref.world[i].x;
    const double wy = mine.world[i].y - ref.world[i].y;
    const double wz = mine.world[i].z - ref.world[i].z;
    mm += 1000.0 * std::sqrt(wx * wx + wy * wy + wz * wz);
  }
  px /= kHandLandmarks;
  mm /= kHandLandmarks;
  px_sum += px;
  world_mm_sum += mm;
  worst_px = std::max(worst_px, px);
  worst_world_mm = std::max(worst_world_mm, mm);
}

}  // namespace ace::hand
