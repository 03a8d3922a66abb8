#pragma once
// Port-502 control frames ("private Modbus-TCP"):
//   request: tid u16 BE | protocol u16 BE (0x0002) | length u16 BE = 1 + n | register | n params
//   reply:   tid u16 BE | protocol u16 BE | length u16 BE = 2 + n | register | state | n data
// Encoders write into caller buffers and return the frame size (0 when the buffer is too
// small); decoders check every bound and return a named error. Never allocate.

#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/xarm/frame_assembler.hpp"
#include "hal/xarm/registers.hpp"

namespace ace::xarm {

constexpr std::size_t kServoJointParams = 10 * 4;  // 7 joints + speed, acc, mvtime (fp32)
constexpr std::size_t kMaxRequestFrame = kMinRequestFrame + kServoJointParams;
constexpr std::size_t kHeartbeatSize = 8;

enum class FrameError : std::uint8_t {
  None,
  TooShort,        // fewer bytes than the header or than the length field says
  LengthMismatch,  // the length field disagrees with the frame size
  BadProtocol,     // protocol id is not the private protocol
  WrongSize,       // a reply's data has the wrong size for its register
};

const char* frame_error_name(FrameError e) noexcept;

std::size_t encode_request(std::uint16_t tid, Register reg, std::span<const std::uint8_t> params,
                           std::span<std::uint8_t> out) noexcept;
std::size_t encode_motion_enable(std::uint16_t tid, std::uint8_t axis, bool enable,
                                 std::span<std::uint8_t> out) noexcept;
std::size_t encode_set_mode(std::uint16_t tid, std::uint8_t mode,
                            std::span<std::uint8_t> out) noexcept;
std::size_t encode_set_state(std::uint16_t tid, StateRequest state,
                             std::span<std::uint8_t> out) noexcept;
// servo_j: 7 joint targets [rad]; speed, acceleration and mvtime are reserved and sent as 0.
std::size_t encode_servo_j(std::uint16_t tid, std::span<const double, kJoints> joints,
                           std::span<std::uint8_t> out) noexcept;
// A request without parameters (get_state, get_error, clean_error, clean_warning, ...).
std::size_t encode_query(std::uint16_t tid, Register reg, std::span<std::uint8_t> out) noexcept;
// The SDK's keep-alive frame (protocol 0x0001), sent once a second when idle.
std::size_t encode_heartbeat(std::span<std::uint8_t> out) noexcept;

// The SDK's transaction id sequence: 1, 2, ..., 65535, 1, ...
constexpr std::uint16_t next_transaction_id(std::uint16_t tid) noexcept {
  return tid == 0xFFFF ? 1 : static_cast<std::uint16_t>(tid + 1);
}

struct Reply {
  std::uint16_t tid = 0;
  std::uint8_t reg = 0;
  std::uint8_t state = 0;  // the status byte (kStatus* bits)
  std::span<const std::uint8_t> data;
};

struct StatusFlags {
  bool error = false;
  bool warning = false;
  bool not_ready = false;
  bool invalid = false;
};

StatusFlags decode_status_flags(std::uint8_t state) noexcept;

// `frame` is one whole reply (as cut by FrameAssembler or otherwise).
FrameError decode_reply(std::span<const std::uint8_t> frame, Reply& out) noexcept;

// Typed reply data.
FrameError decode_get_state(const Reply& r, std::uint8_t& state) noexcept;
FrameError decode_get_error(const Reply& r, std::uint8_t& error, std::uint8_t& warning) noexcept;
FrameError decode_joint_pos(const Reply& r, std::span<double, kJoints> joints) noexcept;

// Server side (the mock): a request as received.
struct Request {
  std::uint16_t tid = 0;
  std::uint16_t protocol = 0;
  std::uint8_t reg = 0;
  std::span<const std::uint8_t> params;
};

// Accepts any protocol id (heartbeats use 0x0001); the caller decides.
FrameError decode_request(std::span<const std::uint8_t> frame, Request& out) noexcept;
std::size_t encode_reply(std::uint16_t tid, std::uint8_t reg, std::uint8_t state,
                         std::span<const std::uint8_t> data, std::span<std::uint8_t> out) noexcept;

}  // namespace ace::xarm
