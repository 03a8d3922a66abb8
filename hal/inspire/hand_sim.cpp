#include "hal/inspire/hand_sim.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ace::inspire {

HandSim::HandSim(const HandSimConfig& config) : config_(config) {
  set_u8(reg::kHandId, config.id);
  for (int i = 0; i < kActuators; ++i) {
    const auto a = static_cast<std::uint16_t>(2 * i);
    set_u16(reg::kAngleSet + a, kValueMax);
    set_u16(reg::kAngleAct + a, kValueMax);
    set_u16(reg::kForceSet + a, 500);
    set_u16(reg::kSpeedSet + a, 1000);
    set_u8(reg::kTemperature + static_cast<std::uint16_t>(i), 32);
    angle_[static_cast<std::size_t>(i)] = kValueMax;
  }
}

bool HandSim::in_range(std::uint32_t address, std::uint32_t bytes) const noexcept {
  return address >= reg::kFirst && address + bytes <= reg::kEnd;
}

std::uint16_t HandSim::u16(std::uint16_t a) const noexcept {
  if (!in_range(a, 2)) return 0;
  return static_cast<std::uint16_t>(mem_[a - reg::kFirst] | (mem_[a - reg::kFirst + 1] << 8));
}
void HandSim::set_u16(std::uint16_t a, std::uint16_t v) noexcept {
  if (!in_range(a, 2)) return;
  mem_[a - reg::kFirst] = static_cast<std::uint8_t>(v & 0xFF);
  mem_[a - reg::kFirst + 1] = static_cast<std::uint8_t>(v >> 8);
}
std::uint8_t HandSim::u8(std::uint16_t a) const noexcept {
  return in_range(a, 1) ? mem_[a - reg::kFirst] : 0;
}
void HandSim::set_u8(std::uint16_t a, std::uint8_t v) noexcept {
  if (in_range(a, 1)) mem_[a - reg::kFirst] = v;
}

void HandSim::queue(std::span<const std::uint8_t> bytes) noexcept {
  if (silent || bytes.empty()) return;
  const std::size_t n = std::min(bytes.size(), out_.size() - out_len_);
  std::memcpy(&out_[out_len_], bytes.data(), n);
  if (corrupt_next_reply && n > 0) {
    out_[out_len_ + n - 1] ^= 0x01;
    corrupt_next_reply = false;
  }
  out_len_ += n;
}

std::size_t HandSim::take_output(std::span<std::uint8_t> out) noexcept {
  const std::size_t n = std::min(out.size(), out_len_);
  std::memcpy(out.data(), out_.data(), n);
  std::memmove(out_.data(), out_.data() + n, out_len_ - n);
  out_len_ -= n;
  return n;
}

void HandSim::write_bytes(std::uint16_t address, std::span<const std::uint8_t> bytes) noexcept {
  for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) {
    const auto a = static_cast<std::uint16_t>(address + i);
    const auto v = static_cast<std::uint16_t>(bytes[i] | (bytes[i + 1] << 8));
    const bool target_block = a >= reg::kAngleSet && a < reg::kAngleSet + 2 * kActuators;
    if (target_block && v == kLeaveUnchanged) continue;  // "-1": keep the current target
    set_u16(a, target_block ? std::min<std::uint16_t>(v, kValueMax) : v);
  }
  if (bytes.size() % 2 == 1) {
    set_u8(static_cast<std::uint16_t>(address + bytes.size() - 1), bytes.back());
  }
  if (address <= reg::kClearError && reg::kClearError < address + bytes.size() &&
      u8(reg::kClearError) == 1) {
    for (int i = 0; i < kActuators; ++i) set_u8(reg::kError + static_cast<std::uint16_t>(i), 0);
    set_u8(reg::kClearError, 0);
  }
}

void HandSim::handle_a(const proto_a::Frame& f) noexcept {
  if (f.id != config_.id) return;
  std::uint8_t reply[proto_a::kMaxFrame];
  if (f.cmd == proto_a::kWrite) {
    if (!in_range(f.address, f.data_len)) return;  // the hand ignores such requests
    write_bytes(f.address, std::span<const std::uint8_t>(f.data, f.data_len));
    const std::uint8_t ack[1] = {0x01};
    queue(std::span<const std::uint8_t>(
        reply, proto_a::encode_reply(config_.id, f.cmd, f.address, ack, reply)));
  } else if (f.cmd == proto_a::kRead && f.data_len == 1) {
    const std::uint8_t bytes = f.data[0];
    if (bytes == 0 || bytes > proto_a::kMaxData || !in_range(f.address, bytes)) return;
    const std::span<const std::uint8_t> data(&mem_[f.address - reg::kFirst], bytes);
    queue(std::span<const std::uint8_t>(
        reply, proto_a::encode_reply(config_.id, f.cmd, f.address, data, reply)));
  }
}

void HandSim::handle_modbus(const modbus::Pdu& p) noexcept {
  if (p.slave != config_.id) return;
  std::uint8_t reply[modbus::kMaxFrame];
  std::size_t n = 0;
  if (!in_range(p.address, 2u * p.count)) {
    n = modbus::encode_exception(config_.id, p.function, 0x02, reply);  // illegal data address
  } else if (p.function == modbus::kReadHolding) {
    std::uint16_t words[modbus::kMaxRegisters];
    for (std::size_t i = 0; i < p.count; ++i) {
      words[i] = u16(static_cast<std::uint16_t>(p.address + 2 * i));
    }
    n = modbus::encode_read_response(config_.id, std::span<const std::uint16_t>(words, p.count),
                                     reply);
  } else {
    std::uint8_t bytes[2 * modbus::kMaxRegisters];
    for (std::size_t i = 0; i < p.count; ++i) {
      bytes[2 * i] = static_cast<std::uint8_t>(p.values[i] & 0xFF);
      bytes[2 * i + 1] = static_cast<std::uint8_t>(p.values[i] >> 8);
    }
    write_bytes(p.address, std::span<const std::uint8_t>(bytes, 2u * p.count));
    n = modbus::encode_write_response(config_.id, p.function, p.address,
                                      p.function == modbus::kWriteSingle ? p.values[0] : p.count,
                                      reply);
  }
  queue(std::span<const std::uint8_t>(reply, n));
}

void HandSim::receive(std::span<const std::uint8_t> bytes) noexcept {
  if (config_.framing == Framing::ProtocolA) {
    while (!bytes.empty()) {
      std::size_t used = 0;
      proto_a::Frame f;
      const auto r = parser_.feed(bytes, used, f);
      bytes = bytes.subspan(used);
      if (r == proto_a::Parser::Result::Frame) handle_a(f);
      if (r == proto_a::Parser::Result::BadChecksum || r == proto_a::Parser::Result::BadLength) {
        ++requests_dropped;
      }
    }
    return;
  }
  // RTU frames are delimited by silence on a real line; here each request is decoded as soon
  // as its length is known, and undecodable bytes are dropped one at a time to resynchronise.
  for (std::uint8_t b : bytes) {
    if (rtu_have_ == rtu_buf_.size()) rtu_have_ = 0;
    rtu_buf_[rtu_have_++] = b;
    for (;;) {
      modbus::Pdu p;
      const auto r =
          modbus::decode_request(std::span<const std::uint8_t>(rtu_buf_.data(), rtu_have_), p);
      if (r == modbus::Decode::NeedMore) break;
      std::size_t drop = 1;
      if (r == modbus::Decode::Ok) {
        handle_modbus(p);
        drop = modbus::request_length(std::span<const std::uint8_t>(rtu_buf_.data(), rtu_have_));
      } else {
        ++requests_dropped;
        if (r == modbus::Decode::BadCrc) {
          drop = modbus::request_length(std::span<const std::uint8_t>(rtu_buf_.data(), rtu_have_));
        }
      }
      drop = std::min(drop, rtu_have_);
      std::memmove(rtu_buf_.data(), rtu_buf_.data() + drop, rtu_have_ - drop);
      rtu_have_ -= drop;
      if (rtu_have_ == 0) break;
    }
  }
}

void HandSim::step(double dt) noexcept {
  for (int i = 0; i < kActuators; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    const auto a = static_cast<std::uint16_t>(2 * i);
    const double target = u16(reg::kAngleSet + a);
    const double speed = std::min<double>(u16(reg::kSpeedSet + a), kValueMax);
    const double max_step = speed / config_.full_travel_s * dt;
    double angle = angle_[idx];
    double next = angle + std::clamp(target - angle, -max_step, max_step);
    double force = 0;
    const int object = config_.object_at[idx];
    if (object >= 0 && next < object) {
      force = config_.stiffness * (object - next);
      const double limit = u16(reg::kForceSet + a);
      if (force >= limit) {  // stall where the force limit is met
        next = std::max(next, object - limit / config_.stiffness);
        force = limit;
      }
    }
    angle_[idx] = next;
    set_u16(reg::kAngleAct + a, static_cast<std::uint16_t>(std::lround(next)));
    set_u16(reg::kForceAct + a, static_cast<std::uint16_t>(std::lround(force)));
  }
}

}  // namespace ace::inspire
