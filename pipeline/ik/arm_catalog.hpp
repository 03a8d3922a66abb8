#pragma once
// The robot arms with a model file in robots/, by short name: what the IK tests, the IK
// benchmark and `ace robot show <name>` refer to. Paths are relative to the project root.

#include <span>
#include <string_view>

namespace ace::ik {

struct ArmEntry {
  const char* name;  // short name: "xarm7", "panda", "gr1_left", ...
  const char* file;  // model file
  int dof;           // configuration variables on the arm chain
};

// Every arm, in a fixed order.
std::span<const ArmEntry> arm_catalog();

// The entry named `name`, or nullptr.
const ArmEntry* find_arm(std::string_view name);

}  // namespace ace::ik
