#include "firmware_like/loop.hpp"

#include <cstdlib>
#include <string>

#include "firmware_like/alloc_guard.hpp"

namespace ace {

const char* to_string(StageState s) noexcept {
  switch (s) {
    case StageState::Unconfigured:
      return "unconfigured";
    case StageState::Inactive:
      return "inactive";
    case StageState::Active:
      return "active";
    case StageState::Finalized:
      return "finalized";
  }
  return "?";
}

Loop::Loop(const LoopConfig& config, Clock& clock, FaultWord* faults)
    : config_(config), clock_(clock), faults_(faults) {}

Status Loop::add(Stage& stage) {
  const std::string where = std::string("loop '") + config_.name + "'";
  if (count_ == kMaxStages) {
    return Status::error(where + ": more than " + std::to_string(kMaxStages) + " stages");
  }
  for (std::size_t i = 0; i < count_; ++i) {
    if (states_[i] != StageState::Unconfigured) {
      return Status::error(where + ": stages must be added before configure()");
    }
  }
  stages_[count_] = &stage;
  states_[count_] = StageState::Unconfigured;
  ++count_;
  return Status::ok();
}

Status Loop::configure() {
  if (config_.period <= 0) {
    return Status::error(std::string("loop '") + config_.name + "': period must be positive");
  }
  if (config_.polls < 1 || config_.polls > kMaxPolls || config_.period / config_.polls <= 0) {
    return Status::error(std::string("loop '") + config_.name + "': polls must be 1.." +
                         std::to_string(kMaxPolls) + " and leave a positive interval, not " +
                         std::to_string(config_.polls));
  }
  for (std::size_t i = 0; i < count_; ++i) {
    if (states_[i] != StageState::Unconfigured) continue;
    Status s = stages_[i]->configure();
    if (!s) {
      for (std::size_t j = i; j-- > 0;) {
        stages_[j]->shutdown();
        states_[j] = StageState::Finalized;
      }
      return std::move(s).context(std::string("stage '") + stages_[i]->name() + "' (loop '" +
                                  config_.name + "') configure");
    }
    states_[i] = StageState::Inactive;
  }
  return Status::ok();
}

Status Loop::activate() {
  for (std::size_t i = 0; i < count_; ++i) {
    if (states_[i] != StageState::Inactive) {
      return Status::error(std::string("stage '") + stages_[i]->name() + "' cannot activate from " +
                           to_string(states_[i]));
    }
  }
  for (std::size_t i = 0; i < count_; ++i) {
    Status s = stages_[i]->activate();
    if (!s) {
      for (std::size_t j = i; j-- > 0;) {
        stages_[j]->deactivate();
        states_[j] = StageState::Inactive;
      }
      return std::move(s).context(std::string("stage '") + stages_[i]->name() + "' activate");
    }
    states_[i] = StageState::Active;
  }
  previous_start_valid_ = false;
  return Status::ok();
}

void Loop::deactivate() noexcept {
  // Reverse order: consumers (e.g. the robot output) leave the active state first.
  for (std::size_t i = count_; i-- > 0;) {
    if (states_[i] != StageState::Active) continue;
    stages_[i]->deactivate();
    states_[i] = StageState::Inactive;
  }
}

void Loop::shutdown() noexcept {
  deactivate();
  for (std::size_t i = count_; i-- > 0;) {
    if (states_[i] == StageState::Inactive) stages_[i]->shutdown();
    states_[i] = StageState::Finalized;
  }
}

void Loop::run_one_cycle(Nanos deadline) noexcept {
  if (config_.spin > 0) {
    clock_.sleep_until(deadline - config_.spin);
    clock_.spin_until(deadline);
  } else {
    clock_.sleep_until(deadline);
  }
  const Nanos start = clock_.now();
  wake_latency_.record(start - deadline);
  const Nanos tick = this->tick();
  if (previous_start_valid_) {
    period_error_.record(std::llabs(start - previous_start_ - tick));
  }
  const CycleInfo info{counters_.cycles, deadline, start, config_.period};
  Nanos t0 = start;
  for (std::size_t i = 0; i < count_; ++i) {
    stages_[i]->step(info);
    const Nanos t1 = clock_.now();
    stage_time_[i].record(t1 - t0);
    t0 = t1;
  }
  const Nanos end = t0;
  cycle_time_.record(end - start);
  last_cycle_ = end - start;
  ++counters_.cycles;

  Nanos next = deadline + tick;
  if (end > next) {
    // Resume on the first wake-up still in the future, never bursting to catch up.
    next = deadline + tick * (1 + (end - deadline) / tick);
    previous_start_valid_ = false;
  } else {
    previous_start_valid_ = true;
  }
  if (end > deadline + config_.period) {
    // Late by whole periods: every period deadline run past is missed.
    ++counters_.overruns;
    counters_.missed += static_cast<std::uint64_t>((end - deadline) / config_.period);
    if (faults_ != nullptr) faults_->raise(Fault::LoopOverrun);
  }
  previous_start_ = start;
  next_deadline_ = next;
  if (end >= next_publish_) publish_snapshot(end);
}

void Loop::publish_snapshot(Nanos now) noexcept {
  LoopSnapshot s;
  s.cycles = counters_.cycles;
  s.overruns = counters_.overruns;
  s.missed = counters_.missed;
  s.last_cycle = last_cycle_;
  s.max_cycle = cycle_time_.max();
  s.period_error_p99 = period_error_.percentile(0.99);
  s.stamp = now;
  snapshots_.write(s);
  next_publish_ = now + config_.publish_every;
}

void Loop::run(const std::atomic<bool>& stop, std::uint64_t max_cycles) noexcept {
  const std::uint64_t allocations_before = alloc::thread_allocations();
  const std::uint64_t first_cycle = counters_.cycles;
  // The first deadline is one period from now, so that set-up work cannot make cycle 0 late.
  Nanos deadline = clock_.now() + config_.period;
  while (!stop.load(std::memory_order_relaxed)) {
    if (max_cycles != 0 && counters_.cycles - first_cycle >= max_cycles) break;
    run_one_cycle(deadline);
    deadline = next_deadline_;
  }
  counters_.allocations += alloc::thread_allocations() - allocations_before;
}

void Loop::run_cycles(std::uint64_t n) noexcept {
  const std::atomic<bool> never{false};
  if (n > 0) run(never, n);
}

}  // namespace ace
