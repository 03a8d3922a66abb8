// Dropped-frame accounting from sequence gaps.

#include "hal/camera/sequence_tracker.hpp"

#include <CppUTest/TestHarness.h>

using ace::camera::SequenceTracker;

TEST_GROUP(SequenceTracker){};

TEST(SequenceTracker, ConsecutiveFramesDropNothing) {
  SequenceTracker t;
  CHECK_EQUAL(0u, t.observe(100));  // the first frame never counts as a gap
  CHECK_EQUAL(0u, t.observe(101));
  CHECK_EQUAL(0u, t.observe(102));
  CHECK_EQUAL(0u, t.total());
}

TEST(SequenceTracker, GapsCountMissingFrames) {
  SequenceTracker t;
  (void)t.observe(0);
  CHECK_EQUAL(2u, t.observe(3));  // 1 and 2 lost
  CHECK_EQUAL(0u, t.observe(4));
  CHECK_EQUAL(5u, t.observe(10));  // 5..9 lost
  CHECK_EQUAL(7u, t.total());
}

TEST(SequenceTracker, CounterWrapIsNotALoss) {
  SequenceTracker t;
  (void)t.observe(0xFFFFFFFEu);
  CHECK_EQUAL(0u, t.observe(0xFFFFFFFFu));
  CHECK_EQUAL(0u, t.observe(0));
  CHECK_EQUAL(1u, t.observe(2));  // 1 lost across the wrap
  CHECK_EQUAL(1u, t.total());
}

TEST(SequenceTracker, RestartOrRepeatCountsNothing) {
  SequenceTracker t;
  (void)t.observe(500);
  CHECK_EQUAL(0u, t.observe(500));  // repeated number
  CHECK_EQUAL(0u, t.observe(3));    // counter went back (driver restart)
  CHECK_EQUAL(0u, t.observe(4));
  CHECK_EQUAL(0u, t.total());
  t.reset();
  CHECK_EQUAL(0u, t.observe(9));
  CHECK_EQUAL(0u, t.total());
}
