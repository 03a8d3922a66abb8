#include "hal/dynamixel/protocol.hpp"

namespace ace::dxl {

const char* device_error_name(DeviceError e) noexcept {
  switch (e) {
    case DeviceError::kNone:
      return "no error";
    case DeviceError::kResultFail:
      return "result fail";
    case DeviceError::kInstructionError:
      return "instruction error";
    case DeviceError::kCrcError:
      return "CRC error";
    case DeviceError::kDataRangeError:
      return "data range error";
    case DeviceError::kDataLengthError:
      return "data length error";
    case DeviceError::kDataLimitError:
      return "data limit error";
    case DeviceError::kAccessError:
      return "access error";
  }
  return "unknown device error";
}

const char* instruction_name(std::uint8_t code) noexcept {
  switch (static_cast<Instruction>(code)) {
    case Instruction::kPing:
      return "PING";
    case Instruction::kRead:
      return "READ";
    case Instruction::kWrite:
      return "WRITE";
    case Instruction::kRegWrite:
      return "REG_WRITE";
    case Instruction::kAction:
      return "ACTION";
    case Instruction::kFactoryReset:
      return "FACTORY_RESET";
    case Instruction::kReboot:
      return "REBOOT";
    case Instruction::kClear:
      return "CLEAR";
    case Instruction::kStatus:
      return "STATUS";
    case Instruction::kSyncRead:
      return "SYNC_READ";
    case Instruction::kSyncWrite:
      return "SYNC_WRITE";
    case Instruction::kFastSyncRead:
      return "FAST_SYNC_READ";
    case Instruction::kBulkRead:
      return "BULK_READ";
    case Instruction::kBulkWrite:
      return "BULK_WRITE";
    case Instruction::kFastBulkRead:
      return "FAST_BULK_READ";
  }
  return "unknown instruction";
}

}  // namespace ace::dxl
