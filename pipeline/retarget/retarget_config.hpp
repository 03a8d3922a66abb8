#pragma once
// Parameters of vector retargeting for one robot hand: which model-file frames form each robot
// vector, which human keypoints form the matching human vector, and the objective's weights.
// The presets carry the reference values of the vector-retargeting configs for the Ability and
// Inspire hands (scale 1.0 / 1.15, Huber delta 0.02 m, smoothness 4e-3).

#include <string>
#include <vector>

namespace ace::retarget {

enum class Side { kLeft, kRight };

struct VectorPair {
  std::string robot_origin;  // tip name in the model file (the vector starts here)
  std::string robot_task;    // tip name in the model file (the vector ends here)
  int human_origin = 0;      // keypoint index, 0..20 (MediaPipe order)
  int human_task = 0;
  double weight = 1.0;  // weight of this vector's Huber term
};

// DexPilot-style pinch terms: one extra vector per thumb-finger pair (finger tip -> thumb tip).
// While the operator's thumb-finger distance is below project_distance (and until it rises
// above escape_distance, a hysteresis), that vector's target is pulled to eta along the human
// direction with weight projected_weight, so the robot's tips touch when the operator pinches;
// otherwise the target is the scaled human vector with weight free_weight.
struct PinchPair {
  std::string robot_thumb;   // thumb tip frame
  std::string robot_finger;  // finger tip frame
  int human_thumb = 4;
  int human_finger = 8;
};

struct PinchConfig {
  bool enabled = false;
  std::vector<PinchPair> pairs;
  double project_distance = 0.03;  // [m] human distance that engages the pinch
  double escape_distance = 0.05;   // [m] human distance that releases it
  double eta = 1e-4;               // [m] robot target distance while pinching
  double projected_weight = 200.0;
  double free_weight = 1.0;
};

struct RetargetConfig {
  std::string model_file;                  // ace-model/1 file, relative to the working folder
  std::vector<std::string> target_joints;  // optimised joints (mimic leaders), output order
  std::vector<VectorPair> vectors;
  PinchConfig pinch;
  double scale = 1.0;         // robot vector target = scale * human vector
  double huber_delta = 0.02;  // [m]
  double smoothness = 4e-3;   // lambda of lambda * |q - q_prev|^2
  // Narrow each leader's box so that every mimic joint it drives stays inside the mimic's own
  // limits (the Ability hand's q2 would otherwise pass its limit for q1 > 1.828 rad).
  bool respect_mimic_limits = true;
  int max_iterations = 40;            // solver iterations per frame (each one FK + Jacobian pass)
  double time_budget_us = 200;        // the solve stops after this long, keeping the best iterate
  double step_tolerance = 1e-9;       // [rad] stop when the accepted step is this small
  double gradient_tolerance = 1e-10;  // stop when the projected gradient is this small
  // Stop when a step lowers (or the Gauss-Newton model predicts it would lower) E by less than
  // this: on a 1 cm residual of a five-vector hand, 1e-8 is a change of about 0.1 um.
  double value_tolerance = 1e-8;
  // Below this Newton decrement (exact model only) the last Newton step is taken without
  // evaluating E there: the model's error is third order in a step this small. 0: always
  // verify.
  double trusted_decrease = 1e-4;
};

RetargetConfig ability_hand_config(Side side);
RetargetConfig inspire_hand_config(Side side);
// The four thumb-finger pinch pairs of a five-finger hand whose tips are named
// thumb_tip, index_tip, middle_tip, ring_tip, pinky_tip (both hand models).
std::vector<PinchPair> thumb_pinch_pairs();

}  // namespace ace::retarget
