#pragma once
// Unitree B1 high-level (sport mode) UDP messages, as unitree_legged_sdk packs them: HighCmd
// (145 bytes) to walk the base and HighState (1139 bytes) back, little-endian, with the
// word-wise CRC-32 in the last four bytes. The CRC's exact coverage on the B1 is not publicly
// confirmed; ace-rt uses the public SDK's rule ((length / 4) - 1 words) on both sides and its
// mock counts mismatches instead of dropping, until a capture settles it (docs/unitree.md).

#include <array>
#include <cstdint>
#include <span>

namespace ace::unitree::b1 {

inline constexpr std::size_t kHighCmdLength = 145;
inline constexpr std::size_t kHighStateLength = 1139;
inline constexpr std::uint8_t kHighLevelFlag = 0xEE;

enum class Mode : std::uint8_t {
  Idle = 0,        // default stand
  ForceStand = 1,  // body height and orientation
  Walk = 2,        // velocity walking
  StandDown = 5,
  StandUp = 6,
  Damping = 7,  // the safe stop on a fault
  Recovery = 9,
};

// Documented command ranges; encode_high_cmd clamps into them.
struct Limits {
  static constexpr float kForwardMin = -0.8f, kForwardMax = 1.2f;  // m/s
  static constexpr float kSide = 0.25f;                            // m/s
  static constexpr float kYawSpeed = 0.75f;                        // rad/s
  static constexpr float kBodyHeight = 0.16f;                      // m, delta
  static constexpr float kFootRaiseMin = -0.1f, kFootRaiseMax = 0.15f;
  static constexpr float kRollPitch = 0.3f, kYaw = 0.6f;  // rad
};

struct HighCmd {
  Mode mode = Mode::Idle;
  std::uint8_t gait = 0;  // 0 idle, 1 trot, 2 trot running, 3 climb stairs, 4 obstacles
  std::uint8_t speed_level = 0;
  float foot_raise = 0;             // m, delta
  float body_height = 0;            // m, delta
  std::array<float, 3> euler{};     // roll, pitch, yaw, rad
  std::array<float, 2> velocity{};  // forward, side, m/s
  float yaw_speed = 0;              // rad/s
};

struct HighState {
  std::array<float, 4> quaternion{1, 0, 0, 0};  // w, x, y, z
  std::array<float, 3> gyroscope{};
  std::array<float, 3> accelerometer{};
  std::array<float, 3> rpy{};
  Mode mode = Mode::Idle;
  float progress = 0;
  std::uint8_t gait = 0;
  std::array<float, 3> position{};  // odometry, m
  float body_height = 0;
  std::array<float, 3> velocity{};
  float yaw_speed = 0;
  std::array<std::int16_t, 4> foot_force{};
};

// Non-finite values encode as 0; the battery-off byte is always 0 (0xA5 would switch the
// robot's battery off, so no path of ours can ever write it).
void encode_high_cmd(const HighCmd& cmd, std::span<std::uint8_t, kHighCmdLength> out) noexcept;
void encode_high_state(const HighState& state,
                       std::span<std::uint8_t, kHighStateLength> out) noexcept;

enum class DecodeResult : std::uint8_t { Ok, WrongLength, WrongLevel, CrcMismatch };
// CrcMismatch still fills `out`: the caller decides (see the header comment).
DecodeResult decode_high_cmd(std::span<const std::uint8_t> in, HighCmd& out) noexcept;
DecodeResult decode_high_state(std::span<const std::uint8_t> in, HighState& out) noexcept;
const char* to_string(DecodeResult r) noexcept;

}  // namespace ace::unitree::b1
