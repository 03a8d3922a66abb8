#include "hal/can/loopback_can.hpp"

#include <string>

namespace ace::can {

LoopbackBus::LoopbackBus() {
  a_.outbound_ = &a_to_b_;
  a_.inbound_ = &b_to_a_;
  b_.outbound_ = &b_to_a_;
  b_.inbound_ = &a_to_b_;
}

Status LoopbackEndpoint::set_filters(std::span<const Filter> filters) {
  if (filters.size() > kMaxFilters) {
    return Status::error("at most " + std::to_string(kMaxFilters) + " CAN filters");
  }
  for (std::size_t i = 0; i < filters.size(); ++i) filters_[i] = filters[i];
  filter_count_ = filters.size();
  return Status::ok();
}

SendResult LoopbackEndpoint::send(const Frame& frame) noexcept {
  if (!is_valid(frame)) return SendResult::InvalidFrame;
  if (state_ == BusState::BusOff) return SendResult::BusOff;
  if (!outbound_->try_push(frame)) {
    ++counters_.tx_full;
    return SendResult::TxBufferFull;
  }
  ++counters_.sent;
  return SendResult::Sent;
}

ReceiveResult LoopbackEndpoint::receive(Frame& out) noexcept {
  Frame f;
  while (inbound_->try_pop(f)) {
    bool accepted = filter_count_ == 0;
    for (std::size_t i = 0; i < filter_count_ && !accepted; ++i) accepted = passes(filters_[i], f);
    if (!accepted) continue;
    out = f;
    ++counters_.received;
    return ReceiveResult::Frame;
  }
  return ReceiveResult::None;
}

}  // namespace ace::can
