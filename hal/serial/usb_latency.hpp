#pragma once
// The FTDI latency timer (U2D2): the adapter holds received bytes up to this long before sending
// them over USB. The Linux default of 16 ms dominates a DYNAMIXEL request/reply turn.

#include <string>

namespace ace::serial {

struct LatencyTimerCheck {
  bool applies = false;  // false for devices without a latency timer (ptys, ttyACM, ttyS)
  int value_ms = -1;     // -1 when the file could not be read
  std::string warning;   // empty when the value is fine (<= 1 ms)
};

// `tty` is the kernel name ("ttyUSB0"); `sysfs_root` is "/sys" except in tests.
LatencyTimerCheck check_latency_timer(const std::string& tty,
                                      const std::string& sysfs_root = "/sys");

}  // namespace ace::serial
