#pragma once
// A fixed-rate loop: runs its stages in a fixed order once per period on absolute deadlines.
//
// A cycle that ends after the next deadline is counted as an overrun; the deadlines it ran
// past are counted as missed and skipped, so the schedule moves ahead by whole periods and
// never bursts to catch up. Timing statistics live in constant memory.
//
// A loop fed by a device with its own clock (a camera) may poll: it wakes `polls` times per
// period on a grid of period / polls and its stages return at once when nothing new came. A
// frame that arrives just after a wake-up then waits a fraction of a period instead of being
// superseded by the next one. Overruns and missed deadlines are still counted in periods: a
// cycle is late only when it ends more than a whole period after it began on the grid; the
// poll wake-ups it ran past are skipped silently.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

#include "firmware_like/clock.hpp"
#include "firmware_like/fault.hpp"
#include "firmware_like/latest_value.hpp"
#include "firmware_like/stage.hpp"
#include "firmware_like/status.hpp"
#include "firmware_like/thread_plan.hpp"
#include "firmware_like/timing_stats.hpp"

namespace ace {

struct LoopConfig {
  const char* name = "loop";
  Nanos period = kNanosPerMilli;
  int fifo_priority = 0;                       // 0: the thread class's policy
  int cpu = -1;                                // -1: the class's CPUs
  Nanos publish_every = 100 * kNanosPerMilli;  // live summary interval
  // Wake this long before each deadline and busy-wait the rest. A sleeping core takes tens to
  // hundreds of microseconds to wake (idle states, virtual machines); spinning the last stretch
  // hides that at the price of spin/period of one core. 0: sleep all the way.
  Nanos spin = 0;
  // The thread's class in the priority plan (firmware_like/thread_plan.hpp), applied when no
  // explicit priority or CPU above is given.
  rt::ThreadClass thread_class = rt::ThreadClass::kControl;
  // Wake-ups per period (1..kMaxPolls); see the top of this file.
  int polls = 1;
};

// A small snapshot published while the loop runs, for status lines in other threads.
struct LoopSnapshot {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;
  std::uint64_t missed = 0;
  Nanos last_cycle = 0;
  Nanos max_cycle = 0;
  Nanos period_error_p99 = 0;
  Nanos stamp = 0;
};

struct LoopCounters {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;     // cycles that ended past the next deadline
  std::uint64_t missed = 0;       // deadlines skipped because of overruns
  std::uint64_t allocations = 0;  // heap allocations made by the loop thread while running
};

class Loop {
 public:
  static constexpr std::size_t kMaxStages = 16;
  static constexpr int kMaxPolls = 16;

  Loop(const LoopConfig& config, Clock& clock, FaultWord* faults = nullptr);
  Loop(const Loop&) = delete;
  Loop& operator=(const Loop&) = delete;

  // Before configure(): stages run in the order added.
  Status add(Stage& stage);

  // Lifecycle of all stages together. configure() stops at the first failure and shuts the
  // already-configured stages down again; activate() likewise deactivates the activated ones.
  Status configure();
  Status activate();
  void deactivate() noexcept;
  void shutdown() noexcept;

  // Runs cycles until `stop` is set or `max_cycles` (0 = unlimited) have run. The hot path:
  // nothing here allocates, locks or blocks except the deadline sleep.
  void run(const std::atomic<bool>& stop, std::uint64_t max_cycles = 0) noexcept;
  // Runs exactly n cycles.
  void run_cycles(std::uint64_t n) noexcept;

  const LoopConfig& config() const noexcept { return config_; }
  const LoopCounters& counters() const noexcept { return counters_; }
  // Wake-up lateness: start of a cycle minus its deadline.
  const TimingStats& wake_latency() const noexcept { return wake_latency_; }
  // The wake-up grid: period / polls.
  Nanos tick() const noexcept { return config_.period / config_.polls; }
  // |interval between consecutive cycle starts - tick|, over cycles whose previous cycle ended
  // before the next wake-up.
  const TimingStats& period_error() const noexcept { return period_error_; }
  // Duration of a whole cycle (all stages).
  const TimingStats& cycle_time() const noexcept { return cycle_time_; }
  std::size_t stage_count() const noexcept { return count_; }
  Stage& stage(std::size_t i) noexcept { return *stages_[i]; }
  const Stage& stage(std::size_t i) const noexcept { return *stages_[i]; }
  StageState stage_state(std::size_t i) const noexcept { return states_[i]; }
  const TimingStats& stage_time(std::size_t i) const noexcept { return stage_time_[i]; }
  // Written by the loop thread; read with read_new() from exactly one other thread.
  LatestValue<LoopSnapshot>& snapshots() noexcept { return snapshots_; }

 private:
  void run_one_cycle(Nanos deadline) noexcept;
  void publish_snapshot(Nanos now) noexcept;

  LoopConfig config_;
  Clock& clock_;
  FaultWord* faults_;
  std::array<Stage*, kMaxStages> stages_{};
  std::array<StageState, kMaxStages> states_{};
  std::array<TimingStats, kMaxStages> stage_time_{};
  std::size_t count_ = 0;

  LoopCounters counters_;
  TimingStats wake_latency_;
  TimingStats period_error_;
  TimingStats cycle_time_;
  Nanos next_deadline_ = 0;
  Nanos last_cycle_ = 0;
  Nanos previous_start_ = 0;
  bool previous_start_valid_ = false;
  Nanos next_publish_ = 0;
  LatestValue<LoopSnapshot> snapshots_;
};

}  // namespace ace
