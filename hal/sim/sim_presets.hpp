#pragma once
// The simulated platforms of the paper by name: which model file, which tip and which gripper or
// hand each one has. Model paths are relative to the project root (or to `robots_dir`).
//
//   xarm7        xArm7 + gripper (1)          robots/xarm7/xarm7.yaml
//   franka       Franka Panda + gripper (1)   robots/franka_panda/panda.yaml
//   gr1_left     GR-1 left arm + gripper (1)  robots/gr1/left_arm.yaml      (gr1_right likewise)
//   h1_left      H1 left arm + Inspire (6)    robots/h1/left_arm.yaml       (h1_right likewise)
//   z1           Z1 arm + gripper (1)         robots/z1/z1.yaml

#include <span>
#include <string_view>

#include "firmware_like/status.hpp"
#include "hal/sim/sim_backend.hpp"

namespace ace::sim {

struct SimPreset {
  const char* name;
  const char* model_path;  // relative to the robots folder's parent
  std::uint8_t hand_count;
  double floor_z;  // [m] the floor in the model's base frame (humanoids: below the torso)
  // [rad/s^2] per arm joint: the vendor's number where one is public (Franka: libfranka's
  // 10 rad/s^2), else SimConfig's default.
  double max_acceleration;
  const char* summary;
};

std::span<const SimPreset> sim_presets() noexcept;

// Fills `out` (model path, hand count, acceleration limit) for a preset; an unknown name lists the
// known ones.
Status sim_preset_config(std::string_view name, SimConfig& out,
                         std::string_view project_root = ".");

}  // namespace ace::sim
