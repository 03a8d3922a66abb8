#pragma once
// Keypoints in the wrist frame that mapping and retargeting consume (ACE's single-hand
// detector, as in dex-retargeting): wrist at the origin, axes fitted to the wrist (0), index
// MCP (5) and middle MCP (9), then the per-side operator-to-MANO rotation.
//
// With row vectors: out_i = (p_i - p_0) . F . OPERATOR2MANO, F = [x | n | z] where
//   n = normal of the plane through p0, p5, p9,
//   x = (p0 - p9) with its n component removed, normalised,
//   z = x cross n, with n and z flipped together when z . (p5 - p9) < 0.

#include "pipeline/hand/hand_landmarks.hpp"

namespace ace::hand {

enum class HandSide : std::uint8_t { kLeft, kRight };

// Rows of OPERATOR2MANO for the side (ace-reference: right [[0,0,-1],[-1,0,0],[0,1,0]],
// left [[0,0,-1],[1,0,0],[0,-1,0]]).
const float (&operator_to_mano(HandSide side))[3][3];

// False (out untouched) when the three points are too close to a line to define a frame.
bool wrist_frame_keypoints(const HandPoints& world, HandSide side, HandPoints& out);

}  // namespace ace::hand
