// What holds in every build, with or without HDF5 (cross builds have no HDF5): the sink refuses
// records outside an episode, and an episode either starts or says why it cannot.

#include <memory>
#include <string>

#include "pipeline/recorder/episode_file.hpp"
#include "pipeline/recorder/recorder.hpp"
#include "test/recorder/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::recorder;

TEST_GROUP(RecorderAnyBuild){};

TEST(RecorderAnyBuild, OutsideAnEpisodeOffersAreRefusedAndNotCounted) {
  Recorder rec({false});
  CHECK_FALSE(rec.sink().recording());
  CHECK_FALSE(rec.sink().offer(ControlRecord{}));
  CHECK_FALSE(rec.sink().offer_image(0, *std::make_unique<ImageRecord>()));
  CHECK_FALSE(rec.sink().offer_image(kMaxCameras, *std::make_unique<ImageRecord>()));
  CHECK_EQUAL(0u, rec.counts(stream_index(Stream::Control)).offered);
  CHECK_FALSE(rec.active());
}

TEST(RecorderAnyBuild, WithoutHdf5AnEpisodeIsRefusedWithTheReason) {
  ace::recorder::test::TempDir dir;
  Recorder rec({false});
  const ace::Status s = rec.start(ace::recorder::test::small_config(dir.file("e.hdf5")));
  if (hdf5_available()) {
    CHECK_TRUE(s.is_ok());
    CHECK_TRUE(rec.stop().is_ok());
  } else {
    CHECK_FALSE(s.is_ok());
    STRCMP_CONTAINS("no HDF5 support", s.message().c_str());
  }
}
