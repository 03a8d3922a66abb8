#pragma once
// Hands the newest stream sample to every client stream. Off the control loop: the server's
// pump thread publishes what it read from the HandStreamChannel, and each client's handler
// waits here for a sample newer than the one it sent last.

#include <condition_variable>
#include <cstdint>
#include <mutex>

#include "firmware_like/clock.hpp"
#include "pipeline/grpc/hand_sample.hpp"

namespace ace::grpc_stream {

class SampleHub {
 public:
  void publish(const HandStreamMsg& msg);
  // Copies the newest sample whose number is above `after` into `out` and returns its number;
  // returns 0 when none arrived within `timeout` or when closed.
  std::uint64_t wait_newer(std::uint64_t after, HandStreamMsg& out, Nanos timeout);
  // Wakes every waiter for good (server shutdown).
  void close();
  std::uint64_t published() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  HandStreamMsg latest_{};
  std::uint64_t number_ = 0;  // 1 for the first sample published
  bool closed_ = false;
};

}  // namespace ace::grpc_stream
