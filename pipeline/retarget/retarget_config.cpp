#include "pipeline/retarget/retarget_config.hpp"

namespace ace::retarget {

namespace {

// Palm origin to each fingertip, human wrist (0) to the matching tip keypoint.
std::vector<VectorPair> palm_to_tips() {
  return {{"palm", "thumb_tip", 0, 4},
          {"palm", "index_tip", 0, 8},
          {"palm", "middle_tip", 0, 12},
          {"palm", "ring_tip", 0, 16},
          {"palm", "pinky_tip", 0, 20}};
}

}  // namespace

std::vector<PinchPair> thumb_pinch_pairs() {
  return {{"thumb_tip", "index_tip", 4, 8},
          {"thumb_tip", "middle_tip", 4, 12},
          {"thumb_tip", "ring_tip", 4, 16},
          {"thumb_tip", "pinky_tip", 4, 20}};
}

RetargetConfig ability_hand_config(Side side) {
  RetargetConfig c;
  c.model_file = side == Side::kLeft ? "robots/ability_hand/left_hand.yaml"
                                     : "robots/ability_hand/right_hand.yaml";
  c.target_joints = {"thumb_q1", "thumb_q2", "index_q1", "middle_q1", "ring_q1", "pinky_q1"};
  c.vectors = palm_to_tips();
  c.pinch.pairs = thumb_pinch_pairs();
  c.scale = 1.0;
  return c;
}

RetargetConfig inspire_hand_config(Side side) {
  RetargetConfig c;
  c.model_file = side == Side::kLeft ? "robots/inspire_hand/left_hand.yaml"
                                     : "robots/inspire_hand/right_hand.yaml";
  c.target_joints = {"thumb_proximal_yaw_joint", "thumb_proximal_pitch_joint",
                     "index_proximal_joint",     "middle_proximal_joint",
                     "ring_proximal_joint",      "pinky_proximal_joint"};
  c.vectors = palm_to_tips();
  c.pinch.pairs = thumb_pinch_pairs();
  c.scale = 1.15;
  return c;
}

}  // namespace ace::retarget
