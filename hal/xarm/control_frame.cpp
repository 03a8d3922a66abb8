#include "hal/xarm/control_frame.hpp"

#include <array>
#include <cstring>

#include "hal/xarm/wire.hpp"

namespace ace::xarm {

const char* frame_error_name(FrameError e) noexcept {
  switch (e) {
    case FrameError::None:
      return "none";
    case FrameError::TooShort:
      return "too_short";
    case FrameError::LengthMismatch:
      return "length_mismatch";
    case FrameError::BadProtocol:
      return "bad_protocol";
    case FrameError::WrongSize:
      return "wrong_size";
  }
  return "unknown";
}

namespace {
std::size_t encode_frame(std::uint16_t tid, std::uint16_t protocol, std::uint8_t reg,
                         std::span<const std::uint8_t> params, std::span<std::uint8_t> out) {
  const std::size_t total = kMinRequestFrame + params.size();
  if (total > out.size() || total > kMaxControlFrame) return 0;
  write_u16_be(out.data(), tid);
  write_u16_be(out.data() + 2, protocol);
  write_u16_be(out.data() + 4, static_cast<std::uint16_t>(1 + params.size()));
  out[6] = reg;
  if (!params.empty()) std::memcpy(out.data() + 7, params.data(), params.size());
  return total;
}
}  // namespace

std::size_t encode_request(std::uint16_t tid, Register reg, std::span<const std::uint8_t> params,
                           std::span<std::uint8_t> out) noexcept {
  return encode_frame(tid, kProtocolPrivate, static_cast<std::uint8_t>(reg), params, out);
}

std::size_t encode_motion_enable(std::uint16_t tid, std::uint8_t axis, bool enable,
                                 std::span<std::uint8_t> out) noexcept {
  const std::array<std::uint8_t, 2> p{axis, static_cast<std::uint8_t>(enable ? 1 : 0)};
  return encode_request(tid, Register::MotionEnable, p, out);
}

std::size_t encode_set_mode(std::uint16_t tid, std::uint8_t mode,
                            std::span<std::uint8_t> out) noexcept {
  const std::array<std::uint8_t, 1> p{mode};
  return encode_request(tid, Register::SetMode, p, out);
}

std::size_t encode_set_state(std::uint16_t tid, StateRequest state,
                             std::span<std::uint8_t> out) noexcept {
  const std::array<std::uint8_t, 1> p{static_cast<std::uint8_t>(state)};
  return encode_request(tid, Register::SetState, p, out);
}

std::size_t encode_servo_j(std::uint16_t tid, std::span<const double, kJoints> joints,
                           std::span<std::uint8_t> out) noexcept {
  std::array<std::uint8_t, kServoJointParams> p{};  // speed, acc, mvtime stay 0.0f
  for (std::size_t i = 0; i < kJoints; ++i) {
    write_f32_le(p.data() + 4 * i, static_cast<float>(joints[i]));
  }
  return encode_request(tid, Register::ServoJoint, p, out);
}

std::size_t encode_query(std::uint16_t tid, Register reg, std::span<std::uint8_t> out) noexcept {
  return encode_request(tid, reg, {}, out);
}

std::size_t encode_heartbeat(std::span<std::uint8_t> out) noexcept {
  constexpr std::array<std::uint8_t, kHeartbeatSize> kFrame{0, 0, 0, 1, 0, 2, 0, 0};
  if (out.size() < kFrame.size()) return 0;
  std::memcpy(out.data(), kFrame.data(), kFrame.size());
  return kFrame.size();
}

StatusFlags decode_status_flags(std::uint8_t state) noexcept {
  return StatusFlags{(state & kStatusError) != 0, (state & kStatusWarning) != 0,
                     (state & kStatusNotReady) != 0, (state & kStatusInvalid) != 0};
}

FrameError decode_reply(std::span<const std::uint8_t> frame, Reply& out) noexcept {
  if (frame.size() < kMinReplyFrame) return FrameError::TooShort;
  const std::size_t length = read_u16_be(frame.data() + 4);
  if (length < 2) return FrameError::TooShort;
  if (kControlHeaderSize + length != frame.size()) return FrameError::LengthMismatch;
  if (read_u16_be(frame.data() + 2) != kProtocolPrivate) return FrameError::BadProtocol;
  out.tid = read_u16_be(frame.data());
  out.reg = frame[6];
  out.state = frame[7];
  out.data = frame.subspan(8);
  return FrameError::None;
}

FrameError decode_get_state(const Reply& r, std::uint8_t& state) noexcept {
  if (r.data.size() < 1) return FrameError::WrongSize;
  state = r.data[0];
  return FrameError::None;
}

FrameError decode_get_error(const Reply& r, std::uint8_t& error, std::uint8_t& warning) noexcept {
  if (r.data.size() < 2) return FrameError::WrongSize;
  error = r.data[0];
  warning = r.data[1];
  return FrameError::None;
}

FrameError decode_joint_pos(const Reply& r, std::span<double, kJoints> joints) noexcept {
  if (r.data.size() < 4 * kJoints) return FrameError::WrongSize;
  for (std::size_t i = 0; i < kJoints; ++i) joints[i] = read_f32_le(r.data.data() + 4 * i);
  return FrameError::None;
}

FrameError decode_request(std::span<const std::uint8_t> frame, Request& out) noexcept {
  if (frame.size() < kMinRequestFrame) return FrameError::TooShort;
  const std::size_t length = read_u16_be(frame.data() + 4);
  if (length < 1) return FrameError::TooShort;
  if (kControlHeaderSize + length != frame.size()) return FrameError::LengthMismatch;
  out.tid = read_u16_be(frame.data());
  out.protocol = read_u16_be(frame.data() + 2);
  out.reg = frame[6];
  out.params = frame.subspan(7);
  return FrameError::None;
}

std::size_t encode_reply(std::uint16_t tid, std::uint8_t reg, std::uint8_t state,
                         std::span<const std::uint8_t> data, std::span<std::uint8_t> out) noexcept {
  const std::size_t total = kMinReplyFrame + data.size();
  if (total > out.size() || total > kMaxControlFrame) return 0;
  write_u16_be(out.data(), tid);
  write_u16_be(out.data() + 2, kProtocolPrivate);
  write_u16_be(out.data() + 4, static_cast<std::uint16_t>(2 + data.size()));
  out[6] = reg;
  out[7] = state;
  if (!data.empty()) std::memcpy(out.data() + 8, data.data(), data.size());
  return total;
}

}  // namespace ace::xarm
