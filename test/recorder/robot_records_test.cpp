// Robot command and state into recorder rows: arm then hand per side, sides side by side.

#include "pipeline/recorder/robot_records.hpp"
#include "hal/robot/robot_types.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::recorder;

TEST_GROUP(RobotRecords){};

TEST(RobotRecords, TwoSidesFillOneBimanualRow) {
  ace::robot::RobotCommand left, right;
  ace::robot::RobotState left_state, right_state;
  left.arm_count = right.arm_count = 7;
  left.hand_count = right.hand_count = 1;  // grippers
  left_state.arm_count = right_state.arm_count = 7;
  left_state.hand_count = right_state.hand_count = 1;
  for (int j = 0; j < 7; ++j) {
    left.arm[j] = 0.1 * j;
    right.arm[j] = -0.1 * j;
    left_state.arm[j] = 0.1 * j + 0.01;
    right_state.arm[j] = -0.1 * j - 0.01;
  }
  left.hand[0] = 0.5;
  right.hand[0] = 0.25;
  left_state.hand[0] = 0.45;
  right_state.hand[0] = 0.2;
  ControlRecord row;
  CHECK_TRUE(fill_side(row, 0, left_state, left));
  CHECK_TRUE(fill_side(row, side_width(left), right_state, right));
  CHECK_EQUAL(8u, side_width(left));
  DOUBLES_EQUAL(0.6, row.action[6], 1e-15);       // left arm joint 7
  DOUBLES_EQUAL(0.5, row.action[7], 0);           // left gripper
  DOUBLES_EQUAL(-0.3, row.action[8 + 3], 1e-15);  // right arm joint 4
  DOUBLES_EQUAL(0.25, row.action[15], 0);         // right gripper
  DOUBLES_EQUAL(0.31, row.qpos[3], 1e-15);
  DOUBLES_EQUAL(0.2, row.qpos[15], 0);
}

TEST(RobotRecords, ASideThatDoesNotFitIsRefusedUntouched) {
  ace::robot::RobotCommand c;
  ace::robot::RobotState s;
  c.arm_count = 8;
  c.hand_count = 12;
  ControlRecord row;
  row.action[30] = 7;
  CHECK_FALSE(fill_side(row, 20, s, c));  // 20 + 20 > 32
  DOUBLES_EQUAL(7, row.action[30], 0);
  CHECK_TRUE(fill_side(row, 12, s, c));  // exactly 32
  DOUBLES_EQUAL(0, row.qpos[31], 0);     // the state has no hand joints: zeros
}
