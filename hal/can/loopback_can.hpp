#pragma once
// An in-process CAN bus between two endpoints, for host tests of codecs and mock devices:
// a frame sent on one end arrives at the other, through acceptance filters, with the same
// non-blocking semantics and a bounded queue like a controller's. Each direction is a
// lock-free ring, so the two ends may live on two threads (one thread per end).

#include <array>

#include "firmware_like/spsc_ring.hpp"
#include "hal/can/can_transport.hpp"

namespace ace::can {

class LoopbackBus;

class LoopbackEndpoint final : public Transport {
 public:
  Status set_filters(std::span<const Filter> filters) override;
  SendResult send(const Frame& frame) noexcept override;
  ReceiveResult receive(Frame& out) noexcept override;
  BusState bus_state() const noexcept override { return state_; }
  const BusCounters& counters() const noexcept override { return counters_; }
  // Test hook: what this end's controller would report.
  void set_bus_state(BusState s) noexcept { state_ = s; }

 private:
  friend class LoopbackBus;
  using Queue = SpscRing<Frame, 256>;
  Queue* inbound_ = nullptr;
  Queue* outbound_ = nullptr;
  std::array<Filter, kMaxFilters> filters_{};
  std::size_t filter_count_ = 0;
  BusState state_ = BusState::Active;
  BusCounters counters_;
};

class LoopbackBus {
 public:
  LoopbackBus();
  LoopbackBus(const LoopbackBus&) = delete;
  LoopbackBus& operator=(const LoopbackBus&) = delete;
  LoopbackEndpoint& a() noexcept { return a_; }
  LoopbackEndpoint& b() noexcept { return b_; }

 private:
  LoopbackEndpoint::Queue a_to_b_;
  LoopbackEndpoint::Queue b_to_a_;
  LoopbackEndpoint a_;
  LoopbackEndpoint b_;
};

}  // namespace ace::can
