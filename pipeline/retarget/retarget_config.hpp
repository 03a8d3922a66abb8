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
};

struct RetargetConfig {
  std::string model_file;                  // ace-model/1 file, relative to the working folder
  std::vector<std::string> target_joints;  // optimised joints (mimic leaders), output order
  std::vector<VectorPair> vectors;
  double scale = 1.0;          // robot vector target = scale * human vector
  double huber_delta = 0.02;   // [m]
  double smoothness = 4e-3;    // lambda of lambda * |q - q_prev|^2
  int max_iterations = 40;     // solver iterations per frame (each one FK + Jacobian pass)
  double time_budget_us = 500; // the solve stops after this long, keeping the best iterate
  double step_tolerance = 1e-9;    // [rad] stop when the accepted step is this small
  double gradient_tolerance = 1e-10;  // stop when the projected gradient is this small
};

RetargetConfig ability_hand_config(Side side);
RetargetConfig inspire_hand_config(Side side);

}  // namespace ace::retarget
