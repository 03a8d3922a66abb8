// A loop that polls several times a period (firmware_like/loop.hpp): wake-ups on the finer grid,
// lateness still counted in periods, and the reason it exists, a camera on its own clock.
#include <CppUTest/TestHarness.h>

#include <vector>

#include "firmware_like/loop.hpp"

using ace::CycleInfo;
using ace::kNanosPerMilli;
using ace::Nanos;

namespace {

constexpr Nanos kPeriod = 10 * kNanosPerMilli;

ace::LoopConfig polled(int polls) {
  ace::LoopConfig c{"polled", kPeriod};
  c.polls = polls;
  return c;
}

// Takes `work` on the given cycles and nothing on the others.
class WorkStage : public ace::Stage {
 public:
  explicit WorkStage(ace::ManualClock& clock) : clock_(clock) { starts.reserve(32); }
  const char* name() const noexcept override { return "work"; }
  void step(const CycleInfo& c) noexcept override {
    starts.push_back(c.start);
    if (c.cycle == busy_cycle) clock_.advance(work);
  }
  ace::ManualClock& clock_;
  std::uint64_t busy_cycle = ~0ull;
  Nanos work = 0;
  std::vector<Nanos> starts;
};

// A camera with its own clock: frame k is ready at its capture time plus a jitter that puts
// the odd frames just after a period's wake-up and the even ones just before it. The stage
// takes the newest ready frame, newest-frame-wins, and counts the ones it never saw.
class CameraStage : public ace::Stage {
 public:
  CameraStage(ace::ManualClock& clock, Nanos first) : clock_(clock), first_(first) {}
  const char* name() const noexcept override { return "camera"; }
  void step(const CycleInfo&) noexcept override {
    long newest = -1;
    for (long k = taken_ + 1;; ++k) {
      const Nanos jitter = (k % 2 == 1 ? 1 : -1) * kPeriod / 10;
      if (first_ + k * kPeriod + jitter > clock_.now()) break;
      newest = k;
    }
    if (newest < 0 || newest <= taken_) return;
    superseded += newest - taken_ - 1;
    ++tracked;
    taken_ = newest;
  }
  ace::ManualClock& clock_;
  Nanos first_;
  long taken_ = -1;
  long tracked = 0;
  long superseded = 0;
};

}  // namespace

TEST_GROUP(LoopPolls) {
  ace::ManualClock clock{1'000'000'000};
};

TEST(LoopPolls, WakesOnTheFinerGridAndReportsPeriodErrorAgainstIt) {
  ace::Loop loop(polled(2), clock);
  WorkStage stage(clock);
  CHECK_TRUE(loop.add(stage).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  const Nanos t0 = clock.now();
  loop.run_cycles(4);
  CHECK_EQUAL(kPeriod / 2, loop.tick());
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK_EQUAL(t0 + kPeriod + static_cast<Nanos>(k) * kPeriod / 2, stage.starts[k]);
  }
  CHECK_EQUAL(0, loop.period_error().max());
  CHECK_EQUAL(0u, loop.counters().overruns);
}

TEST(LoopPolls, AStepPastTheNextWakeUpButWithinAPeriodIsNotAnOverrun) {
  ace::FaultWord faults;
  ace::Loop loop(polled(2), clock, &faults);
  WorkStage stage(clock);
  stage.busy_cycle = 1;
  stage.work = 7 * kNanosPerMilli;  // past the 5 ms wake-up, within the 10 ms period
  CHECK_TRUE(loop.add(stage).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  const Nanos t0 = clock.now();
  loop.run_cycles(4);
  // Cycle 1 starts at t0+15 ms and ends at t0+22 ms: the wake-up at 20 ms is skipped, not
  // missed, and cycle 2 runs on the grid at 25 ms.
  CHECK_EQUAL(t0 + 15 * kNanosPerMilli, stage.starts[1]);
  CHECK_EQUAL(t0 + 25 * kNanosPerMilli, stage.starts[2]);
  CHECK_EQUAL(t0 + 30 * kNanosPerMilli, stage.starts[3]);
  CHECK_EQUAL(0u, loop.counters().overruns);
  CHECK_EQUAL(0u, loop.counters().missed);
  CHECK_FALSE(faults.active(ace::Fault::LoopOverrun));
  // Only the interval 25 -> 30 ms follows a cycle that ended in time for its next wake-up.
  CHECK_EQUAL(0, loop.period_error().max());
}

TEST(LoopPolls, AStepLongerThanAPeriodIsAnOverrunCountedInPeriods) {
  ace::FaultWord faults;
  ace::Loop loop(polled(4), clock, &faults);
  WorkStage stage(clock);
  stage.busy_cycle = 0;
  stage.work = 21 * kNanosPerMilli;  // two periods and a bit
  CHECK_TRUE(loop.add(stage).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  const Nanos t0 = clock.now();
  loop.run_cycles(2);
  // Cycle 0 runs from t0+10 ms to t0+31 ms; the next wake-up on the 2.5 ms grid is 32.5 ms.
  CHECK_EQUAL(t0 + 32'500'000, stage.starts[1]);
  CHECK_EQUAL(1u, loop.counters().overruns);
  CHECK_EQUAL(2u, loop.counters().missed);
  CHECK_TRUE(faults.active(ace::Fault::LoopOverrun));
}

TEST(LoopPolls, RejectsPollsOutsideTheirRange) {
  for (int polls : {0, -1, ace::Loop::kMaxPolls + 1}) {
    ace::Loop loop(polled(polls), clock);
    const ace::Status s = loop.configure();
    CHECK_FALSE(s.is_ok());
    STRCMP_CONTAINS("polls must be 1..16", s.message().c_str());
  }
}

// Why the vision loops poll: with one wake-up a period, every frame that is ready just after a
// wake-up waits a whole period and is then superseded by the next one (half the frames here);
// with two, it is taken half a period later.
TEST(LoopPolls, ACameraOnItsOwnClockLosesNoFramesWhenPolledTwiceAPeriod) {
  for (int polls : {1, 2}) {
    ace::ManualClock c{1'000'000'000};
    ace::Loop loop(polled(polls), c);
    // Frames are due on the loop's period wake-ups (t0 + 10 ms, + 20 ms, ...), give or take
    // the jitter.
    CameraStage camera(c, c.now() + kPeriod);
    CHECK_TRUE(loop.add(camera).is_ok());
    CHECK_TRUE(loop.configure().is_ok());
    CHECK_TRUE(loop.activate().is_ok());
    loop.run_cycles(static_cast<std::uint64_t>(100 * polls));
    if (polls == 1) {
      CHECK_EQUAL(49, camera.superseded);
      CHECK_EQUAL(50, camera.tracked);
    } else {
      CHECK_EQUAL(0, camera.superseded);
      CHECK_EQUAL(100, camera.tracked);
    }
  }
}
