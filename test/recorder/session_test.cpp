// Episode control as a user interface drives it: requests return at once, run in order, and
// report back through status(); episodes are numbered without ever overwriting one.

#if __has_include(<hdf5.h>)
#include <filesystem>
#include <fstream>
#include <string>

#include "pipeline/recorder/episode_control.hpp"
#include "test/recorder/h5_read.hpp"
#include "test/recorder/temp_dir.hpp"

#include <CppUTest/TestHarness.h>
// After TestHarness.h, which it needs.
#include <CppUTest/MemoryLeakWarningPlugin.h>

using namespace ace::recorder;
using ace::recorder::test::string_attribute;

namespace {

SessionConfig session(const std::string& folder) {
  SessionConfig s;
  s.folder = folder;
  s.episode = ace::recorder::test::small_config("");
  return s;
}

}  // namespace

TEST_GROUP(EpisodeSession){};

TEST(EpisodeSession, EpisodesAreNumberedAfterTheHighestExistingOne) {
  ace::recorder::test::TempDir dir;
  const std::string folder = dir.file("");
  std::ofstream(dir.file("episode_3.hdf5")) << "an earlier take";
  std::ofstream(dir.file("episode_x.hdf5")) << "not numbered";
  Recorder rec;
  EpisodeControl control(rec, session(folder));
  control.start();
  control.wait_idle();
  EpisodeStatus s = control.status();
  CHECK_EQUAL(static_cast<int>(EpisodeState::Recording), static_cast<int>(s.state));
  CHECK_TRUE(s.path.find("episode_4.hdf5") != std::string::npos);
  CHECK_TRUE(s.started > 0 && s.started <= ace::monotonic_now());
  control.stop();
  control.start();
  control.stop();
  control.wait_idle();
  s = control.status();
  CHECK_TRUE(s.path.find("episode_5.hdf5") != std::string::npos);
  CHECK_EQUAL(2u, s.recorded);
  CHECK_EQUAL(static_cast<int>(EpisodeState::Idle), static_cast<int>(s.state));
  std::ifstream old(dir.file("episode_3.hdf5"));
  std::string text;
  std::getline(old, text);
  STRCMP_EQUAL("an earlier take", text.c_str());
}

TEST(EpisodeSession, MarkTaskAndDiscardApplyInOrder) {
  ace::recorder::test::TempDir dir;
  Recorder rec;
  EpisodeControl control(rec, session(dir.file("")));
  control.set_task("pour water");
  control.set_operator("bob");
  control.start();
  control.mark(Outcome::Failure);
  control.stop();
  control.start();  // episode_1, thrown away
  control.discard();
  control.wait_idle();
  const std::string kept = dir.file("episode_0.hdf5");
  STRCMP_EQUAL("failure", string_attribute(kept, "outcome").c_str());
  STRCMP_EQUAL("pour water", string_attribute(kept, "task").c_str());
  STRCMP_EQUAL("bob", string_attribute(kept, "operator").c_str());
  CHECK_FALSE(std::filesystem::exists(dir.file("episode_1.hdf5")));
  const EpisodeStatus s = control.status();
  CHECK_TRUE(s.message.find("discarded") != std::string::npos);
  CHECK_EQUAL(0u, s.pending);
  // Marking after stop rewrites the last saved episode.
  control.start();
  control.stop();
  control.mark(Outcome::Success);
  control.wait_idle();
  STRCMP_EQUAL("success", string_attribute(dir.file("episode_1.hdf5"), "outcome").c_str());
}

TEST(EpisodeSession, ARefusedRequestExplainsItselfInTheStatus) {
  ace::recorder::test::TempDir dir;
  Recorder rec;
  EpisodeControl control(rec, session(dir.file("no_such_folder")));
  control.stop();
  control.wait_idle();
  CHECK_TRUE(control.status().message.find("no episode is recording") != std::string::npos);
  control.start();
  control.wait_idle();
  CHECK_TRUE(control.status().message.find("does not exist") != std::string::npos);
  CHECK_EQUAL(static_cast<int>(EpisodeState::Idle), static_cast<int>(control.status().state));
}

TEST(EpisodeSession, CountersReachTheStatus) {
  ace::recorder::test::TempDir dir;
  Recorder rec;
  EpisodeControl control(rec, session(dir.file("")));
  control.start();
  control.wait_idle();
  ControlRecord c;
  for (int i = 0; i < 500; ++i) {
    c.stamp_ns = i;
    CHECK_TRUE(rec.sink().offer(c));
  }
  control.stop();
  control.wait_idle();
  const EpisodeStatus s = control.status();
  CHECK_EQUAL(500u, s.control.offered);
  CHECK_EQUAL(500u, s.control.written);
  CHECK_EQUAL(0u, s.control.dropped);
  CHECK_EQUAL(0u, s.exo.offered);
}
// status() read while the worker stops an episode: the file closing and the count moving on
// must look like one step. The worker allocates while this thread reads, so CppUTest's per-test
// leak accounting is off for the group.
TEST_GROUP(EpisodeSessionConcurrent){
    void setup() override{MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
}
void teardown() override {
  MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
}
}
;

TEST(EpisodeSessionConcurrent, IdleAfterAStopAlreadyCountsTheEpisode) {
  ace::recorder::test::TempDir dir;
  Recorder rec;
  EpisodeControl control(rec, session(dir.file("")));
  long idle_samples = 0;
  for (std::uint64_t episode = 0; episode < 10; ++episode) {
    control.start();
    control.wait_idle();
    CHECK_EQUAL(static_cast<int>(EpisodeState::Recording),
                static_cast<int>(control.status().state));
    control.stop();
    for (;;) {
      const EpisodeStatus s = control.status();
      if (s.state == EpisodeState::Idle) {
        ++idle_samples;
        CHECK_EQUAL(episode + 1, s.recorded);
      } else {
        CHECK_EQUAL(static_cast<int>(EpisodeState::Recording), static_cast<int>(s.state));
        CHECK_EQUAL(episode, s.recorded);
      }
      if (s.pending == 0) break;
    }
  }
  CHECK_TRUE(idle_samples >= 10);
}

#endif
