#pragma once
// One emulated XL330-M288-T: the control-table subset the HAL touches, with the e-manual's
// access rules (read-only fields, EEPROM locked while torque is on, value ranges, whole fields).

#include <array>
#include <cstdint>
#include <span>

#include "hal/dynamixel/control_table.hpp"
#include "hal/dynamixel/protocol.hpp"

namespace ace::dxl {

class EmulatedServo {
 public:
  EmulatedServo(std::uint8_t id, std::uint8_t firmware_version, std::uint8_t baud_register,
                std::uint8_t return_delay);

  std::uint8_t id() const { return table_[xl330::kId]; }
  std::uint8_t baud_register() const { return table_[xl330::kBaudRate]; }
  std::uint8_t return_delay() const { return table_[xl330::kReturnDelayTime]; }
  std::uint8_t status_return_level() const { return table_[xl330::kStatusReturnLevel]; }
  std::uint8_t hardware_error() const { return table_[xl330::kHardwareErrorStatus]; }
  // Error byte of every status packet: the alert bit while a hardware error is latched.
  std::uint8_t alert_bits() const { return hardware_error() != 0 ? kAlertBit : 0; }

  DeviceError read(std::uint16_t address, std::uint16_t length, std::span<std::uint8_t> out) const;
  DeviceError write(std::uint16_t address, std::span<const std::uint8_t> data);

  // Sensor side (not reachable over the bus).
  void set_present(std::int32_t position, std::int32_t velocity);
  void set_hardware_error(std::uint8_t bits) { table_[xl330::kHardwareErrorStatus] = bits; }
  // Back to power-up RAM values, EEPROM kept (REBOOT).
  void reboot();
  // Overwrites raw table bytes without any access check (test set-up of odd EEPROM values).
  void poke(std::uint16_t address, std::uint8_t value) { table_[address] = value; }

 private:
  std::array<std::uint8_t, xl330::kTableSize> table_{};
};

}  // namespace ace::dxl
