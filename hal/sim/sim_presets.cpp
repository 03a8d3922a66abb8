#include "hal/sim/sim_presets.hpp"

#include <array>
#include <string>

namespace ace::sim {

namespace {

constexpr std::array<SimPreset, 7> kPresets{{
    {"xarm7", "robots/xarm7/xarm7.yaml", 1, 0.0, 20.0, "UFactory xArm7 + gripper"},
    {"franka", "robots/franka_panda/panda.yaml", 1, 0.0, 10.0, "Franka Emika Panda + gripper"},
    {"gr1_left", "robots/gr1/left_arm.yaml", 1, -1.0, 20.0, "Fourier GR-1 left arm + gripper"},
    {"gr1_right", "robots/gr1/right_arm.yaml", 1, -1.0, 20.0, "Fourier GR-1 right arm + gripper"},
    {"h1_left", "robots/h1/left_arm.yaml", 6, -1.1, 20.0, "Unitree H1 left arm + Inspire hand"},
    {"h1_right", "robots/h1/right_arm.yaml", 6, -1.1, 20.0, "Unitree H1 right arm + Inspire hand"},
    {"z1", "robots/z1/z1.yaml", 1, 0.0, 20.0, "Unitree Z1 arm + gripper"},
}};

}  // namespace

std::span<const SimPreset> sim_presets() noexcept {
  return kPresets;
}

Status sim_preset_config(std::string_view name, SimConfig& out, std::string_view project_root) {
  for (const SimPreset& p : kPresets) {
    if (name == p.name) {
      out.model_path = std::string(project_root) + "/" + p.model_path;
      out.hand_count = p.hand_count;
      out.max_acceleration = p.max_acceleration;
      return Status::ok();
    }
  }
  std::string known;
  for (const SimPreset& p : kPresets) known += std::string(known.empty() ? "" : ", ") + p.name;
  return Status::error("sim: unknown robot '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace ace::sim
