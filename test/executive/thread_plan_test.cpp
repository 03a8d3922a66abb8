// The priority plan: default CPU sets by core count (worked out by hand from the rule in
// thread_plan.hpp), CPU-list parsing, and what a thread of each class really gets from Linux.

#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdint>
#include <string>
#include <thread>

#include "firmware_like/thread_plan.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::rt;

namespace {

// The niceness a new thread starts with (the test may run under `nice`): a class never raises
// a thread above it.
int base_nice() {
  int nice = 0;
  std::thread t([&] { nice = getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid))); });
  t.join();
  return nice;
}

int expected_nice(int class_nice) {
  return class_nice > base_nice() ? class_nice : base_nice();
}

struct Observed {
  int policy = -1;
  int nice = -100;
  std::uint64_t slice_ns = 0;  // the fair-scheduler slice (sched_getattr); 0 where unreadable
  Result result;
};

// The kernel's struct sched_attr, as far as the slice.
struct SchedAttr {
  std::uint32_t size, policy;
  std::uint64_t flags;
  std::int32_t nice;
  std::uint32_t priority;
  std::uint64_t runtime, deadline, period;
};

// Runs apply_thread_class on a new thread (so the test thread keeps its own settings).
Observed observe(ThreadClass c) {
  Observed o;
  std::thread t([&] {
    o.result = apply_thread_class(c);
    o.policy = sched_getscheduler(0);
    o.nice = getpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)));
    SchedAttr attr{};
    if (syscall(SYS_sched_getattr, 0, &attr, sizeof attr, 0) == 0) o.slice_ns = attr.runtime;
  });
  t.join();
  return o;
}

}  // namespace

TEST_GROUP(ThreadPlan) {
  ThreadPlan saved;
  void setup() override {
    saved = thread_plan();
  }
  void teardown() override {
    set_thread_plan(saved);
  }
};

TEST(ThreadPlan, TwoCoresPinNothingAndOrderTheClasses) {
  const ThreadPlan p = default_thread_plan(2);
  for (const auto& c : p.classes) CHECK_EQUAL(0u, c.cpu_mask);
  CHECK(p[ThreadClass::kControl].policy == Policy::kBest);
  CHECK_EQUAL(kBestFifoPriority, p[ThreadClass::kControl].fifo_priority);
  CHECK_EQUAL(5, p[ThreadClass::kVision].nice);
  CHECK(p[ThreadClass::kRecorder].policy == Policy::kBatch);
  CHECK_EQUAL(10, p[ThreadClass::kRecorder].nice);
  CHECK(p[ThreadClass::kRender].policy == Policy::kBatch);
  CHECK_EQUAL(15, p[ThreadClass::kRender].nice);
}

TEST(ThreadPlan, BelowFourCoresTheControlLoopAloneGoesToTheQuietCpu) {
  for (int cpus : {2, 3}) {
    const ThreadPlan p = default_thread_plan(cpus, 0, 0);
    CHECK_EQUAL(1u, p[ThreadClass::kControl].cpu_mask);
    for (auto c : {ThreadClass::kDevice, ThreadClass::kVision, ThreadClass::kRecorder}) {
      CHECK_EQUAL(0u, p[c].cpu_mask);
    }
  }
  CHECK_EQUAL(2u, default_thread_plan(2, 0, 1)[ThreadClass::kControl].cpu_mask);
  // No quiet CPU, or one the machine does not have: nothing pinned.
  CHECK_EQUAL(0u, default_thread_plan(2, 0, -1)[ThreadClass::kControl].cpu_mask);
  CHECK_EQUAL(0u, default_thread_plan(2, 0, 5)[ThreadClass::kControl].cpu_mask);
  // Four cores and more keep their own layout: control on the last core.
  CHECK_EQUAL(8u, default_thread_plan(4, 0, 0)[ThreadClass::kControl].cpu_mask);
}

TEST(ThreadPlan, TheFlatPlanLeavesEveryThreadAtNormalPriority) {
  const ThreadPlan p = flat_thread_plan();
  for (const auto& c : p.classes) {
    CHECK(c.policy == Policy::kNormal);
    CHECK_EQUAL(0, c.nice);
    CHECK_EQUAL(0u, c.cpu_mask);
  }
  set_thread_plan(p);
  const Observed control = observe(ThreadClass::kControl);
  CHECK_EQUAL(SCHED_OTHER, control.policy);
  CHECK_EQUAL(0, control.nice);
}

TEST(ThreadPlan, FourAndEightCoresSplitTheCores) {
  // 4 cores: control 3, vision 1-2, the rest 0.
  ThreadPlan p = default_thread_plan(4);
  CHECK_EQUAL(0b1000u, p[ThreadClass::kControl].cpu_mask);
  CHECK_EQUAL(0b0110u, p[ThreadClass::kVision].cpu_mask);
  CHECK_EQUAL(0b0001u, p[ThreadClass::kRecorder].cpu_mask);
  CHECK_EQUAL(0b0001u, p[ThreadClass::kService].cpu_mask);
  CHECK_EQUAL(0b0001u, p[ThreadClass::kRender].cpu_mask);
  // 8 cores: control 7, vision 3-6, the rest 0-2.
  p = default_thread_plan(8);
  CHECK_EQUAL(0x80u, p[ThreadClass::kControl].cpu_mask);
  CHECK_EQUAL(0x78u, p[ThreadClass::kVision].cpu_mask);
  CHECK_EQUAL(0x07u, p[ThreadClass::kRecorder].cpu_mask);
}

TEST(ThreadPlan, InProcessDevicesShareTheControlCpusButNeverRealTime) {
  const ThreadPlan p = default_thread_plan(4, 80);
  CHECK(p[ThreadClass::kDevice].policy == Policy::kNormal);
  CHECK_EQUAL(0, p[ThreadClass::kDevice].nice);
  CHECK_EQUAL(p[ThreadClass::kControl].cpu_mask, p[ThreadClass::kDevice].cpu_mask);
}

TEST(ThreadPlan, TheDevicesAskTheFairSchedulerForAShortSlice) {
  const ThreadPlan p = default_thread_plan(2);
  CHECK_EQUAL(kShortSliceUs, p[ThreadClass::kDevice].slice_us);
  CHECK_EQUAL(kShortSliceUs, p[ThreadClass::kControl].slice_us);
  CHECK_EQUAL(0u, p[ThreadClass::kVision].slice_us);
  for (const auto& c : flat_thread_plan().classes) CHECK_EQUAL(0u, c.slice_us);
  set_thread_plan(p);
  const Observed device = observe(ThreadClass::kDevice);
  if (std::string(device.result.message).find("not supported by this kernel") !=
      std::string::npos) {
    // Before Linux 6.12 the field is accepted and ignored; the message says so.
    return;
  }
  STRCMP_CONTAINS("device: nice 0, slice 100 us", device.result.message);
  CHECK_EQUAL(std::uint64_t{kShortSliceUs} * 1000, device.slice_ns);
  // A class without a slice keeps the kernel's default, which is longer.
  const std::uint64_t vision_slice = observe(ThreadClass::kVision).slice_ns;
  CHECK_TRUE(vision_slice == 0 || vision_slice > std::uint64_t{kShortSliceUs} * 1000);
}

TEST(ThreadPlan, FifoWhenRequested) {
  const ThreadPlan p = default_thread_plan(2, 80);
  CHECK(p[ThreadClass::kControl].policy == Policy::kFifo);
  CHECK_EQUAL(80, p[ThreadClass::kControl].fifo_priority);
  CHECK(p[ThreadClass::kVision].policy == Policy::kNormal);
  CHECK(default_thread_plan(2, -1)[ThreadClass::kControl].policy == Policy::kNormal);
}

TEST(ThreadPlan, TheControlLoopTakesTheBestItMay) {
  set_thread_plan(default_thread_plan(2));
  const Observed control = observe(ThreadClass::kControl);
  if (control.policy == SCHED_FIFO) {
    STRCMP_CONTAINS("control: SCHED_FIFO 40", control.result.message);
  } else {
    // Without the privilege: the normal policy at the lowest niceness the limits allow.
    CHECK_EQUAL(SCHED_OTHER, control.policy);
    CHECK_TRUE(control.nice <= base_nice());
    STRCMP_CONTAINS("SCHED_FIFO not permitted", control.result.message);
  }
}

TEST(ThreadPlan, CpuLists) {
  std::uint64_t mask = 99;
  std::string why;
  CHECK_TRUE(parse_cpu_list("", 4, mask, why));
  CHECK_EQUAL(0u, mask);
  CHECK_TRUE(parse_cpu_list("any", 4, mask, why));
  CHECK_EQUAL(0u, mask);
  CHECK_TRUE(parse_cpu_list("3", 4, mask, why));
  CHECK_EQUAL(0b1000u, mask);
  CHECK_TRUE(parse_cpu_list("0,2-3", 4, mask, why));
  CHECK_EQUAL(0b1101u, mask);
  CHECK_FALSE(parse_cpu_list("4", 4, mask, why));
  STRCMP_CONTAINS("CPU 4 does not exist (this machine has 4)", why.c_str());
  for (const char* bad : {"x", "2-1", "-1", "1,", "1-2x", "1 2"}) {
    CHECK_FALSE_TEXT(parse_cpu_list(bad, 4, mask, why), bad);
    STRCMP_CONTAINS("is not a CPU list", why.c_str());
  }
}

TEST(ThreadPlan, EachClassGetsItsPolicyAndNiceness) {
  ThreadPlan p = default_thread_plan(2);
  set_thread_plan(p);
  const Observed vision = observe(ThreadClass::kVision);
  CHECK_TRUE_TEXT(vision.result.ok, vision.result.message);
  CHECK_EQUAL(SCHED_OTHER, vision.policy);
  CHECK_EQUAL(expected_nice(5), vision.nice);
  const Observed recorder = observe(ThreadClass::kRecorder);
  CHECK_EQUAL(SCHED_BATCH, recorder.policy);
  CHECK_EQUAL(expected_nice(10), recorder.nice);
  STRCMP_CONTAINS("recorder: SCHED_BATCH nice 10", recorder.result.message);
  const Observed render = observe(ThreadClass::kRender);
  CHECK_EQUAL(SCHED_BATCH, render.policy);
  CHECK_EQUAL(expected_nice(15), render.nice);
  // Idle is available for a class a deployment wants to run only on spare cycles.
  p[ThreadClass::kRender] = {Policy::kIdle, 0, 0, 0};
  set_thread_plan(p);
  CHECK_EQUAL(SCHED_IDLE, observe(ThreadClass::kRender).policy);
}

TEST(ThreadPlan, CpuMaskIsApplied) {
  ThreadPlan p = default_thread_plan(2);
  p[ThreadClass::kService].cpu_mask = 0b1;  // CPU 0 exists everywhere
  set_thread_plan(p);
  int cpu_count = -1;
  std::thread t([&] {
    (void)apply_thread_class(ThreadClass::kService);
    cpu_set_t set;
    CPU_ZERO(&set);
    if (sched_getaffinity(0, sizeof set, &set) == 0) cpu_count = CPU_COUNT(&set);
  });
  t.join();
  CHECK_EQUAL(1, cpu_count);
}

TEST(ThreadPlan, DescribeNamesEveryClass) {
  const std::string text = describe(default_thread_plan(4, 80));
  STRCMP_CONTAINS("control=SCHED_FIFO 80 (CPU 3)", text.c_str());
  STRCMP_CONTAINS("control=best (SCHED_FIFO 40 where permitted), slice 100 us (any CPU)",
                  describe(default_thread_plan(2)).c_str());
  STRCMP_CONTAINS("device=nice 0, slice 100 us (CPU 3)", text.c_str());
  STRCMP_CONTAINS("vision=nice 5 (CPU 1-2)", text.c_str());
  STRCMP_CONTAINS("recorder=SCHED_BATCH nice 10 (CPU 0)", text.c_str());
  STRCMP_CONTAINS("render=SCHED_BATCH nice 15 (CPU 0)", text.c_str());
}

TEST(ThreadPlan, ApplyingAClassNamesTheThread) {
  char name[32] = "";
  std::thread t([&] {
    (void)apply_thread_class(ThreadClass::kVision, "vision_right_and_more");
    pthread_getname_np(pthread_self(), name, sizeof name);
  });
  t.join();
  STRCMP_EQUAL("vision_right_an", name);  // the kernel keeps 15 characters
}
