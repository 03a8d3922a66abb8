#pragma once
// Shared set-up for the simulated-robot tests: project paths and a Franka sim on a manual clock.

#include <cstdlib>
#include <string>

#include "firmware_like/clock.hpp"
#include "hal/sim/sim_backend.hpp"

namespace ace::sim::test {

inline std::string project_root() {
  const char* root = std::getenv("ACE_SOURCE_ROOT");  // tests normally run from the checkout
  return root != nullptr ? std::string(root) : std::string(".");
}

inline SimConfig franka_config(Clock& clock) {
  SimConfig c;
  c.model_path = project_root() + "/robots/franka_panda/panda.yaml";
  c.hand_count = 1;
  c.clock = &clock;
  c.initial = {0.0, 0.0, 0.0, -1.5, 0.0, 1.5, 0.0};
  return c;
}

}  // namespace ace::sim::test
