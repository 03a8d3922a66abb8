// A recording process killed with SIGKILL: earlier episodes stay intact, the interrupted one
// keeps what was flushed and reads as incomplete.

#if __has_include(<hdf5.h>)
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include "pipeline/recorder/episode_inspect.hpp"
#include "pipeline/recorder/recorder.hpp"
#include "test/recorder/temp_dir.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::recorder;

namespace {

constexpr int kFirstRows = 1500;
constexpr int kFlushedRows = 1200;

// The child: one whole episode, then a second one flushed at kFlushedRows and still running
// (unflushed rows keep arriving) when the parent kills it.
[[noreturn]] void child(const std::string& first, const std::string& second, int ready_fd) {
  Recorder rec;
  auto config = ace::recorder::test::small_config(first);
  config.flush_interval = 3600 * ace::kNanosPerSecond;  // only the explicit flush counts
  ControlRecord c;
  if (!rec.start(config)) _exit(10);
  for (int i = 0; i < kFirstRows; ++i) {
    c.stamp_ns = i;
    while (!rec.sink().offer(c)) usleep(100);
  }
  if (!rec.stop()) _exit(11);
  config.path = second;
  if (!rec.start(config)) _exit(12);
  for (int i = 0; i < kFlushedRows; ++i) {
    c.stamp_ns = i;
    while (!rec.sink().offer(c)) usleep(100);
  }
  if (!rec.flush_now()) _exit(13);
  const char ready = 'r';
  if (write(ready_fd, &ready, 1) != 1) _exit(14);
  for (std::int64_t i = kFlushedRows;; ++i) {
    c.stamp_ns = i;
    (void)rec.sink().offer(c);
    usleep(50);
  }
}

}  // namespace

TEST_GROUP(CrashSafety){};

TEST(CrashSafety, SigkillMidEpisodeLeavesEarlierFilesIntactAndTheLastMarkedIncomplete) {
  ace::recorder::test::TempDir dir;
  const std::string first = dir.file("episode_0.hdf5");
  const std::string second = dir.file("episode_1.hdf5");
  int fds[2];
  CHECK_EQUAL(0, pipe(fds));
  const pid_t pid = fork();
  CHECK_TRUE(pid >= 0);
  if (pid == 0) {
    close(fds[0]);
    child(first, second, fds[1]);
  }
  close(fds[1]);
  char ready = 0;
  const ssize_t n = read(fds[0], &ready, 1);
  close(fds[0]);
  usleep(20'000);  // let unflushed rows pile up in the writer's buffers
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  CHECK_EQUAL(1, n);
  CHECK_TRUE(WIFSIGNALED(status));

  EpisodeReport report;
  CHECK_TRUE(inspect_episode(first, report).is_ok());
  CHECK_TRUE(report.complete);
  CHECK_TRUE(report.errors.empty());
  CHECK_EQUAL(static_cast<std::uint64_t>(kFirstRows), report.streams.at(0).rows);

  const ace::Status opened = inspect_episode(second, report);
  if (opened.is_ok()) {
    CHECK_FALSE(report.complete);
    CHECK_TRUE(report.errors.at(0).find("incomplete") != std::string::npos ||
               report.errors.size() > 1);
    bool found = false;
    for (const auto& s : report.streams) {
      if (s.name == "control") {
        found = true;
        CHECK_TRUE(s.rows >= static_cast<std::uint64_t>(kFlushedRows));
      }
    }
    CHECK_TRUE(found);
  } else {
    // Not readable at all is allowed only with a clear reason.
    CHECK_TRUE(opened.message().find("truncated or damaged") != std::string::npos);
  }
}
#endif
