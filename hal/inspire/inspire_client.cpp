#include "hal/inspire/inspire_client.hpp"

#include <algorithm>
#include <cstring>

namespace ace::inspire {

namespace {
// ANGLE_ACT through the end of FORCE_ACT in one read: 1546 .. 1593.
constexpr std::uint16_t kReadFrom = reg::kAngleAct;
constexpr std::uint8_t kReadBytes = reg::kForceAct + 2 * kActuators - reg::kAngleAct;
static_assert(kReadBytes == 48);
// ERROR: six u8 (three Modbus registers).
constexpr std::uint8_t kErrorBytes = kActuators;
}  // namespace

Status InspireClient::configure(serial::SerialPort& port, const ClientConfig& config) {
  if (!port.is_open()) return Status::error("Inspire hand: the serial port is not open");
  if (config.id == 0 || config.id == 255) {
    return Status::error("Inspire hand: id must be 1..254 (got " + std::to_string(config.id) + ")");
  }
  if (config.reply_timeout <= 0 || config.stale_after <= 0) {
    return Status::error("Inspire hand: reply_timeout and stale_after must be positive");
  }
  port_ = &port;
  config_ = config;
  targets_.fill(kValueMax);
  meas_ = {};
  counters_ = {};
  pending_ = Pending::None;
  last_ = Pending::Read;
  reads_since_errors_ = 0;
  clear_requested_ = false;
  parser_.reset();
  rx_have_ = 0;
  port.discard_input();
  return Status::ok();
}

void InspireClient::set_targets(const std::array<std::uint16_t, kActuators>& angles) noexcept {
  for (std::size_t i = 0; i < targets_.size(); ++i) targets_[i] = std::min(angles[i], kValueMax);
}

bool InspireClient::stale(Nanos now) const noexcept {
  return meas_.updates == 0 || now - meas_.stamp > config_.stale_after;
}

void InspireClient::start(Nanos now) noexcept {
  Pending next = Pending::Write;
  if (last_ == Pending::Write) {
    next = Pending::Read;
  } else if (last_ == Pending::Read && reads_since_errors_ >= kErrorReadEvery) {
    next = Pending::ReadErrors;
  }
  if (clear_requested_) next = Pending::ClearErrors;
  const std::uint16_t from = next == Pending::ReadErrors ? reg::kError : kReadFrom;
  const std::uint8_t bytes = next == Pending::ReadErrors ? kErrorBytes : kReadBytes;
  std::uint8_t
      frame[modbus::kMaxFrame > proto_a::kMaxFrame ? modbus::kMaxFrame : proto_a::kMaxFrame];
  std::size_t n = 0;
  if (next == Pending::ClearErrors) {
    const std::uint8_t one[1] = {1};
    n = config_.framing == Framing::ProtocolA
            ? proto_a::encode_write(config_.id, reg::kClearError, one, frame)
            : modbus::encode_write_single(config_.id, reg::kClearError, 1, frame);
  } else if (config_.framing == Framing::ProtocolA) {
    n = next == Pending::Write
            ? proto_a::encode_write_u16(config_.id, reg::kAngleSet, targets_, frame)
            : proto_a::encode_read(config_.id, from, bytes, frame);
  } else {
    n = next == Pending::Write
            ? modbus::encode_write_multiple(config_.id, reg::kAngleSet, targets_, frame)
            : modbus::encode_read(config_.id, from, bytes / 2, frame);
  }
  const serial::IoResult w =
      port_->write_all(std::span<const std::uint8_t>(frame, n), now + config_.reply_timeout);
  if (!w.ok()) {
    if (w.error == serial::IoError::kPortLost) ++counters_.port_lost;
    return;
  }
  if (next == Pending::ClearErrors) {
    clear_requested_ = false;
    reads_since_errors_ = kErrorReadEvery;  // read ERROR again soon
    next = Pending::Write;                  // a write's reply is what comes back
    last_ = Pending::Write;
  } else {
    last_ = next;
  }
  pending_ = next;
  sent_at_ = now;
  parser_.reset();
  rx_have_ = 0;
  ++counters_.transactions;
}

void InspireClient::finish_read(Pending which, const std::uint8_t* data, std::size_t len,
                                Nanos now) noexcept {
  if (which == Pending::ReadErrors) {
    if (len != kErrorBytes) {
      ++counters_.bad_replies;
      return;
    }
    std::memcpy(meas_.error.data(), data, kErrorBytes);
    ++meas_.error_reads;
    reads_since_errors_ = 0;
    return;
  }
  if (len != kReadBytes) {
    ++counters_.bad_replies;
    return;
  }
  for (int i = 0; i < kActuators; ++i) {
    const auto k = static_cast<std::size_t>(i);
    meas_.angle[k] = static_cast<std::uint16_t>(data[2 * k] | (data[2 * k + 1] << 8));
    const std::size_t f = (reg::kForceAct - kReadFrom) + 2 * k;
    meas_.force[k] = static_cast<std::uint16_t>(data[f] | (data[f + 1] << 8));
  }
  meas_.stamp = now;
  ++meas_.updates;
  ++reads_since_errors_;
}

bool InspireClient::poll_reply(Nanos now) noexcept {
  std::uint8_t chunk[128];
  const serial::IoResult r = port_->read_some(chunk, now);  // deadline now: never waits
  if (r.error == serial::IoError::kPortLost) {
    ++counters_.port_lost;
    pending_ = Pending::None;
    return false;
  }
  if (config_.framing == Framing::ProtocolA) {
    std::span<const std::uint8_t> in(chunk, r.bytes);
    while (!in.empty()) {
      std::size_t used = 0;
      proto_a::Frame f;
      const auto res = parser_.feed(in, used, f);
      in = in.subspan(used);
      if (res == proto_a::Parser::Result::NeedMore) break;
      if (res != proto_a::Parser::Result::Frame || f.id != config_.id) {
        ++counters_.bad_replies;
        continue;
      }
      const bool want_read = pending_ == Pending::Read || pending_ == Pending::ReadErrors;
      if (f.cmd != (want_read ? proto_a::kRead : proto_a::kWrite)) {
        ++counters_.bad_replies;
        continue;
      }
      if (want_read) finish_read(pending_, f.data, f.data_len, now);
      pending_ = Pending::None;
      return true;
    }
    return false;
  }
  const std::size_t n = std::min(r.bytes, rx_.size() - rx_have_);
  std::memcpy(&rx_[rx_have_], chunk, n);
  rx_have_ += n;
  modbus::Pdu p;
  const auto res = modbus::decode_response(std::span<const std::uint8_t>(rx_.data(), rx_have_), p);
  if (res == modbus::Decode::NeedMore) return false;
  const Pending which = pending_;
  pending_ = Pending::None;
  if (res != modbus::Decode::Ok || p.slave != config_.id || (p.function & 0x80) != 0) {
    ++counters_.bad_replies;
    return true;
  }
  if (p.function == modbus::kReadHolding) {
    std::uint8_t bytes[2 * modbus::kMaxRegisters];
    for (std::size_t i = 0; i < p.count; ++i) {
      bytes[2 * i] = static_cast<std::uint8_t>(p.values[i] & 0xFF);
      bytes[2 * i + 1] = static_cast<std::uint8_t>(p.values[i] >> 8);
    }
    finish_read(which, bytes, 2u * p.count, now);
  }
  return true;
}

void InspireClient::step(Nanos now) noexcept {
  if (port_ == nullptr) return;
  if (!port_->is_open() && !port_->reopen()) return;
  if (pending_ != Pending::None) {
    if (!poll_reply(now)) {
      if (pending_ == Pending::None) return;  // the port went away
      if (now - sent_at_ <= config_.reply_timeout) return;
      ++counters_.timeouts;
      pending_ = Pending::None;
      port_->discard_input();  // a late reply must not be taken for the next one's
    }
  }
  start(now);
}

}  // namespace ace::inspire
