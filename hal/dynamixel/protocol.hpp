#pragma once
// DYNAMIXEL Protocol 2.0 constants: framing, instruction codes and the status error byte.

#include <cstddef>
#include <cstdint>

namespace ace::dxl {

inline constexpr std::uint8_t kHeader0 = 0xFF;
inline constexpr std::uint8_t kHeader1 = 0xFF;
inline constexpr std::uint8_t kHeader2 = 0xFD;
inline constexpr std::uint8_t kReserved = 0x00;
inline constexpr std::uint8_t kStuffByte = 0xFD;
inline constexpr std::uint8_t kBroadcastId = 0xFE;
inline constexpr std::uint8_t kMaxServoId = 0xFC;

// Header (4) + ID (1) + length (2): the length field counts every byte after it.
inline constexpr std::size_t kPrefixSize = 7;
inline constexpr std::size_t kCrcSize = 2;
// Same limit the vendor SDK applies when it resynchronises: anything longer is garbage.
inline constexpr std::size_t kMaxLengthField = 1024;
inline constexpr std::size_t kMaxPacketSize = kPrefixSize + kMaxLengthField;
inline constexpr std::size_t kMinStatusPacketSize = 11;

enum class Instruction : std::uint8_t {
  kPing = 0x01,
  kRead = 0x02,
  kWrite = 0x03,
  kRegWrite = 0x04,
  kAction = 0x05,
  kFactoryReset = 0x06,
  kReboot = 0x08,
  kClear = 0x10,
  kStatus = 0x55,
  kSyncRead = 0x82,
  kSyncWrite = 0x83,
  kFastSyncRead = 0x8A,
  kBulkRead = 0x92,
  kBulkWrite = 0x93,
  kFastBulkRead = 0x9A,
};

// Low seven bits of the status packet's error byte.
enum class DeviceError : std::uint8_t {
  kNone = 0,
  kResultFail = 1,
  kInstructionError = 2,
  kCrcError = 3,
  kDataRangeError = 4,
  kDataLengthError = 5,
  kDataLimitError = 6,
  kAccessError = 7,
};

inline constexpr std::uint8_t kAlertBit = 0x80;
inline constexpr std::uint8_t kErrorCodeMask = 0x7F;

const char* device_error_name(DeviceError e) noexcept;
const char* instruction_name(std::uint8_t code) noexcept;

}  // namespace ace::dxl
