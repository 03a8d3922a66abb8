// The file a recorded episode leaves behind: ACT/ALOHA-style datasets, ace streams, timestamps
// and attributes, with the exact values that were offered.

#if __has_include(<hdf5.h>)
#include <string>

#include "pipeline/recorder/recorder.hpp"
#include "test/recorder/h5_read.hpp"
#include "test/recorder/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::recorder;
using ace::recorder::test::read_doubles;

namespace {

constexpr int kRows = 2500;  // more than two 1000-row chunks, so a partial chunk is flushed too

ControlRecord control_row(int i) {
  ControlRecord r;
  r.stamp_ns = 1'000'000'000 + static_cast<ace::Nanos>(i) * 1'000'000;
  for (int j = 0; j < 3; ++j) r.qpos[j] = i + 0.25 * j;
  for (int j = 0; j < 3; ++j) r.qvel[j] = 0.001 * i - j;
  for (int j = 0; j < 2; ++j) r.action[j] = -i - 0.5 * j;
  r.mode = static_cast<std::uint8_t>(i % 3);
  r.faults = static_cast<std::uint64_t>(i % 2) << 40;
  return r;
}

}  // namespace

TEST_GROUP(RecorderLayout){};

TEST(RecorderLayout, EveryStreamLandsAtItsPathWithTheOfferedValues) {
  ace::recorder::test::TempDir dir;
  const std::string path = dir.file("episode_0.hdf5");
  Recorder rec({false});
  CHECK_TRUE(rec.start(ace::recorder::test::small_config(path)).is_ok());
  RecordSink& sink = rec.sink();
  for (int i = 0; i < kRows; ++i) {
    CHECK_TRUE(sink.offer(control_row(i)));
    if (i % 10 == 0) {
      ExoRecord e;
      e.stamp_ns = control_row(i).stamp_ns;
      for (int j = 0; j < 4; ++j) e.exo_joints[j] = 0.1 * j + i;
      for (int j = 0; j < 7; ++j) e.wrist_pose[j] = j;
      CHECK_TRUE(sink.offer(e));
    }
    if (i % 100 == 0) {
      HandRecord h;
      h.stamp_ns = control_row(i).stamp_ns;
      for (int k = 0; k < 21; ++k)
        for (int a = 0; a < 3; ++a) h.keypoints[k][a] = static_cast<float>(k * 3 + a);
      CHECK_TRUE(sink.offer(h));
      static ImageRecord img;
      img.stamp_ns = h.stamp_ns;
      for (int b = 0; b < 8 * 4 * 3; ++b) img.rgb[b] = static_cast<std::uint8_t>(b + i / 100);
      CHECK_TRUE(sink.offer_image(0, img));
    }
    if (i % 1000 == 999) rec.service();  // stay well inside the ring's 4096 slots
  }
  CHECK_TRUE(rec.mark(Outcome::Success).is_ok());
  CHECK_TRUE(rec.stop().is_ok());

  const auto qpos = read_doubles(path, "/observations/qpos");
  CHECK_TRUE(qpos.ok);
  CHECK_EQUAL(2u, qpos.shape.size());
  CHECK_EQUAL(static_cast<hsize_t>(kRows), qpos.shape[0]);
  CHECK_EQUAL(3u, qpos.shape[1]);
  DOUBLES_EQUAL(1234 + 0.5, qpos.values[1234 * 3 + 2], 0);
  const auto qvel = read_doubles(path, "/observations/qvel");
  CHECK_EQUAL(static_cast<hsize_t>(kRows), qvel.shape[0]);
  CHECK_EQUAL(3u, qvel.shape[1]);
  DOUBLES_EQUAL(0.001 * 2000 - 1, qvel.values[2000 * 3 + 1], 1e-12);
  const auto action = read_doubles(path, "/action");
  CHECK_EQUAL(static_cast<hsize_t>(kRows), action.shape[0]);
  CHECK_EQUAL(2u, action.shape[1]);
  DOUBLES_EQUAL(-2499 - 0.5, action.values[2499 * 2 + 1], 0);
  const auto t = read_doubles(path, "/timestamps/control");
  CHECK_EQUAL(1u, t.shape.size());
  DOUBLES_EQUAL(1e9 + 2499 * 1e6, t.values[2499], 0);
  const auto mode = read_doubles(path, "/ace/mode");
  DOUBLES_EQUAL(2, mode.values[5], 0);  // 5 % 3
  const auto faults = read_doubles(path, "/ace/faults");
  DOUBLES_EQUAL(1099511627776.0, faults.values[7], 0);  // 2^40

  const auto exo = read_doubles(path, "/ace/exo_joints");
  CHECK_EQUAL(250u, exo.shape[0]);  // every 10th of 2500
  CHECK_EQUAL(4u, exo.shape[1]);
  DOUBLES_EQUAL(20 + 0.3, exo.values[2 * 4 + 3], 1e-12);
  const auto wrist = read_doubles(path, "/ace/wrist_pose");
  CHECK_EQUAL(7u, wrist.shape[1]);
  DOUBLES_EQUAL(6, wrist.values[6], 0);
  CHECK_EQUAL(250u, read_doubles(path, "/timestamps/exo").shape[0]);

  const auto hand = read_doubles(path, "/ace/hand_keypoints");
  CHECK_EQUAL(3u, hand.shape.size());
  CHECK_EQUAL(25u, hand.shape[0]);
  CHECK_EQUAL(21u, hand.shape[1]);
  CHECK_EQUAL(3u, hand.shape[2]);
  DOUBLES_EQUAL(20 * 3 + 2, hand.values[20 * 3 + 2], 0);

  const auto img = read_doubles(path, "/observations/images/top");
  CHECK_EQUAL(4u, img.shape.size());
  CHECK_EQUAL(25u, img.shape[0]);
  CHECK_EQUAL(4u, img.shape[1]);  // height
  CHECK_EQUAL(8u, img.shape[2]);  // width
  CHECK_EQUAL(3u, img.shape[3]);
  // Frame 3, pixel (row 1, column 2), blue: byte (1*8+2)*3+2 = 32, value 32 + 3.
  DOUBLES_EQUAL(35, img.values[3 * 96 + 32], 0);
  CHECK_EQUAL(25u, read_doubles(path, "/timestamps/top").shape[0]);

  using ace::recorder::test::int_attribute;
  using ace::recorder::test::string_attribute;
  CHECK_EQUAL(1, int_attribute(path, "complete"));
  CHECK_EQUAL(0, int_attribute(path, "sim"));
  CHECK_EQUAL(0, int_attribute(path, "dropped_control"));
  STRCMP_EQUAL("success", string_attribute(path, "outcome").c_str());
  STRCMP_EQUAL("xarm7_ability", string_attribute(path, "platform").c_str());
  STRCMP_EQUAL("cfg-1234", string_attribute(path, "config_hash").c_str());
  STRCMP_EQUAL("calib-2024-05", string_attribute(path, "calibration").c_str());
  STRCMP_EQUAL("alice", string_attribute(path, "operator").c_str());
  STRCMP_EQUAL("stack cups", string_attribute(path, "task").c_str());
  STRCMP_EQUAL("0.1.0", string_attribute(path, "software_version").c_str());
  CHECK_EQUAL(20u, string_attribute(path, "start_time").size());  // 2026-01-02T03:04:05Z

  const StreamCounts c = rec.counts(stream_index(Stream::Control));
  CHECK_EQUAL(static_cast<std::uint64_t>(kRows), c.offered);
  CHECK_EQUAL(static_cast<std::uint64_t>(kRows), c.written);
  CHECK_EQUAL(0u, c.dropped);
}

TEST(RecorderLayout, AStreamThatIsNotConfiguredIsNeitherAcceptedNorWritten) {
  ace::recorder::test::TempDir dir;
  const std::string path = dir.file("no_exo.hdf5");
  auto config = ace::recorder::test::small_config(path);
  config.exo_dim = 0;
  Recorder rec({false});
  CHECK_TRUE(rec.start(config).is_ok());
  CHECK_FALSE(rec.sink().offer(ExoRecord{}));
  CHECK_TRUE(rec.sink().offer(control_row(0)));
  CHECK_TRUE(rec.stop().is_ok());
  CHECK_FALSE(read_doubles(path, "/ace/exo_joints").ok);
  CHECK_EQUAL(1u, read_doubles(path, "/observations/qpos").shape[0]);
}
#endif
