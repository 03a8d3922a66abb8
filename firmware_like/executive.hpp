#pragma once
// The executive runs one or more fixed-rate loops, each on its own thread, with the real-time
// settings each loop asks for. Everything is allocated and configured before start(); the
// threads only run their loops.

#include <array>
#include <atomic>
#include <cstddef>
#include <thread>

#include "firmware_like/loop.hpp"
#include "firmware_like/rt_setup.hpp"
#include "firmware_like/status.hpp"

namespace ace {

struct ExecutiveOptions {
  bool lock_memory = false;
  std::size_t prefault_stack_bytes = 256 * 1024;
};

class Executive {
 public:
  static constexpr std::size_t kMaxLoops = 4;
  // What each loop thread could and could not set up (priority, affinity, stack).
  struct RtReport {
    rt::Result priority;
    rt::Result affinity;
    rt::Result stack;
    rt::Result timer_slack;
  };

  explicit Executive(const ExecutiveOptions& options = {}) : options_(options) {}
  ~Executive();
  Executive(const Executive&) = delete;
  Executive& operator=(const Executive&) = delete;

  Status add(Loop& loop);
  // Configures and activates every loop's stages, then starts one thread per loop.
  Status start();
  // Asks every loop to stop after its current cycle, joins the threads, then deactivates and
  // shuts down the stages. Safe to call more than once, and from a signal-driven main loop.
  void stop() noexcept;
  bool running() const noexcept { return running_; }

  std::size_t loop_count() const noexcept { return count_; }
  Loop& loop(std::size_t i) noexcept { return *loops_[i]; }
  const RtReport& rt_report(std::size_t i) const noexcept { return reports_[i]; }
  const rt::Result& memory_lock() const noexcept { return memory_lock_; }

 private:
  ExecutiveOptions options_;
  std::array<Loop*, kMaxLoops> loops_{};
  std::array<std::thread, kMaxLoops> threads_{};
  std::array<RtReport, kMaxLoops> reports_{};
  rt::Result memory_lock_;
  std::size_t count_ = 0;
  std::atomic<bool> stop_{false};
  bool running_ = false;
};

}  // namespace ace
