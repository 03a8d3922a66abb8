// The recorder stage inside a real ace::Loop: what the earlier stages put in the frame reaches
// the file, stale exoskeleton and hand readings are not repeated, and the loop stays free of
// heap allocations while recording.

#if __has_include(<hdf5.h>)
#include <string>

#include "firmware_like/clock.hpp"
#include "firmware_like/loop.hpp"
#include "pipeline/recorder/recorder.hpp"
#include "pipeline/recorder/recorder_stage.hpp"
#include "test/recorder/h5_read.hpp"
#include "test/recorder/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::recorder;

namespace {

// Stands in for the robot and exoskeleton stages: joints follow the cycle number, a new
// exoskeleton reading every 4th cycle.
class Producer final : public ace::Stage {
 public:
  explicit Producer(RecordFrame& frame) : frame_(frame) {}
  const char* name() const noexcept override { return "producer"; }
  void step(const ace::CycleInfo& c) noexcept override {
    frame_.control.qpos[0] = static_cast<double>(c.cycle);
    frame_.control.action[0] = -static_cast<double>(c.cycle);
    if (c.cycle % 4 == 0) {
      frame_.exo.stamp_ns = c.start;
      frame_.exo.exo_joints[0] = static_cast<double>(c.cycle);
      frame_.exo_fresh = true;
    }
  }

 private:
  RecordFrame& frame_;
};

}  // namespace

TEST_GROUP(RecorderStage){};

TEST(RecorderStage, TheLoopRecordsEveryCycleWithoutAllocating) {
  ace::recorder::test::TempDir dir;
  const std::string path = dir.file("episode_0.hdf5");
  Recorder rec;  // writer thread draining while the loop runs
  RecorderStage stage(rec.sink());
  Producer producer(stage.frame());
  ace::ManualClock clock(1'000'000'000);
  ace::Loop loop({"control", ace::kNanosPerMilli}, clock);
  CHECK_TRUE(loop.add(producer).is_ok());
  CHECK_TRUE(loop.add(stage).is_ok());
  CHECK_TRUE(loop.configure().is_ok());
  CHECK_TRUE(loop.activate().is_ok());
  loop.run_cycles(10);  // before the episode: nothing recorded
  auto config = ace::recorder::test::small_config(path);
  config.exo_dim = 1;
  CHECK_TRUE(rec.start(config).is_ok());
  loop.run_cycles(2000);
  CHECK_TRUE(rec.stop().is_ok());
  loop.deactivate();
  loop.shutdown();
  CHECK_EQUAL(0u, loop.counters().allocations);

  const auto qpos = ace::recorder::test::read_doubles(path, "/observations/qpos");
  CHECK_EQUAL(2000u, qpos.shape[0]);
  DOUBLES_EQUAL(10, qpos.values[0], 0);  // the first cycle of the episode
  DOUBLES_EQUAL(2009, qpos.values[1999 * 3], 0);
  const auto t = ace::recorder::test::read_doubles(path, "/timestamps/control");
  DOUBLES_EQUAL(1e6, t.values[1] - t.values[0], 0);  // stamped with the cycle start
  const auto exo = ace::recorder::test::read_doubles(path, "/ace/exo_joints");
  CHECK_EQUAL(500u, exo.shape[0]);  // cycles 12, 16, ..., 2008
  DOUBLES_EQUAL(12, exo.values[0], 0);
  const StreamCounts c = rec.counts(stream_index(Stream::Control));
  CHECK_EQUAL(2000u, c.offered);
  CHECK_EQUAL(2000u, c.written);
  CHECK_EQUAL(0u, c.dropped);
}
#endif
