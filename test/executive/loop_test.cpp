#include "firmware_like/loop.hpp"

#include <CppUTest/TestHarness.h>

#include <string>
#include <vector>

using ace::CycleInfo;
using ace::kNanosPerMilli;
using ace::Nanos;
using ace::Status;

namespace {

// Records lifecycle calls into a shared journal (set-up side only; step() just counts).
class RecordingStage : public ace::Stage {
 public:
  RecordingStage(const char* name, std::vector<std::string>& journal) : name_(name), j_(journal) {}
  const char* name() const noexcept override { return name_; }
  Status configure() override {
    j_.push_back(std::string(name_) + ".configure");
    return fail_configure ? Status::error("device missing") : Status::ok();
  }
  Status activate() override {
    j_.push_back(std::string(name_) + ".activate");
    return fail_activate ? Status::error("robot far from target") : Status::ok();
  }
  void step(const CycleInfo& c) noexcept override {
    ++steps;
    last = c;
  }
  void deactivate() noexcept override { j_.push_back(std::string(name_) + ".deactivate"); }
  void shutdown() noexcept override { j_.push_back(std::string(name_) + ".shutdown"); }

  bool fail_configure = false;
  bool fail_activate = false;
  int steps = 0;
  CycleInfo last{};

 private:
  const char* name_;
  std::vector<std::string>& j_;
};

// Advances a manual clock inside step(): models work that takes time.
class BusyStage : public ace::Stage {
 public:
  explicit BusyStage(ace::ManualClock& clock) : clock_(clock) {}
  const char* name() const noexcept override { return "busy"; }
  void step(const CycleInfo& c) noexcept override {
    starts.push_back(c.start);  // reserved in the test: no growth here
    clock_.advance(c.cycle == slow_cycle ? slow_for : normal_for);
  }
  ace::ManualClock& clock_;
  std::uint64_t slow_cycle = ~0ull;
  Nanos slow_for = 0;
  Nanos normal_for = 100'000;
  std::vector<Nanos> starts;
};

}  // namespace

TEST_GROUP(Loop) {
  std::vector<std::string> journal;
  ace::ManualClock clock{1'000'000'000};
};

TEST(Loop, StagesStepInTheOrderAdded) {
  ace::Loop loop({"test", kNanosPerMilli}, clock);
  RecordingStage a("a", journal), b("b", journal);
  CHECK_TRUE(loop.add(a).is_ok());
  CHECK_TRUE(loop.add(b).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  loop.run_cycles(10);
  loop.shutdown();
  CHECK_EQUAL(10, a.steps);
  CHECK_EQUAL(10, b.steps);
  const std::vector<std::string> expect = {"a.configure", "b.configure",  "a.activate",
                                           "b.activate",  "b.deactivate", "a.deactivate",
                                           "b.shutdown",  "a.shutdown"};
  CHECK_TRUE(expect == journal);
  CHECK_EQUAL(9u, b.last.cycle);
}

TEST(Loop, DeadlinesAreAbsoluteAndExact) {
  ace::Loop loop({"test", kNanosPerMilli}, clock);
  BusyStage busy(clock);
  busy.starts.reserve(16);
  CHECK_TRUE(loop.add(busy).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  const Nanos t0 = clock.now();
  loop.run_cycles(5);
  for (std::size_t k = 0; k < 5; ++k) {
    CHECK_EQUAL(t0 + static_cast<Nanos>(k + 1) * kNanosPerMilli, busy.starts[k]);
  }
  CHECK_EQUAL(0u, loop.counters().overruns);
  CHECK_EQUAL(0, loop.period_error().max());
  CHECK_EQUAL(0, loop.wake_latency().max());
}

TEST(Loop, OverrunSkipsWholePeriodsAndNeverBursts) {
  ace::FaultWord faults;
  ace::Loop loop({"test", kNanosPerMilli}, clock, &faults);
  BusyStage busy(clock);
  busy.starts.reserve(16);
  busy.slow_cycle = 3;
  busy.slow_for = 3'500'000;  // 3.5 periods
  CHECK_TRUE(loop.add(busy).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  const Nanos t0 = clock.now();
  loop.run_cycles(6);
  // Cycle 3 starts at t0+4 ms and ends at t0+7.5 ms: the deadlines at 5, 6 and 7 ms are missed,
  // and cycle 4 runs at t0+8 ms, on the period grid.
  CHECK_EQUAL(t0 + 4 * kNanosPerMilli, busy.starts[3]);
  CHECK_EQUAL(t0 + 8 * kNanosPerMilli, busy.starts[4]);
  CHECK_EQUAL(t0 + 9 * kNanosPerMilli, busy.starts[5]);
  CHECK_EQUAL(1u, loop.counters().overruns);
  CHECK_EQUAL(3u, loop.counters().missed);
  CHECK_EQUAL(6u, loop.counters().cycles);
  CHECK_TRUE(faults.active(ace::Fault::LoopOverrun));
  // The interval across the overrun is not counted as period error.
  CHECK_EQUAL(0, loop.period_error().max());
  CHECK_EQUAL(3'500'000, loop.cycle_time().max());
}

TEST(Loop, CycleEndingExactlyOnTheNextDeadlineIsNotAnOverrun) {
  ace::Loop loop({"test", kNanosPerMilli}, clock);
  BusyStage busy(clock);
  busy.starts.reserve(4);
  busy.normal_for = kNanosPerMilli;
  CHECK_TRUE(loop.add(busy).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  loop.run_cycles(3);
  CHECK_EQUAL(0u, loop.counters().overruns);
}

TEST(Loop, ConfigureFailureShutsDownTheStagesAlreadyConfigured) {
  ace::Loop loop({"ctl", kNanosPerMilli}, clock);
  RecordingStage a("a", journal), b("b", journal), c("c", journal);
  b.fail_configure = true;
  CHECK_TRUE(loop.add(a).is_ok());
  CHECK_TRUE(loop.add(b).is_ok());
  CHECK_TRUE(loop.add(c).is_ok());
  Status s = loop.configure();
  CHECK_FALSE(s.is_ok());
  STRCMP_EQUAL("stage 'b' (loop 'ctl') configure: device missing", s.message().c_str());
  const std::vector<std::string> expect = {"a.configure", "b.configure", "a.shutdown"};
  CHECK_TRUE(expect == journal);
  CHECK_TRUE(loop.stage_state(0) == ace::StageState::Finalized);
  CHECK_TRUE(loop.stage_state(2) == ace::StageState::Unconfigured);
}

TEST(Loop, ActivateFailureDeactivatesTheStagesAlreadyActive) {
  ace::Loop loop({"ctl", kNanosPerMilli}, clock);
  RecordingStage a("a", journal), b("b", journal);
  b.fail_activate = true;
  CHECK_TRUE(loop.add(a).is_ok());
  CHECK_TRUE(loop.add(b).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  Status s = loop.activate();
  CHECK_FALSE(s.is_ok());
  STRCMP_EQUAL("stage 'b' activate: robot far from target", s.message().c_str());
  CHECK_TRUE(loop.stage_state(0) == ace::StageState::Inactive);
  CHECK_EQUAL(std::string("a.deactivate"), journal.back());
}

TEST(Loop, RejectsBadSetUp) {
  ace::Loop zero({"z", 0}, clock);
  CHECK_FALSE(zero.configure().is_ok());
  ace::Loop loop({"full", kNanosPerMilli}, clock);
  std::vector<RecordingStage> stages;
  stages.reserve(ace::Loop::kMaxStages + 1);
  for (std::size_t i = 0; i <= ace::Loop::kMaxStages; ++i) stages.emplace_back("s", journal);
  for (std::size_t i = 0; i < ace::Loop::kMaxStages; ++i) CHECK_TRUE(loop.add(stages[i]).is_ok());
  CHECK_FALSE(loop.add(stages.back()).is_ok());
}

TEST(Loop, PublishesSnapshotsWhileRunning) {
  ace::Loop loop({"snap", kNanosPerMilli, 0, -1, 10 * kNanosPerMilli}, clock);
  RecordingStage a("a", journal);
  CHECK_TRUE(loop.add(a).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  loop.run_cycles(25);
  ace::LoopSnapshot snap;
  CHECK_TRUE(loop.snapshots().read_new(snap));
  CHECK_TRUE(snap.cycles >= 20 && snap.cycles <= 25);
}

namespace {

// Logs how the loop waits: where it sleeps to and where it spins to.
class WaitLogClock final : public ace::Clock {
 public:
  Nanos now() noexcept override { return now_; }
  void sleep_until(Nanos d) noexcept override {
    sleeps.push_back(d);
    if (d > now_) now_ = d;
  }
  void spin_until(Nanos d) noexcept override {
    spins.push_back(d);
    if (d > now_) now_ = d;
  }
  Nanos now_ = 5'000'000;
  std::vector<Nanos> sleeps, spins;
};

}  // namespace

TEST(Loop, SpinMarginSleepsToJustBeforeTheDeadlineThenSpinsOntoIt) {
  WaitLogClock wait_clock;
  wait_clock.sleeps.reserve(8);
  wait_clock.spins.reserve(8);
  ace::LoopConfig config{"spin", kNanosPerMilli};
  config.spin = 200'000;
  ace::Loop loop(config, wait_clock);
  RecordingStage a("a", journal);
  CHECK_TRUE(loop.add(a).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  loop.run_cycles(3);
  loop.shutdown();
  CHECK_EQUAL(3u, wait_clock.sleeps.size());
  CHECK_EQUAL(3u, wait_clock.spins.size());
  for (std::size_t k = 0; k < 3; ++k) {
    const Nanos deadline = 5'000'000 + static_cast<Nanos>(k + 1) * kNanosPerMilli;
    CHECK_EQUAL(deadline - 200'000, wait_clock.sleeps[k]);
    CHECK_EQUAL(deadline, wait_clock.spins[k]);
  }
  CHECK_EQUAL(0, loop.wake_latency().max());
}

TEST(Loop, MonotonicSpinNeverReturnsBeforeItsDeadline) {
  ace::MonotonicClock real;
  for (int i = 0; i < 20; ++i) {
    const Nanos deadline = real.now() + 20'000;
    real.spin_until(deadline);
    CHECK_TRUE(real.now() >= deadline);
  }
}
