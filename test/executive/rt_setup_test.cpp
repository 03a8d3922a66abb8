#include "firmware_like/rt_setup.hpp"

#include <CppUTest/TestHarness.h>

#include <cstring>
#include <thread>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

TEST_GROUP(RtSetup){};

TEST(RtSetup, OutOfRangePriorityIsRefusedWithTheValidRange) {
  const auto r = ace::rt::set_fifo_priority(500);
  CHECK_FALSE(r.ok);
  CHECK_TRUE(std::strstr(r.message, "outside 1..99") != nullptr);
}

TEST(RtSetup, PriorityEitherWorksOrSaysWhy) {
  std::thread t([] {
    const auto r = ace::rt::set_fifo_priority(10);
    if (!r.ok) CHECK_TRUE(std::strstr(r.message, "SCHED_FIFO failed: ") != nullptr);
  });
  t.join();
}

TEST(RtSetup, AffinityToAnExistingCpuWorksAndAMissingCpuIsNamed) {
  std::thread t([] {
    CHECK_TRUE(ace::rt::set_cpu_affinity(0).ok);
    const auto r = ace::rt::set_cpu_affinity(4096);
    CHECK_FALSE(r.ok);
    CHECK_TRUE(std::strstr(r.message, "CPU 4096 does not exist") != nullptr);
  });
  t.join();
}

TEST(RtSetup, TimerSlackIsSetForTheCallingThread) {
  std::thread t([] {
    CHECK_TRUE(ace::rt::set_timer_slack(1).ok);
    CHECK_EQUAL(1, prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0));
  });
  t.join();
}

TEST(RtSetup, StackPrefaultHasALimit) {
  CHECK_TRUE(ace::rt::prefault_stack(64 * 1024).ok);
  CHECK_FALSE(ace::rt::prefault_stack(64 * 1024 * 1024).ok);
}

TEST(RtSetup, MemoryLockEitherWorksOrSaysWhy) {
  // In a child process: locking the test process itself would change the other tests.
  const pid_t pid = fork();
  if (pid == 0) {
    const auto r = ace::rt::lock_memory();
    const bool explained = r.ok ? std::strstr(r.message, "memory locked") != nullptr
                                : std::strstr(r.message, "mlockall failed: ") != nullptr;
    _exit(explained ? 0 : 1);
  }
  int status = -1;
  CHECK_EQUAL(pid, waitpid(pid, &status, 0));
  CHECK_TRUE(WIFEXITED(status));
  CHECK_EQUAL(0, WEXITSTATUS(status));
}
