#pragma once
// The priority plan: which thread wins when the cores are short. Every thread of a run belongs
// to one class, and the plan gives each class its scheduling policy, niceness and CPUs:
//
//   control   the fixed-rate control loop: the highest the process may take (kBest):
//             SCHED_FIFO at kBestFifoPriority where permitted (root, CAP_SYS_NICE or an 'rtprio'
//             limit), else the lowest niceness RLIMIT_NICE allows down to -10, else nice 0, in
//             both normal cases with a short fair-scheduler slice (kShortSliceUs). An
//             unprivileged process cannot raise a thread, only lower the others, and that is
//             what decides who loses under contention. --fifo N asks a fixed FIFO priority.
//   device    an in-process device emulator on the control loop's path (the simulated rig's
//             servo bus, the xArm mock): nice 0 with the short slice on the control class's
//             CPUs, never lowered, and never real-time (a busy FIFO emulator starves the
//             normal-priority peers it serves)
//   vision    camera trackers and their frame feeders: nice 5
//   recorder  the episode writer: SCHED_BATCH, nice 10 (its ring absorbs the delay)
//   service   gRPC, the web console, the terminal keys: nice 5 (mostly asleep; wakes promptly for
//             an e-stop)
//   render    PNG frames of the robot: SCHED_BATCH, nice 15 (frames are skipped, never waited
//             for)
//
// Default CPU sets by core count: 2 and 3 cores, none (the priorities decide), or, when asked
// (quiet_cpu below), the control loop alone on the CPU the devices interrupt clearly least
// (firmware_like/interrupt_load.hpp); 4 cores, control on the last core, vision on the two before
// it, the rest on core 0; 8 and more, control on the last, vision on the four before it, the
// rest on the others. Threads apply their class themselves as
// they start (apply_thread_class); the plan is set once before any of them starts.

#include <array>
#include <cstdint>
#include <string>

#include "firmware_like/rt_setup.hpp"

namespace ace::rt {

enum class ThreadClass : std::uint8_t { kControl, kDevice, kVision, kRecorder, kService, kRender };
inline constexpr int kThreadClasses = 6;
const char* to_string(ThreadClass c) noexcept;

enum class Policy : std::uint8_t { kNormal, kBatch, kIdle, kFifo, kBest };

// The automatic control priority: below the 50 of PREEMPT_RT's interrupt threads, below the
// 80 the docs suggest for an explicit --fifo.
inline constexpr int kBestFifoPriority = 40;

// The slice the control loop (when not real-time) and the device emulators ask for: the
// smallest the kernel accepts. Their work per wake-up is tens of microseconds.
inline constexpr std::uint32_t kShortSliceUs = 100;

struct ClassPolicy {
  Policy policy = Policy::kNormal;
  int nice = 0;                // kNormal and kBatch
  int fifo_priority = 0;       // kFifo
  std::uint64_t cpu_mask = 0;  // bit i: CPU i; 0: any CPU
  // The time slice asked of the fair scheduler (sched_attr.sched_runtime; EEVDF, Linux 6.12+),
  // in microseconds, 0 for the kernel's default. A thread with a short slice has an early
  // virtual deadline when it wakes and preempts a busy thread of equal niceness at once instead
  // of waiting out that thread's slice. Unprivileged; ignored where the policy is SCHED_FIFO.
  std::uint32_t slice_us = 0;
};

struct ThreadPlan {
  std::array<ClassPolicy, kThreadClasses> classes{};
  ClassPolicy& operator[](ThreadClass c) { return classes[static_cast<std::size_t>(c)]; }
  const ClassPolicy& operator[](ThreadClass c) const {
    return classes[static_cast<std::size_t>(c)];
  }
};

// The default plan for a machine with `cpus` online CPUs; control_fifo > 0 asks SCHED_FIFO at
// that priority for the control loop, 0 the best available (kBest), < 0 the normal policy.
// quiet_cpu >= 0 (quietest_cpu()) is where the control loop goes on fewer than 4 CPUs.
ThreadPlan default_thread_plan(int cpus, int control_fifo = 0, int quiet_cpu = -1);

// No plan: every class SCHED_OTHER at nice 0 on any CPU, what a program gets that sets nothing
// (`loops.thread_plan: flat`; the contention bench's "before").
ThreadPlan flat_thread_plan();

// "3", "1-2", "0,2-3" -> a mask; "" or "any" -> 0. False with `error` set on a malformed list or
// a CPU beyond `cpus`.
bool parse_cpu_list(const std::string& text, int cpus, std::uint64_t& mask, std::string& error);

// The process-wide plan. Set before threads start; read by each thread as it starts.
void set_thread_plan(const ThreadPlan& plan) noexcept;
ThreadPlan thread_plan() noexcept;

// Applies `c`'s settings of the process plan to the calling thread, and names it `name` (at
// most 15 characters are kept; `top -H`, `ps -L` and debuggers show it) unless null. The result
// says what took effect (or why not: SCHED_FIFO without the privilege falls back to the normal
// policy).
Result apply_thread_class(ThreadClass c, const char* name = nullptr) noexcept;

// One line for the run's summary: "control=SCHED_FIFO 80 (CPU 3), vision=nice 5 (CPU 1-2), …".
std::string describe(const ThreadPlan& plan);

}  // namespace ace::rt
