#include "pipeline/grpc/sample_hub.hpp"

#include <chrono>

namespace ace::grpc_stream {

void SampleHub::publish(const HandStreamMsg& msg) {
  {
    std::lock_guard lock(mutex_);
    latest_ = msg;
    ++number_;
  }
  changed_.notify_all();
}

std::uint64_t SampleHub::wait_newer(std::uint64_t after, HandStreamMsg& out, Nanos timeout) {
  std::unique_lock lock(mutex_);
  const bool ready = changed_.wait_for(lock, std::chrono::nanoseconds(timeout),
                                       [&] { return closed_ || number_ > after; });
  if (!ready || closed_) return 0;
  out = latest_;
  return number_;
}

void SampleHub::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  changed_.notify_all();
}

std::uint64_t SampleHub::published() const {
  std::lock_guard lock(mutex_);
  return number_;
}

}  // namespace ace::grpc_stream
