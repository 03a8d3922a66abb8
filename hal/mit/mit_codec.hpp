#pragma once
// The MIT-mode ("Mini Cheetah") actuator frame: the de-facto classic-CAN protocol of many
// quasi-direct-drive joint motors. The host sends a position/velocity target, gains and a
// feed-forward torque packed into 8 bytes; the motor applies
//   torque = kp (p_des - p) + kd (v_des - v) + t_ff
// and answers with its position, velocity and torque in 6 bytes.
//
// Ranges differ per motor model, and a mismatch between host and motor is a silent scaling
// error, so every motor carries its own MitRanges (from config, never defaults in code paths).

#include <array>
#include <cstdint>
#include <span>

#include "firmware_like/status.hpp"

namespace ace::mit {

struct Range {
  double min;
  double max;
};

struct MitRanges {
  Range position{-12.5, 12.5};  // rad
  Range velocity{-65.0, 65.0};  // rad/s
  Range kp{0.0, 500.0};         // N·m/rad
  Range kd{0.0, 5.0};           // N·m·s/rad
  Range torque{-18.0, 18.0};    // N·m
  // Every range finite with min < max; the gains start at >= 0.
  Status validate() const;
};

struct Command {
  double position = 0;
  double velocity = 0;
  double kp = 0;
  double kd = 0;
  double torque = 0;
};

struct Reply {
  std::uint8_t motor_id = 0;
  double position = 0;
  double velocity = 0;
  double torque = 0;
};

using Payload = std::array<std::uint8_t, 8>;

// x in [lo, hi] (clamped) to an unsigned integer of `bits` bits, truncating like the firmware.
std::uint32_t to_uint(double x, Range r, int bits) noexcept;
double from_uint(std::uint32_t v, Range r, int bits) noexcept;

// Non-finite command values encode as the neutral value of their field (0 clamped into range)
// so that a NaN can never become a full-scale target; callers reject NaN before this anyway.
Payload encode_command(const MitRanges& ranges, const Command& c) noexcept;
// Decodes a command frame (what a motor, or its mock, receives).
bool decode_command(const MitRanges& ranges, std::span<const std::uint8_t> data,
                    Command& out) noexcept;

Payload encode_reply(const MitRanges& ranges, const Reply& r) noexcept;
// Needs at least 6 bytes; extra vendor bytes (temperature, errors) are ignored.
bool decode_reply(const MitRanges& ranges, std::span<const std::uint8_t> data, Reply& out) noexcept;

// The three special frames: FF×7 followed by FC (enter motor mode), FD (exit), FE (set zero).
enum class Special : std::uint8_t { EnterMotorMode = 0xFC, ExitMotorMode = 0xFD, SetZero = 0xFE };
Payload encode_special(Special s) noexcept;
// True (and sets `out`) when the 8 bytes are one of the special frames.
bool decode_special(std::span<const std::uint8_t> data, Special& out) noexcept;

}  // namespace ace::mit
