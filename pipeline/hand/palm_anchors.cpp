#include "pipeline/hand/palm_anchors.hpp"

#include <cmath>

namespace ace::hand {
namespace {

// SsdAnchorsCalculator's loop, reduced to what fixed_anchor_size needs: consecutive layers with
// equal strides are merged, each contributing (aspect ratios + interpolated scale) = 2 anchors
// per cell.
PalmAnchors generate() {
  constexpr int kInputSize = 192;
  constexpr int kStrides[] = {8, 16, 16, 16};
  constexpr int kLayers = 4;
  constexpr float kAnchorOffset = 0.5f;
  PalmAnchors anchors{};
  std::size_t n = 0;
  int layer = 0;
  while (layer < kLayers) {
    int last = layer;
    int per_cell = 0;
    while (last < kLayers && kStrides[last] == kStrides[layer]) {
      per_cell += 2;
      ++last;
    }
    const int map = static_cast<int>(std::ceil(static_cast<float>(kInputSize) / kStrides[layer]));
    for (int y = 0; y < map; ++y) {
      for (int x = 0; x < map; ++x) {
        for (int a = 0; a < per_cell && n < anchors.size(); ++a) {
          anchors[n].x = (static_cast<float>(x) + kAnchorOffset) / static_cast<float>(map);
          anchors[n].y = (static_cast<float>(y) + kAnchorOffset) / static_cast<float>(map);
          ++n;
        }
      }
    }
    layer = last;
  }
  return anchors;
}

}  // namespace

const PalmAnchors& palm_anchors() {
  static const PalmAnchors anchors = generate();
  return anchors;
}

}  // namespace ace::hand
