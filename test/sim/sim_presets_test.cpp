// Every named platform loads its model file and has the gripper or hand its preset says.

#include <string>

#include "hal/sim/sim_presets.hpp"
#include "test/sim/sim_test_util.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace;
using namespace ace::sim;

TEST_GROUP(SimPresets){};

TEST(SimPresets, EveryPresetConfiguresAndMoves) {
  for (const SimPreset& p : sim_presets()) {
    ManualClock clock;
    SimConfig c;
    c.clock = &clock;
    CHECK_TRUE(sim_preset_config(p.name, c, test::project_root()).is_ok());
    SimBackend sim(c);
    const Status s = sim.configure();
    CHECK_TEXT(s.is_ok(), (std::string(p.name) + ": " + s.message()).c_str());
    CHECK_TEXT(sim.arm_joints() >= 4 && sim.arm_joints() <= 7, p.name);
    CHECK_EQUAL(p.hand_count, sim.hand_joints());
    CHECK_TRUE(sim.activate().is_ok());
    robot::RobotState st;
    CHECK_EQUAL(static_cast<int>(robot::RobotError::None), static_cast<int>(sim.poll(st)));
    robot::RobotCommand cmd;
    cmd.arm_count = st.arm_count;
    cmd.hand_count = st.hand_count;
    cmd.arm = st.arm;
    cmd.arm[0] += 0.1;
    CHECK_EQUAL(static_cast<int>(robot::RobotError::None), static_cast<int>(sim.send(cmd)));
    clock.advance(kNanosPerSecond);
    CHECK_EQUAL(static_cast<int>(robot::RobotError::None), static_cast<int>(sim.poll(st)));
    DOUBLES_EQUAL(cmd.arm[0], st.arm[0], 0.0);
  }
}

TEST(SimPresets, FrankaAndGr1HaveGrippers) {
  SimConfig c;
  CHECK_TRUE(sim_preset_config("franka", c).is_ok());
  STRCMP_CONTAINS("robots/franka_panda/panda.yaml", c.model_path.c_str());
  CHECK_EQUAL(1, c.hand_count);
  DOUBLES_EQUAL(10.0, c.max_acceleration, 0.0);  // libfranka's joint acceleration limit
  CHECK_TRUE(sim_preset_config("gr1_right", c).is_ok());
  CHECK_EQUAL(1, c.hand_count);
  CHECK_TRUE(sim_preset_config("h1_left", c).is_ok());
  CHECK_EQUAL(6, c.hand_count);
}

TEST(SimPresets, AnUnknownNameListsTheKnownOnes) {
  SimConfig c;
  const Status s = sim_preset_config("atlas", c);
  CHECK_FALSE(s.is_ok());
  STRCMP_CONTAINS("unknown robot 'atlas'", s.message().c_str());
  STRCMP_CONTAINS("franka", s.message().c_str());
}
