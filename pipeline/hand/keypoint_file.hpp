#pragma once
// The hand keypoint file that `ace hand --out` writes: one CSV line per video frame, so
// recorded hand motion can drive retargeting and mapping offline without the models.
//
//   line 1: the column names (below), starting with '#'
//   then:   frame,t_s,hand,presence,handedness,wrist_valid,
//           k0x,k0y,k0z,...,k20z,      wrist-frame keypoints (metres; zero when wrist_valid 0)
//           w0x,...,w20z,              world landmarks (metres, camera-aligned, hand-centred)
//           i0x,i0y,i0z,...,i20z       image landmarks (pixels of the frame; z in x's scale)
// frame counts from 0; t_s is the capture time in seconds from the first frame; hand is 1 when
// the tracker reported a hand; presence and handedness are the landmark model's scores. On
// frames without a hand every point is 0.

#include <cstdio>
#include <string>
#include <vector>

#include "firmware_like/status.hpp"
#include "pipeline/hand/hand_tracker.hpp"

namespace ace::hand {

struct KeypointRecord {
  int frame = 0;
  double t_s = 0;
  bool hand = false;
  float presence = 0;
  float handedness = 0;
  bool wrist_valid = false;
  HandPoints wrist{};
  HandPoints world{};
  HandPoints image{};
};

KeypointRecord record_from(const HandResult& r, int frame, double t_s);

// The header line (with its trailing newline).
std::string keypoint_file_header();
// One record as a line (with its trailing newline).
std::string format_keypoint_record(const KeypointRecord& r);

Status parse_keypoint_file(const std::string& text, std::vector<KeypointRecord>& out);
Status load_keypoint_file(const std::string& path, std::vector<KeypointRecord>& out);

}  // namespace ace::hand
