// The executive's hot path allocates nothing: stages exchanging messages through a ring and a
// latest-value channel, with timing statistics and faults, step 100,000 times with zero heap
// allocations, whether driven directly or by real loop threads.

#include <CppUTest/TestHarness.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "firmware_like/alloc_guard.hpp"
#include "firmware_like/executive.hpp"
#include "firmware_like/latest_value.hpp"
#include "firmware_like/loop.hpp"
#include "firmware_like/message.hpp"
#include "firmware_like/spsc_ring.hpp"

namespace {

struct Sample {
  double joints[6];
};
using SampleMsg = ace::Stamped<Sample>;

class Producer : public ace::Stage {
 public:
  explicit Producer(ace::SpscRing<SampleMsg, 256>& out) : out_(out) {}
  const char* name() const noexcept override { return "producer"; }
  void step(const ace::CycleInfo& c) noexcept override {
    SampleMsg m{seq_.next(c.start), {}};
    for (int j = 0; j < 6; ++j) m.payload.joints[j] = 0.001 * static_cast<double>(c.cycle + j);
    out_.try_push(m);
  }

 private:
  ace::SpscRing<SampleMsg, 256>& out_;
  ace::SequenceCounter seq_;
};

class Consumer : public ace::Stage {
 public:
  Consumer(ace::SpscRing<SampleMsg, 256>& in, ace::LatestValue<SampleMsg>& out,
           ace::FaultWord& faults)
      : in_(in), out_(out), faults_(faults) {}
  const char* name() const noexcept override { return "consumer"; }
  ace::Status configure() override {
    latency_.reset();
    return ace::Status::ok();
  }
  void step(const ace::CycleInfo& c) noexcept override {
    SampleMsg m;
    while (in_.try_pop(m)) {
      if (m.header.seq != last_seq_ + 1) faults_.raise(ace::Fault::RingOverflow);
      last_seq_ = m.header.seq;
      latency_.record(c.start - m.header.stamp_ns);
      out_.write(m);
    }
  }
  std::uint64_t last_seq_ = 0;

 private:
  ace::SpscRing<SampleMsg, 256>& in_;
  ace::LatestValue<SampleMsg>& out_;
  ace::FaultWord& faults_;
  ace::TimingStats latency_;
};

class Reader : public ace::Stage {
 public:
  explicit Reader(ace::LatestValue<SampleMsg>& in) : in_(in) {}
  const char* name() const noexcept override { return "reader"; }
  void step(const ace::CycleInfo&) noexcept override {
    SampleMsg m;
    if (in_.read_new(m)) ++fresh;
  }
  std::uint64_t fresh = 0;

 private:
  ace::LatestValue<SampleMsg>& in_;
};

}  // namespace

TEST_GROUP(HotPathAllocations){};

TEST(HotPathAllocations, HundredThousandStepsAllocateNothing) {
  static ace::SpscRing<SampleMsg, 256> ring;
  static ace::LatestValue<SampleMsg> latest;
  ace::FaultWord faults;
  Producer producer(ring);
  Consumer consumer(ring, latest, faults);
  Reader reader(latest);
  ace::ManualClock clock;
  ace::Loop loop({"ctl", ace::kNanosPerMilli}, clock, &faults);
  CHECK_TRUE(loop.add(producer).is_ok());
  CHECK_TRUE(loop.add(consumer).is_ok());
  CHECK_TRUE(loop.add(reader).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());

  ace::alloc::Scope scope;
  loop.run_cycles(100'000);
  const auto allocations = scope.allocations();

  loop.shutdown();
  CHECK_EQUAL(0u, allocations);
  CHECK_EQUAL(0u, loop.counters().allocations);
  CHECK_EQUAL(100'000u, consumer.last_seq_);
  CHECK_EQUAL(100'000u, reader.fresh);
  CHECK_FALSE(faults.latched(ace::Fault::RingOverflow));
}

TEST(HotPathAllocations, LoopThreadsOfTheExecutiveAllocateNothing) {
  static ace::SpscRing<SampleMsg, 256> ring;
  static ace::LatestValue<SampleMsg> latest;
  ace::FaultWord faults;
  Producer producer(ring);
  Consumer consumer(ring, latest, faults);
  Reader reader(latest);
  ace::MonotonicClock clock;
  ace::Loop fast({"fast", 500'000}, clock, &faults);
  ace::Loop slow({"slow", 5 * ace::kNanosPerMilli}, clock, &faults);
  CHECK_TRUE(fast.add(producer).is_ok());
  CHECK_TRUE(slow.add(consumer).is_ok());
  CHECK_TRUE(slow.add(reader).is_ok());
  ace::Executive exec;
  CHECK_TRUE(exec.add(fast).is_ok());
  CHECK_TRUE(exec.add(slow).is_ok());
  CHECK_TRUE(exec.start().is_ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  exec.stop();
  CHECK_TRUE(fast.counters().cycles > 10);
  CHECK_TRUE(slow.counters().cycles > 2);
  CHECK_EQUAL(0u, fast.counters().allocations);
  CHECK_EQUAL(0u, slow.counters().allocations);
  CHECK_TRUE(consumer.last_seq_ > 0);
}
