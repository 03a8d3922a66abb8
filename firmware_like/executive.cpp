#include "firmware_like/executive.hpp"

#include <cstdio>
#include <string>

namespace ace {

Executive::~Executive() {
  stop();
}

Status Executive::add(Loop& loop) {
  if (running_) return Status::error("cannot add a loop while the executive runs");
  if (count_ == kMaxLoops) {
    return Status::error("more than " + std::to_string(kMaxLoops) + " loops");
  }
  loops_[count_++] = &loop;
  return Status::ok();
}

Status Executive::start() {
  if (running_) return Status::error("executive already running");
  for (std::size_t i = 0; i < count_; ++i) {
    if (Status s = loops_[i]->configure(); !s) {
      for (std::size_t j = 0; j < i; ++j) loops_[j]->shutdown();
      return s;
    }
  }
  for (std::size_t i = 0; i < count_; ++i) {
    if (Status s = loops_[i]->activate(); !s) {
      for (std::size_t j = 0; j < count_; ++j) loops_[j]->shutdown();
      return s;
    }
  }
  if (options_.lock_memory) {
    memory_lock_ = rt::lock_memory();
  } else {
    std::snprintf(memory_lock_.message, sizeof memory_lock_.message, "not locked (not requested)");
  }
  stop_.store(false);
  for (std::size_t i = 0; i < count_; ++i) {
    threads_[i] = std::thread([this, i] {
      Loop& loop = *loops_[i];
      RtReport& report = reports_[i];
      // The class's policy and CPUs first; an explicit priority or CPU of the loop overrides.
      if (loop.config().fifo_priority > 0) {
        report.priority = rt::set_fifo_priority(loop.config().fifo_priority);
      } else {
        report.priority = rt::apply_thread_class(loop.config().thread_class, loop.config().name);
      }
      if (loop.config().cpu >= 0) {
        report.affinity = rt::set_cpu_affinity(loop.config().cpu);
      } else {
        std::snprintf(report.affinity.message, sizeof report.affinity.message,
                      "CPUs of the %s class", rt::to_string(loop.config().thread_class));
      }
      report.stack = rt::prefault_stack(options_.prefault_stack_bytes);
      report.timer_slack = rt::set_timer_slack(1);
      loop.run(stop_);
    });
  }
  running_ = true;
  return Status::ok();
}

void Executive::stop() noexcept {
  if (!running_) return;
  stop_.store(true);
  for (std::size_t i = 0; i < count_; ++i) {
    if (threads_[i].joinable()) threads_[i].join();
  }
  for (std::size_t i = 0; i < count_; ++i) loops_[i]->shutdown();
  running_ = false;
}

}  // namespace ace
