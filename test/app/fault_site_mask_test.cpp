// A fault that several sites report from their own threads (each wrist camera's vision loop):
// one site's recovery must not clear another site's fault, and the count is of times the fault
// began, not of reports.

#include <atomic>
#include <thread>

#include "app/run/app_faults.hpp"

#include <CppUTest/TestHarness.h>

using ace::app::AppFault;
using ace::app::AppFaults;
using ace::app::FaultSiteMask;

TEST_GROUP(FaultSiteMask){};

TEST(FaultSiteMask, OneCameraBackDoesNotClearTheOthersLoss) {
  AppFaults faults;
  FaultSiteMask cameras;
  cameras.set(faults, AppFault::CameraLost, 0, true);   // left lost
  cameras.set(faults, AppFault::CameraLost, 1, false);  // right fine, reported every cycle
  CHECK_TRUE(faults.active(AppFault::CameraLost));
  cameras.set(faults, AppFault::CameraLost, 0, true);  // still lost: the same occurrence
  cameras.set(faults, AppFault::CameraLost, 1, false);
  LONGS_EQUAL(1, faults.count(AppFault::CameraLost));
  CHECK_TRUE(cameras.has(0));
  CHECK_FALSE(cameras.has(1));
  cameras.set(faults, AppFault::CameraLost, 0, false);  // left back
  CHECK_FALSE(faults.active(AppFault::CameraLost));
  CHECK_TRUE(faults.latched(AppFault::CameraLost));
  cameras.set(faults, AppFault::CameraLost, 1, true);  // now the right one
  LONGS_EQUAL(2, faults.count(AppFault::CameraLost));
}

TEST(FaultSiteMask, ALostSiteStaysActiveWhileAnotherThreadReportsItsRecoveries) {
  AppFaults faults;
  FaultSiteMask cameras;
  cameras.set(faults, AppFault::CameraLost, 0, true);
  std::atomic<bool> go{true};
  // The right camera's loop reports "fine" as fast as it can while the left one stays lost.
  std::thread right([&] {
    while (go.load()) cameras.set(faults, AppFault::CameraLost, 1, false);
  });
  int seen_clear = 0;
  for (int i = 0; i < 200000; ++i) {
    cameras.set(faults, AppFault::CameraLost, 0, true);
    if (!faults.active(AppFault::CameraLost)) ++seen_clear;
  }
  go.store(false);
  right.join();
  LONGS_EQUAL(0, seen_clear);
  CHECK_TRUE(faults.active(AppFault::CameraLost));
  LONGS_EQUAL(1, faults.count(AppFault::CameraLost));
}
