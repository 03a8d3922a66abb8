#include "firmware_like/rt_setup.hpp"

#include "firmware_like/proc_status.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace ace::rt {

namespace {
Result success(const char* what) noexcept {
  Result r;
  r.ok = true;
  std::snprintf(r.message, sizeof r.message, "%s", what);
  return r;
}
Result failure(const char* what, int err, const char* hint) noexcept {
  Result r;
  std::snprintf(r.message, sizeof r.message, "%s failed: %s%s%s", what, std::strerror(err),
                hint[0] ? "; " : "", hint);
  return r;
}

// CAP_IPC_LOCK in the effective set (/proc/self/status CapEff, bit 14).
bool has_cap_ipc_lock() noexcept {
  constexpr unsigned kCapIpcLock = 14;
  unsigned long long caps = 0;
  return read_proc_self_status("CapEff", caps, 16) && ((caps >> kCapIpcLock) & 1ULL) != 0;
}

}  // namespace

bool memory_lock_is_safe(bool unlimited, bool cap_ipc_lock) noexcept {
  return unlimited || cap_ipc_lock;
}

Result lock_memory() noexcept {
  rlimit limit{};
  const bool unlimited = getrlimit(RLIMIT_MEMLOCK, &limit) == 0 && limit.rlim_cur == RLIM_INFINITY;
  if (!memory_lock_is_safe(unlimited, has_cap_ipc_lock())) {
    Result r;
    std::snprintf(r.message, sizeof r.message,
                  "not locked: the memlock limit is %llu KiB, and once locked every "
                  "allocation past it would fail; set memlock unlimited (limits.conf; the "
                  "package does)",
                  static_cast<unsigned long long>(limit.rlim_cur) / 1024);
    return r;
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT) == 0) {
    return success("locked (mlockall, on fault)");
  }
  const int err = errno;
  return failure("mlockall", err,
                 err == ENOMEM || err == EPERM
                     ? "raise 'memlock' in /etc/security/limits.conf or run with CAP_IPC_LOCK"
                     : "");
}

Result set_fifo_priority(int priority) noexcept {
  const int lo = sched_get_priority_min(SCHED_FIFO);
  const int hi = sched_get_priority_max(SCHED_FIFO);
  if (priority < lo || priority > hi) {
    Result r;
    std::snprintf(r.message, sizeof r.message, "SCHED_FIFO priority %d outside %d..%d", priority,
                  lo, hi);
    return r;
  }
  sched_param param{};
  param.sched_priority = priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (err == 0) {
    Result r;
    r.ok = true;
    std::snprintf(r.message, sizeof r.message, "SCHED_FIFO priority %d", priority);
    return r;
  }
  return failure(
      "SCHED_FIFO", err,
      err == EPERM ? "raise 'rtprio' in /etc/security/limits.conf or grant CAP_SYS_NICE" : "");
}

Result set_cpu_affinity(int cpu) noexcept {
  const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  if (cpu < 0 || cpu >= cpus) {
    Result r;
    std::snprintf(r.message, sizeof r.message, "CPU %d does not exist (this machine has %ld)", cpu,
                  cpus);
    return r;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  const int err = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
  if (err == 0) {
    Result r;
    r.ok = true;
    std::snprintf(r.message, sizeof r.message, "pinned to CPU %d", cpu);
    return r;
  }
  return failure("CPU affinity", err, "");
}

Result set_timer_slack(unsigned long nanoseconds) noexcept {
  if (prctl(PR_SET_TIMERSLACK, nanoseconds, 0, 0, 0) == 0) {
    Result r;
    r.ok = true;
    std::snprintf(r.message, sizeof r.message, "timer slack %lu ns", nanoseconds);
    return r;
  }
  return failure("PR_SET_TIMERSLACK", errno, "");
}

Result prefault_stack(std::size_t bytes) noexcept {
  constexpr std::size_t kLimit = 8 * 1024 * 1024;
  if (bytes > kLimit / 2) {
    Result r;
    std::snprintf(r.message, sizeof r.message, "stack prefault of %zu bytes refused (limit %zu)",
                  bytes, kLimit / 2);
    return r;
  }
  // The pages are written through a volatile pointer so that the compiler keeps the writes.
  auto* volatile stack = static_cast<unsigned char*>(__builtin_alloca(bytes));
  const long page = sysconf(_SC_PAGESIZE);
  for (std::size_t i = 0; i < bytes; i += static_cast<std::size_t>(page)) stack[i] = 0;
  return success("stack prefaulted");
}

bool has_realtime_kernel() noexcept {
  if (FILE* f = std::fopen("/sys/kernel/realtime", "r")) {
    int flag = 0;
    const bool rt = std::fscanf(f, "%d", &flag) == 1 && flag == 1;
    std::fclose(f);
    if (rt) return true;
  }
  utsname u{};
  return uname(&u) == 0 && std::strstr(u.version, "PREEMPT_RT") != nullptr;
}

}  // namespace ace::rt
