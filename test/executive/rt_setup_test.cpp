#include "firmware_like/rt_setup.hpp"

#include <CppUTest/TestHarness.h>

#include <cstdint>
#include <cstring>
#include <thread>
#include <vector>

#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/syscall.h>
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
    const bool explained = r.ok ? std::strstr(r.message, "locked (mlockall") != nullptr
                                : std::strstr(r.message, "mlockall failed: ") != nullptr ||
                                      std::strstr(r.message,
                                                  "not locked: the memlock "
                                                  "limit is ") != nullptr;
    _exit(explained ? 0 : 1);
  }
  int status = -1;
  CHECK_EQUAL(pid, waitpid(pid, &status, 0));
  CHECK_TRUE(WIFEXITED(status));
  CHECK_EQUAL(0, WEXITSTATUS(status));
}

// Under a finite memlock limit, MCL_FUTURE would turn later allocations into failures: only an
// unlimited limit or CAP_IPC_LOCK makes locking safe.
TEST(RtSetup, MemoryIsLockedOnlyWhereLaterAllocationsStillSucceed) {
  CHECK_TRUE(ace::rt::memory_lock_is_safe(true, false));
  CHECK_TRUE(ace::rt::memory_lock_is_safe(false, true));
  CHECK_FALSE(ace::rt::memory_lock_is_safe(false, false));
}

// A process with an 8 MiB limit and no CAP_IPC_LOCK is told which limit to raise, and stays
// unlocked (VmLck 0 kB): its allocations beyond 8 MiB still succeed.
TEST(RtSetup, AFiniteLimitWithoutTheCapabilityLeavesMemoryUnlockedAndSaysWhy) {
  const pid_t pid = fork();
  if (pid == 0) {
    // Dropping CAP_IPC_LOCK from the effective set needs no privilege; as root it is present.
    if (geteuid() == 0) {
      struct Header {
        std::uint32_t version, pid;
      } header{0x20080522, 0};  // _LINUX_CAPABILITY_VERSION_3
      struct Data {
        std::uint32_t effective, permitted, inheritable;
      } data[2]{};
      if (syscall(SYS_capget, &header, data) != 0) _exit(2);
      data[0].effective &= ~(1u << 14);
      if (syscall(SYS_capset, &header, data) != 0) _exit(3);
    }
    rlimit limit{8u << 20, 8u << 20};
    if (setrlimit(RLIMIT_MEMLOCK, &limit) != 0) _exit(4);
    const auto r = ace::rt::lock_memory();
    if (r.ok || std::strstr(r.message, "the memlock limit is 8192 KiB") == nullptr) _exit(5);
    std::vector<char> big(64u << 20, 1);  // beyond the limit: still fine
    _exit(big[12345] == 1 ? 0 : 6);
  }
  int status = -1;
  CHECK_EQUAL(pid, waitpid(pid, &status, 0));
  CHECK_TRUE(WIFEXITED(status));
  CHECK_EQUAL(0, WEXITSTATUS(status));
}
