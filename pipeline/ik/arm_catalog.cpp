#include "pipeline/ik/arm_catalog.hpp"

namespace ace::ik {
namespace {

constexpr ArmEntry kArms[] = {
    {"xarm7", "robots/xarm7/xarm7.yaml", 7},
    {"panda", "robots/franka_panda/panda.yaml", 7},
    {"gr1_left", "robots/gr1/left_arm.yaml", 7},
    {"gr1_right", "robots/gr1/right_arm.yaml", 7},
    {"h1_left", "robots/h1/left_arm.yaml", 4},
    {"h1_right", "robots/h1/right_arm.yaml", 4},
    {"z1", "robots/z1/z1.yaml", 6},
};

}  // namespace

std::span<const ArmEntry> arm_catalog() {
  return kArms;
}

const ArmEntry* find_arm(std::string_view name) {
  for (const ArmEntry& arm : kArms) {
    if (name == arm.name) return &arm;
  }
  return nullptr;
}

}  // namespace ace::ik
