#pragma once
// Reference landmarks written by scripts/mediapipe-oracle (MediaPipe Hands in a browser), one
// CSV line per frame:
//   frame,0                                            no hand
//   frame,1,Label,score,x0,y0,z0,...,x20,y20,z20,wx0,wy0,wz0,...,wz20
// x, y normalised to the image; world landmarks in metres. The parser checks every field.

#include <string>
#include <string_view>
#include <vector>

#include "firmware_like/status.hpp"
#include "pipeline/hand/hand_landmarks.hpp"

namespace ace::hand {

struct ReferenceFrame {
  int frame = 0;
  bool hand = false;
  HandLabel label = HandLabel::kLeft;
  float label_score = 0;
  HandPoints image{};  // normalised x, y; MediaPipe's z
  HandPoints world{};  // metres
};

// Frames must be numbered 0, 1, 2, ... in order.
Status parse_reference_landmarks(std::string_view text, std::vector<ReferenceFrame>& out);
Status load_reference_landmarks(const std::string& path, std::vector<ReferenceFrame>& out);

}  // namespace ace::hand
