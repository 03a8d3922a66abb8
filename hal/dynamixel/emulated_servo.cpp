#include "hal/dynamixel/emulated_servo.hpp"

#include <cstring>

namespace ace::dxl {
namespace {

enum class Access : std::uint8_t { kReadOnly, kEeprom, kRam };

struct Field {
  std::uint16_t address;
  std::uint8_t size;
  Access access;
  std::int64_t min;
  std::int64_t max;
};

// XL330-M288-T e-manual control table, the subset the emulator models.
constexpr Field kFields[] = {
    {0, 2, Access::kReadOnly, 0, 0xFFFF},               // Model Number
    {2, 4, Access::kReadOnly, 0, 0xFFFFFFFF},           // Model Information
    {6, 1, Access::kReadOnly, 0, 255},                  // Firmware Version
    {7, 1, Access::kEeprom, 0, 252},                    // ID
    {8, 1, Access::kEeprom, 0, 6},                      // Baud Rate
    {9, 1, Access::kEeprom, 0, 254},                    // Return Delay Time
    {10, 1, Access::kEeprom, 0, 13},                    // Drive Mode
    {11, 1, Access::kEeprom, 0, 16},                    // Operating Mode (values checked below)
    {12, 1, Access::kEeprom, 0, 255},                   // Secondary ID
    {13, 1, Access::kEeprom, 2, 2},                     // Protocol Type
    {20, 4, Access::kEeprom, -1044479, 1044479},        // Homing Offset
    {64, 1, Access::kRam, 0, 1},                        // Torque Enable
    {65, 1, Access::kRam, 0, 1},                        // LED
    {68, 1, Access::kRam, 0, 2},                        // Status Return Level
    {69, 1, Access::kReadOnly, 0, 1},                   // Registered Instruction
    {70, 1, Access::kReadOnly, 0, 255},                 // Hardware Error Status
    {98, 1, Access::kRam, 0, 127},                      // Bus Watchdog
    {116, 4, Access::kRam, -1048575, 1048575},          // Goal Position
    {122, 1, Access::kReadOnly, 0, 1},                  // Moving
    {123, 1, Access::kReadOnly, 0, 255},                // Moving Status
    {128, 4, Access::kReadOnly, INT32_MIN, INT32_MAX},  // Present Velocity
    {132, 4, Access::kReadOnly, INT32_MIN, INT32_MAX},  // Present Position
    {140, 4, Access::kReadOnly, INT32_MIN, INT32_MAX},  // Position Trajectory
    {144, 2, Access::kReadOnly, 0, 0xFFFF},             // Present Input Voltage
    {146, 1, Access::kReadOnly, 0, 255},                // Present Temperature
};

const Field* field_at(std::uint16_t address) {
  for (const Field& f : kFields) {
    if (address >= f.address && address < f.address + f.size) return &f;
  }
  return nullptr;
}

std::int64_t decode(const std::uint8_t* p, std::uint8_t size, bool is_signed) {
  std::uint32_t u = 0;
  for (int i = size - 1; i >= 0; --i) u = (u << 8) | p[i];
  if (size == 4 && is_signed) return static_cast<std::int32_t>(u);
  return u;
}

void put_i32(std::uint8_t* p, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(u >> (8 * i));
}

bool valid_operating_mode(std::int64_t v) {
  return v == 0 || v == 1 || v == 3 || v == 4 || v == 5 || v == 16;
}

}  // namespace

EmulatedServo::EmulatedServo(std::uint8_t id, std::uint8_t firmware_version,
                             std::uint8_t baud_register, std::uint8_t return_delay) {
  table_[0] = xl330::kModelNumberValue & 0xFF;
  table_[1] = xl330::kModelNumberValue >> 8;
  table_[xl330::kFirmwareVersion] = firmware_version;
  table_[xl330::kId] = id;
  table_[xl330::kBaudRate] = baud_register;
  table_[xl330::kReturnDelayTime] = return_delay;
  table_[xl330::kOperatingMode] = xl330::kOperatingModePosition;
  table_[12] = 255;
  table_[13] = 2;
  reboot();
}

void EmulatedServo::reboot() {
  table_[xl330::kTorqueEnable] = 0;
  table_[xl330::kLed] = 0;
  table_[xl330::kStatusReturnLevel] = 2;
  table_[xl330::kHardwareErrorStatus] = 0;
  table_[98] = 0;
  table_[144] = 50;  // 5.0 V
  table_[145] = 0;
  table_[146] = 30;  // degC
}

DeviceError EmulatedServo::read(std::uint16_t address, std::uint16_t length,
                                std::span<std::uint8_t> out) const {
  if (length == 0 || length > out.size()) return DeviceError::kDataLengthError;
  if (static_cast<std::size_t>(address) + length > table_.size()) return DeviceError::kAccessError;
  std::memcpy(out.data(), table_.data() + address, length);
  return DeviceError::kNone;
}

DeviceError EmulatedServo::write(std::uint16_t address, std::span<const std::uint8_t> data) {
  if (data.empty()) return DeviceError::kDataLengthError;
  const std::size_t end = static_cast<std::size_t>(address) + data.size();
  if (end > table_.size()) return DeviceError::kAccessError;
  const bool torque_on = table_[xl330::kTorqueEnable] != 0;
  // Check every field first: a rejected write changes nothing.
  for (std::size_t a = address; a < end;) {
    const Field* f = field_at(static_cast<std::uint16_t>(a));
    if (f == nullptr || f->access == Access::kReadOnly) return DeviceError::kAccessError;
    if (f->address != a || a + f->size > end) return DeviceError::kDataLengthError;
    if (f->access == Access::kEeprom && torque_on) return DeviceError::kAccessError;
    const std::int64_t v = decode(data.data() + (a - address), f->size, f->min < 0);
    if (v < f->min || v > f->max) return DeviceError::kDataRangeError;
    if (f->address == xl330::kOperatingMode && !valid_operating_mode(v)) {
      return DeviceError::kDataRangeError;
    }
    a += f->size;
  }
  std::memcpy(table_.data() + address, data.data(), data.size());
  return DeviceError::kNone;
}

void EmulatedServo::set_present(std::int32_t position, std::int32_t velocity) {
  put_i32(table_.data() + xl330::kPresentVelocity, velocity);
  put_i32(table_.data() + xl330::kPresentPosition, position);
  put_i32(table_.data() + xl330::kPositionTrajectory, position);
}

}  // namespace ace::dxl
