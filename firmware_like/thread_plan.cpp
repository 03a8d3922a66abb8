#include "firmware_like/thread_plan.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <system_error>

namespace ace::rt {
namespace {

// Threads read the plan once, when they start; another pipeline of the same process may set it
// meanwhile (tests run emulators in process), so it is read and written under a lock. No loop
// cycle touches it.
std::mutex g_plan_lock;
ThreadPlan g_plan = default_thread_plan(static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN)));

std::uint64_t range_mask(int first, int last) {
  std::uint64_t m = 0;
  for (int i = first; i <= last && i < 64; ++i) m |= std::uint64_t{1} << i;
  return m;
}

int append_cpus(char* out, std::size_t size, std::uint64_t mask) noexcept {
  if (mask == 0) return std::snprintf(out, size, "any CPU");
  int n = std::snprintf(out, size, "CPU ");
  bool first = true;
  for (int i = 0; i < 64 && n >= 0 && static_cast<std::size_t>(n) < size; ++i) {
    if ((mask >> i & 1) == 0) continue;
    int j = i;
    while (j + 1 < 64 && (mask >> (j + 1) & 1)) ++j;
    n += std::snprintf(out + n, size - static_cast<std::size_t>(n), first ? "%d" : ",%d", i);
    if (j > i) n += std::snprintf(out + n, size - static_cast<std::size_t>(n), "-%d", j);
    first = false;
    i = j;
  }
  return n;
}

int policy_text(char* out, std::size_t size, const ClassPolicy& p) noexcept {
  switch (p.policy) {
    case Policy::kFifo:
      return std::snprintf(out, size, "SCHED_FIFO %d", p.fifo_priority);
    case Policy::kBest:
      return std::snprintf(out, size, "best (SCHED_FIFO %d where permitted)", p.fifo_priority);
    case Policy::kIdle:
      return std::snprintf(out, size, "SCHED_IDLE");
    case Policy::kBatch:
      return std::snprintf(out, size, "SCHED_BATCH nice %d", p.nice);
    case Policy::kNormal:
      break;
  }
  return std::snprintf(out, size, "nice %d", p.nice);
}

// SCHED_OTHER/BATCH/IDLE with a niceness for the calling thread only (Linux keeps niceness per
// thread; setpriority on the thread id changes no other thread). A class only ever steps down:
// a thread already nicer than its class (a run started under `nice`) stays where it is.
int set_normal(int policy, int nice) noexcept {
  sched_param param{};
  if (const int err = pthread_setschedparam(pthread_self(), policy, &param); err != 0) return err;
  const auto tid = static_cast<id_t>(syscall(SYS_gettid));
  errno = 0;
  const int now = getpriority(PRIO_PROCESS, tid);
  if (errno == 0 && now >= nice) return 0;
  if (setpriority(PRIO_PROCESS, tid, nice) != 0) return errno;
  return 0;
}

// The kernel's struct sched_attr (include/uapi/linux/sched/types.h), declared here because
// glibc wraps neither sched_setattr nor sched_getattr.
struct SchedAttr {
  std::uint32_t size;
  std::uint32_t sched_policy;
  std::uint64_t sched_flags;
  std::int32_t sched_nice;
  std::uint32_t sched_priority;
  std::uint64_t sched_runtime;
  std::uint64_t sched_deadline;
  std::uint64_t sched_period;
};

// Asks the fair scheduler for a slice of `us` for the calling thread, keeping its policy and
// niceness. Writes what took effect: "slice 100 us" or why not.
int request_slice(std::uint32_t us, char* out, std::size_t size) noexcept {
  SchedAttr attr{};
  if (syscall(SYS_sched_getattr, 0, &attr, sizeof attr, 0) != 0) {
    return std::snprintf(out, size, ", slice: %s", std::strerror(errno));
  }
  if (attr.sched_policy != SCHED_OTHER && attr.sched_policy != SCHED_BATCH) return 0;
  attr.size = sizeof attr;
  attr.sched_flags = 0;
  attr.sched_runtime = std::uint64_t{us} * 1000;
  if (syscall(SYS_sched_setattr, 0, &attr, 0) != 0) {
    return std::snprintf(out, size, ", slice %u us not taken: %s", us, std::strerror(errno));
  }
  SchedAttr now{};
  if (syscall(SYS_sched_getattr, 0, &now, sizeof now, 0) == 0 &&
      now.sched_runtime == attr.sched_runtime) {
    return std::snprintf(out, size, ", slice %u us", us);
  }
  // Kernels before 6.12 accept the field for fair threads and ignore it.
  return std::snprintf(out, size, ", slice %u us not supported by this kernel", us);
}

}  // namespace

const char* to_string(ThreadClass c) noexcept {
  switch (c) {
    case ThreadClass::kControl:
      return "control";
    case ThreadClass::kDevice:
      return "device";
    case ThreadClass::kVision:
      return "vision";
    case ThreadClass::kRecorder:
      return "recorder";
    case ThreadClass::kService:
      return "service";
    case ThreadClass::kRender:
      return "render";
  }
  return "?";
}

ThreadPlan default_thread_plan(int cpus, int control_fifo, int quiet_cpu) {
  ThreadPlan plan;
  auto& control = plan[ThreadClass::kControl];
  if (control_fifo > 0) {
    control.policy = Policy::kFifo;
    control.fifo_priority = control_fifo;
  } else if (control_fifo == 0) {
    control.policy = Policy::kBest;
    control.fifo_priority = kBestFifoPriority;
  }
  control.slice_us = kShortSliceUs;
  plan[ThreadClass::kDevice].slice_us = kShortSliceUs;
  plan[ThreadClass::kVision].nice = 5;
  plan[ThreadClass::kRecorder] = {Policy::kBatch, 10, 0, 0};
  plan[ThreadClass::kService].nice = 5;
  // Not SCHED_IDLE: that loses to any busy process at all, even a nice-19 build, and frames
  // would stop altogether; nice 15 keeps the renderer below everything else of the run.
  plan[ThreadClass::kRender] = {Policy::kBatch, 15, 0, 0};
  if (cpus >= 4) {
    const int last = cpus - 1;
    const int vision_count = cpus >= 8 ? 4 : 2;
    control.cpu_mask = range_mask(last, last);
    plan[ThreadClass::kVision].cpu_mask = range_mask(last - vision_count, last - 1);
    const std::uint64_t rest = range_mask(0, last - vision_count - 1);
    plan[ThreadClass::kRecorder].cpu_mask = rest;
    plan[ThreadClass::kService].cpu_mask = rest;
    plan[ThreadClass::kRender].cpu_mask = rest;
  }
  // Never real-time: a FIFO emulator starves the normal-priority peers it serves (a vendor SDK's
  // report threads, a test's client) whenever it is busy. Nice 0 on the control loop's CPUs.
  plan[ThreadClass::kDevice].cpu_mask = control.cpu_mask;
  // Below 4 cores the emulators stay free: pinned beside the control loop they would wait out
  // whatever busy thread shares that one CPU with it.
  if (cpus < 4 && quiet_cpu >= 0 && quiet_cpu < cpus && quiet_cpu < 64) {
    control.cpu_mask = range_mask(quiet_cpu, quiet_cpu);
  }
  return plan;
}

ThreadPlan flat_thread_plan() {
  return ThreadPlan{};  // ClassPolicy's defaults: kNormal, nice 0, any CPU
}

bool parse_cpu_list(const std::string& text, int cpus, std::uint64_t& mask, std::string& error) {
  mask = 0;
  if (text.empty() || text == "any") return true;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = text.find(',', at);
    const std::string part =
        text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    // "N" or "N-M", digits only.
    int first = -1, last = -1;
    const char* p = part.data();
    const char* end = part.data() + part.size();
    auto [after_first, e1] = std::from_chars(p, end, first);
    bool ok = e1 == std::errc() && after_first != p;
    if (ok && after_first == end) {
      last = first;
    } else if (ok && *after_first == '-') {
      auto [after_last, e2] = std::from_chars(after_first + 1, end, last);
      ok = e2 == std::errc() && after_last == end && after_last != after_first + 1;
    } else {
      ok = false;
    }
    if (!ok || first < 0 || last < first) {
      error = "'" + text + "' is not a CPU list (for example 3, 1-2 or 0,2-3)";
      return false;
    }
    if (last >= cpus || last >= 64) {
      error = "CPU " + std::to_string(last) + " does not exist (this machine has " +
              std::to_string(cpus) + ")";
      return false;
    }
    mask |= range_mask(first, last);
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  return true;
}

void set_thread_plan(const ThreadPlan& plan) noexcept {
  const std::lock_guard<std::mutex> hold(g_plan_lock);
  g_plan = plan;
}

ThreadPlan thread_plan() noexcept {
  const std::lock_guard<std::mutex> hold(g_plan_lock);
  return g_plan;
}

Result apply_thread_class(ThreadClass c, const char* name) noexcept {
  if (name != nullptr) {
    char shortened[16];  // the kernel keeps 15 characters and the terminator
    std::snprintf(shortened, sizeof shortened, "%s", name);
    (void)pthread_setname_np(pthread_self(), shortened);
  }
  const ClassPolicy p = thread_plan()[c];
  Result r;
  char what[96];
  policy_text(what, sizeof what, p);
  int err = 0;
  const char* fallback = "";
  switch (p.policy) {
    case Policy::kFifo: {
      sched_param param{};
      param.sched_priority = p.fifo_priority;
      err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
      if (err != 0) {
        // Without the privilege the loop still runs, only with more jitter.
        set_normal(SCHED_OTHER, 0);
        fallback = " (not permitted: raise 'rtprio' in limits.conf; running at nice 0)";
      }
      break;
    }
    case Policy::kBest: {
      sched_param param{};
      param.sched_priority = p.fifo_priority;
      if (pthread_setschedparam(pthread_self(), SCHED_FIFO, &param) == 0) {
        std::snprintf(what, sizeof what, "SCHED_FIFO %d", p.fifo_priority);
        break;
      }
      // Not permitted: the lowest niceness RLIMIT_NICE allows, down to -10.
      const auto tid = static_cast<id_t>(syscall(SYS_gettid));
      int nice = -10;
      while (nice < 0 && setpriority(PRIO_PROCESS, tid, nice) != 0) ++nice;
      if (nice == 0) (void)setpriority(PRIO_PROCESS, tid, 0);
      std::snprintf(what, sizeof what, "nice %d (SCHED_FIFO not permitted)", nice);
      break;
    }
    case Policy::kBatch:
      err = set_normal(SCHED_BATCH, p.nice);
      break;
    case Policy::kIdle:
      err = set_normal(SCHED_IDLE, 0);
      break;
    case Policy::kNormal:
      err = set_normal(SCHED_OTHER, p.nice);
      break;
  }
  int n = std::snprintf(r.message, sizeof r.message, "%s: %s%s", to_string(c), what, fallback);
  if (err != 0 && fallback[0] == '\0') {
    n += std::snprintf(r.message + n, sizeof r.message - static_cast<std::size_t>(n), " failed: %s",
                       std::strerror(err));
  } else if (p.slice_us > 0) {
    n += request_slice(p.slice_us, r.message + n, sizeof r.message - static_cast<std::size_t>(n));
  }
  if (p.cpu_mask != 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int i = 0; i < 64; ++i) {
      if (p.cpu_mask >> i & 1) CPU_SET(i, &set);
    }
    const int aerr = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    n += std::snprintf(r.message + n, sizeof r.message - static_cast<std::size_t>(n), ", ");
    n += append_cpus(r.message + n, sizeof r.message - static_cast<std::size_t>(n), p.cpu_mask);
    if (aerr != 0) {
      std::snprintf(r.message + n, sizeof r.message - static_cast<std::size_t>(n), " failed: %s",
                    std::strerror(aerr));
      err = aerr;
    }
  }
  r.ok = err == 0 && fallback[0] == '\0';
  return r;
}

std::string describe(const ThreadPlan& plan) {
  std::string out;
  for (int i = 0; i < kThreadClasses; ++i) {
    const auto c = static_cast<ThreadClass>(i);
    char line[160];
    int n = std::snprintf(line, sizeof line, "%s%s=", i ? ", " : "", to_string(c));
    n += policy_text(line + n, sizeof line - static_cast<std::size_t>(n), plan[c]);
    if (plan[c].slice_us > 0 && plan[c].policy != Policy::kFifo) {
      n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), ", slice %u us",
                         plan[c].slice_us);
    }
    n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), " (");
    n += append_cpus(line + n, sizeof line - static_cast<std::size_t>(n), plan[c].cpu_mask);
    std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), ")");
    out += line;
  }
  return out;
}

}  // namespace ace::rt
