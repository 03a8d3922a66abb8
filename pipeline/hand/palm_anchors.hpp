#pragma once
// SSD anchor centres of the MediaPipe palm detector (palm_detection_cpu.pbtxt options:
// 4 layers, strides 8/16/16/16, 192x192 input, aspect ratio 1, fixed anchor size).
//
// With a fixed anchor size every anchor is 1x1, so only centres matter. Layers with the same
// stride share one feature map: the 24x24 map gets 2 anchors per cell, the 12x12 map 6.

#include <array>
#include <cstddef>

namespace ace::hand {

struct AnchorCentre {
  float x = 0;
  float y = 0;
};

inline constexpr std::size_t kPalmAnchorCount = 2016;

using PalmAnchors = std::array<AnchorCentre, kPalmAnchorCount>;

// Generated from the calculator options, in the row order of the model's outputs.
const PalmAnchors& palm_anchors();

}  // namespace ace::hand
