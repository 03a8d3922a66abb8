#include "hal/dynamixel/joint_map.hpp"

#include <numbers>

// CppUTest last: its leak-detector macros redefine operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace ace::dxl;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kTick = 2 * kPi / 4096;
}  // namespace

TEST_GROUP(DxlJointMap){};

TEST(DxlJointMap, TicksToRadiansWithSignAndOffset) {
  JointUnwrapper u;
  DOUBLES_EQUAL(kPi / 2, u.angle(1024, {}), 1e-12);
  DOUBLES_EQUAL(-kPi + 0.5, u.angle(2048, JointCalibration{-1, 0.5}), 1e-12);
}

TEST(DxlJointMap, PlacesFirstReadingOnNearestTurn) {
  // Servo counts in turn 1: 4196 ticks = 100 ticks past a full turn; the pose says ~0.1 rad.
  JointUnwrapper u;
  u.place_near(4196, {}, 0.1);
  CHECK_EQUAL(-4096, u.turn_ticks());
  DOUBLES_EQUAL(100 * kTick, u.angle(4196, {}), 1e-12);
}

TEST(DxlJointMap, PlacementHonoursNegativeSign) {
  // sign -1: -4000 ticks reads as +4000 ticks of angle (~351.6 deg); the nearest turn to 0 rad
  // is one turn down: -(-4000 + 4096) ticks = -96 ticks.
  JointUnwrapper u;
  const JointCalibration c{-1, 0.0};
  u.place_near(-4000, c, 0.0);
  CHECK_EQUAL(4096, u.turn_ticks());
  DOUBLES_EQUAL(-96 * kTick, u.angle(-4000, c), 1e-12);
}

TEST(DxlJointMap, FollowsACounterWrap) {
  JointUnwrapper u;
  u.update(4090);
  u.update(5);  // a 0..4095 counter that wrapped forward by 11 ticks
  CHECK_EQUAL(4096, u.turn_ticks());
  DOUBLES_EQUAL((4096 + 5) * kTick, u.angle(5, {}), 1e-12);
  u.update(4093);  // and back
  CHECK_EQUAL(0, u.turn_ticks());
}

TEST(DxlJointMap, OrdinaryMotionKeepsTheTurn) {
  JointUnwrapper u;
  u.update(100);
  u.update(1500);
  u.update(3000);
  u.update(1000);
  u.update(-900);
  CHECK_EQUAL(0, u.turn_ticks());
}
