#pragma once
// Real-time set-up helpers. Each reports what it could not do and why (with errno's text) and
// never throws: on a desktop without RT privileges the loop still runs, only with more jitter.

#include <cstddef>

namespace ace::rt {

struct Result {
  bool ok = false;
  char message[192] = {};
};

// mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT): every page the process has touched or will
// touch stays in memory, so the loops' code and data cannot be evicted (a recorder filling the
// page cache would otherwise push out the binary's text, and the next cycle would wait for the
// disk). ONFAULT leaves the untouched parts of the mapped libraries and thread stacks alone; the
// loops touch theirs before they start (configure, warm-up, prefault_stack). With MCL_FUTURE
// every later mapping counts against RLIMIT_MEMLOCK, so under a finite limit without
// CAP_IPC_LOCK allocations would start failing mid-run: then nothing is locked and the result
// says which limit to raise.
Result lock_memory() noexcept;
// The decision above: an unlimited RLIMIT_MEMLOCK or CAP_IPC_LOCK.
bool memory_lock_is_safe(bool unlimited, bool cap_ipc_lock) noexcept;
// SCHED_FIFO at `priority` (1..99) for the calling thread.
Result set_fifo_priority(int priority) noexcept;
// Pins the calling thread to one CPU.
Result set_cpu_affinity(int cpu) noexcept;
// Sets the calling thread's timer slack (PR_SET_TIMERSLACK). Linux lets a normal thread's timed
// sleeps end up to 50 µs late by default so that wake-ups can be merged; a fixed-rate loop wants
// 1 ns. SCHED_FIFO threads ignore slack, so this matters most without RT privileges.
Result set_timer_slack(unsigned long nanoseconds) noexcept;
// Touches `bytes` of the calling thread's stack so later use does not fault pages in.
Result prefault_stack(std::size_t bytes) noexcept;
// True on a PREEMPT_RT kernel (/sys/kernel/realtime or "PREEMPT_RT" in uname).
bool has_realtime_kernel() noexcept;

}  // namespace ace::rt
