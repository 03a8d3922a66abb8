#pragma once
// The Unitree messages as plain C++ structs with exactly the memory layout of the C structs idlc
// generates from hal/dds/idl/*.idl (the Cyclone binding checks every size and offset at compile
// time). Unitree's CRC covers this in-memory image, padding included, so code that builds or
// checks messages works on these structs and compiles without Cyclone DDS.
//
// go: the stock H1 (unitree_go, 20 motor slots). hg: the H1-2 (unitree_hg, 35 motor slots).

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace ace::dds {

// Unitree's CRC covers a message's memory image, padding included, and a robot computes it over
// an image whose padding is zero. Value-initialisation (`T x{}`, `x = {}`) leaves padding
// unspecified (clang fills it from the stack), and a sample Cyclone takes into a buffer writes
// the members only: so every message, sent or received into, is cleared with this.
template <class Message>
void clear(Message& m) noexcept {
  static_assert(std::is_trivially_copyable_v<Message>);
  std::memset(static_cast<void*>(&m), 0, sizeof m);
}

namespace go {
constexpr std::size_t kMotors = 20;

struct MotorCmd {
  std::uint8_t mode;
  float q, dq, tau, kp, kd;
  std::uint32_t reserve[3];
};
struct BmsCmd {
  std::uint8_t off;
  std::uint8_t reserve[3];
};
struct LowCmd {
  std::uint8_t head[2];
  std::uint8_t level_flag;
  std::uint8_t frame_reserve;
  std::uint32_t sn[2];
  std::uint32_t version[2];
  std::uint16_t bandwidth;
  MotorCmd motor_cmd[kMotors];
  BmsCmd bms_cmd;
  std::uint8_t wireless_remote[40];
  std::uint8_t led[12];
  std::uint8_t fan[2];
  std::uint8_t gpio;
  std::uint32_t reserve;
  std::uint32_t crc;
};
struct ImuState {
  float quaternion[4];  // w, x, y, z
  float gyroscope[3];
  float accelerometer[3];
  float rpy[3];
  std::uint8_t temperature;
};
struct MotorState {
  std::uint8_t mode;
  float q, dq, ddq, tau_est, q_raw, dq_raw, ddq_raw;
  std::uint8_t temperature;
  std::uint32_t lost;
  std::uint32_t reserve[2];
};
struct BmsState {
  std::uint8_t version_high, version_low, status, soc;
  std::int32_t current;
  std::uint16_t cycle;
  std::uint8_t bq_ntc[2];
  std::uint8_t mcu_ntc[2];
  std::uint16_t cell_vol[15];
};
struct LowState {
  std::uint8_t head[2];
  std::uint8_t level_flag;
  std::uint8_t frame_reserve;
  std::uint32_t sn[2];
  std::uint32_t version[2];
  std::uint16_t bandwidth;
  ImuState imu_state;
  MotorState motor_state[kMotors];
  BmsState bms_state;
  std::int16_t foot_force[4];
  std::int16_t foot_force_est[4];
  std::uint32_t tick;  // [ms]
  std::uint8_t wireless_remote[40];
  std::uint8_t bit_flag;
  float adc_reel;
  std::uint8_t temperature_ntc1;
  std::uint8_t temperature_ntc2;
  float power_v;
  float power_a;
  std::uint16_t fan_frequency[4];
  std::uint32_t reserve;
  std::uint32_t crc;
};

// An unbounded IDL sequence as the Cyclone C binding lays it out. The buffer belongs to the
// sample (dds_alloc'ed; Cyclone may grow it when a longer sequence arrives).
template <class T>
struct Sequence {
  std::uint32_t maximum;
  std::uint32_t length;
  T* buffer;
  bool release;
};
struct MotorCmds {
  Sequence<MotorCmd> cmds;
};
struct MotorStates {
  Sequence<MotorState> states;
};

static_assert(sizeof(MotorCmd) == 36 && sizeof(MotorState) == 48);
static_assert(sizeof(LowCmd) == 812 && offsetof(LowCmd, crc) == 808);
static_assert(offsetof(LowCmd, motor_cmd) == 24 && offsetof(LowCmd, bms_cmd) == 744);
static_assert(sizeof(LowState) == 1180 && offsetof(LowState, crc) == 1176);
}  // namespace go

namespace hg {
constexpr std::size_t kMotors = 35;

struct MotorCmd {
  std::uint8_t mode;  // 1 enable, 0 disable
  float q, dq, tau, kp, kd;
  std::uint32_t reserve;
};
struct LowCmd {
  std::uint8_t mode_pr;       // 0 PR (serial pitch/roll ankle), 1 AB
  std::uint8_t mode_machine;  // copied from LowState::mode_machine
  MotorCmd motor_cmd[kMotors];
  std::uint32_t reserve[4];
  std::uint32_t crc;
};
struct ImuState {
  float quaternion[4];
  float gyroscope[3];
  float accelerometer[3];
  float rpy[3];
  std::int16_t temperature;
};
struct MotorState {
  std::uint8_t mode;
  float q, dq, ddq, tau_est;
  std::int16_t temperature[2];
  float vol;
  std::uint32_t sensor[2];
  std::uint32_t motorstate;
  std::uint32_t reserve[4];
};
struct LowState {
  std::uint32_t version[2];
  std::uint8_t mode_pr;
  std::uint8_t mode_machine;
  std::uint32_t tick;
  ImuState imu_state;
  MotorState motor_state[kMotors];
  std::uint8_t wireless_remote[40];
  std::uint32_t reserve[4];
  std::uint32_t crc;
};

static_assert(sizeof(MotorCmd) == 28 && sizeof(MotorState) == 56);
static_assert(sizeof(LowCmd) == 1004 && offsetof(LowCmd, crc) == 1000);
static_assert(offsetof(LowCmd, motor_cmd) == 4);
static_assert(sizeof(LowState) == 2092 && offsetof(LowState, crc) == 2088);
}  // namespace hg

}  // namespace ace::dds
