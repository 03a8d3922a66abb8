#pragma once
// Which CPU the devices interrupt least. On a board too small to give the control loop a CPU of
// its own, the loop still loses least where the disk's, the network's and the USB's interrupt
// handlers run least: a handler preempts even a SCHED_FIFO thread. Reading /proc/interrupts needs
// no privilege; moving the interrupts (smp_affinity) would.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ace::rt {

struct CpuInterrupts {
  int cpu = 0;
  std::uint64_t count = 0;
};

// Interrupts served by each online CPU since boot, from /proc/interrupts' text, counting only
// the numbered lines (device interrupt sources); the named lines (LOC, RES, CAL, IPI...) every
// CPU takes alike are left out. One entry per column of the header ("CPU0 CPU1 ...", offline
// CPUs absent); empty when the text has no such header.
std::vector<CpuInterrupts> device_interrupts_per_cpu(std::string_view text);

// The CPU with clearly the fewest device interrupts: at most three quarters of the busiest
// CPU's count (a per-CPU timer counted on every CPU then hides a small difference, and the
// answer is -1, no preference). -1 too for fewer than two CPUs or no interrupts at all.
int quietest_cpu(const std::vector<CpuInterrupts>& per_cpu);

// /proc/interrupts' text, "" when it cannot be read.
std::string read_proc_interrupts();

}  // namespace ace::rt
