// The producer half: never allocates, never waits, counts what it drops.

#if __has_include(<hdf5.h>)
#include <cerrno>
#include <string>

#include "firmware_like/alloc_guard.hpp"
#include "pipeline/recorder/recorder.hpp"
#include "test/recorder/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::recorder;

TEST_GROUP(RecordSink){};

TEST(RecordSink, OffersDoNotAllocate) {
  ace::recorder::test::TempDir dir;
  Recorder rec({false});
  CHECK_TRUE(rec.start(ace::recorder::test::small_config(dir.file("a.hdf5"))).is_ok());
  static ImageRecord img;
  ControlRecord c;
  ExoRecord e;
  HandRecord h;
  std::uint64_t allocations = 0;
  {
    ace::alloc::Scope scope;
    for (int i = 0; i < 3000; ++i) {
      c.stamp_ns = i;
      (void)rec.sink().offer(c);
      (void)rec.sink().offer(e);
      (void)rec.sink().offer(h);
      if (i % 300 == 0) (void)rec.sink().offer_image(0, img);
      (void)rec.sink().recording();
      (void)rec.sink().failed();
    }
    allocations = scope.allocations();
  }
  CHECK_EQUAL(0u, allocations);
  CHECK_TRUE(rec.stop().is_ok());
}

TEST(RecordSink, AFullRingDropsAndCountsInsteadOfWaiting) {
  ace::recorder::test::TempDir dir;
  Recorder rec({false});  // nobody drains until stop()
  CHECK_TRUE(rec.start(ace::recorder::test::small_config(dir.file("full.hdf5"))).is_ok());
  ControlRecord c;
  int accepted = 0;
  for (std::size_t i = 0; i < kControlRing + 10; ++i) accepted += rec.sink().offer(c) ? 1 : 0;
  CHECK_EQUAL(static_cast<int>(kControlRing), accepted);
  StreamCounts counts = rec.counts(stream_index(Stream::Control));
  CHECK_EQUAL(kControlRing + 10, counts.offered);
  CHECK_EQUAL(10u, counts.dropped);
  CHECK_TRUE(rec.stop().is_ok());
  counts = rec.counts(stream_index(Stream::Control));
  CHECK_EQUAL(kControlRing, counts.written);
}

TEST(RecordSink, WriterThreadDrainsWhileTheProducerRuns) {
  ace::recorder::test::TempDir dir;
  Recorder rec;  // real writer thread
  auto config = ace::recorder::test::small_config(dir.file("threaded.hdf5"));
  config.flush_interval = 5 * ace::kNanosPerMilli;
  CHECK_TRUE(rec.start(config).is_ok());
  ControlRecord c;
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    c.stamp_ns = i;
    accepted += rec.sink().offer(c) ? 1 : 0;
  }
  CHECK_TRUE(rec.stop().is_ok());
  const StreamCounts counts = rec.counts(stream_index(Stream::Control));
  CHECK_EQUAL(20000u, counts.offered);
  CHECK_EQUAL(static_cast<std::uint64_t>(accepted), counts.written);
  CHECK_EQUAL(counts.offered, counts.written + counts.dropped);
}
#endif
