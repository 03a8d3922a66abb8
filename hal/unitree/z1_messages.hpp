#pragma once
// Unitree Z1 arm: the messages between a program and Unitree's z1_controller process over
// loopback UDP (SDK port 8072 -> controller 8071), as arm_common.h packs them: SendCmd
// (147 bytes) and RecvState (208 bytes), little-endian, no CRC. Joint index 6 is the gripper.
// Only this hop is public; the controller's own link to the arm is not.

#include <array>
#include <cstdint>
#include <span>

namespace ace::unitree::z1 {

inline constexpr std::size_t kSendCmdLength = 147;
inline constexpr std::size_t kRecvStateLength = 208;
inline constexpr std::size_t kJoints = 7;  // 6 arm joints + the gripper
inline constexpr std::uint16_t kControllerPort = 8071;
inline constexpr std::uint16_t kSdkPort = 8072;

enum class FsmState : std::uint32_t {
  Invalid = 0,
  Passive = 1,
  JointCtrl = 2,
  Cartesian = 3,
  MoveJ = 4,
  MoveL = 5,
  MoveC = 6,
  Trajectory = 7,
  ToState = 8,
  SaveState = 9,
  Teach = 10,
  TeachRepeat = 11,
  Calibration = 12,
  SetTraj = 13,
  BackToStart = 14,
  Next = 15,
  LowCmd = 16,
};

struct JointCmd {
  float torque = 0;    // T
  float velocity = 0;  // W
  float position = 0;  // Pos
  float kp = 0;        // K_P
  float kd = 0;        // K_W
};

struct SendCmd {
  FsmState state = FsmState::Passive;
  bool track = false;
  std::array<JointCmd, kJoints> joints{};
};

struct MotorState {
  std::int8_t temperature = 0;
  std::uint8_t error = 0;      // 0x01 phase overcurrent, 0x02 leakage, 0x04 overheat, 0x20 jumped
  std::uint8_t connected = 0;  // bits 6-7: 0 ok, 1 disconnected, 2 CRC error
};

struct JointState {
  float torque = 0;
  float velocity = 0;
  float acceleration = 0;
  float position = 0;
  std::array<MotorState, 2> motors{};
};

struct RecvState {
  FsmState state = FsmState::Passive;
  std::array<JointState, kJoints> joints{};
  std::array<double, 6> cartesian{};  // rx, ry, rz, x, y, z
};

void encode_send_cmd(const SendCmd& cmd, std::span<std::uint8_t, kSendCmdLength> out) noexcept;
void encode_recv_state(const RecvState& s, std::span<std::uint8_t, kRecvStateLength> out) noexcept;
// False for a wrong length; values are taken as they are (the caller checks finiteness).
bool decode_send_cmd(std::span<const std::uint8_t> in, SendCmd& out) noexcept;
bool decode_recv_state(std::span<const std::uint8_t> in, RecvState& out) noexcept;
const char* to_string(FsmState s) noexcept;

}  // namespace ace::unitree::z1
