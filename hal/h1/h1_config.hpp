#pragma once
// Configuration of the H1 arm + Inspire hand backend. Every joint's motor id, MIT ranges, sign,
// offset and gains come from here, never from code defaults on a real machine.

#include <cstdint>
#include <string>
#include <vector>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "hal/inspire/inspire_client.hpp"
#include "hal/mit/mit_joint_bus.hpp"

namespace ace::h1 {

struct H1Config {
  // Arm joints in command order (1..8, RobotCommand::arm).
  std::vector<mit::JointConfig> joints;
  Nanos joint_stale_after = 20 * kNanosPerMilli;  // 20 missed replies at 1 kHz
  // Hand on a serial line; an empty device means "no hand" (hand_count must then be 0).
  std::string hand_device;
  std::uint32_t hand_baud = 115200;
  inspire::ClientConfig hand;
  // Consecutive bad hand replies (no good read between them) that count as a fault.
  int hand_bad_reply_limit = 3;
  // Bound of every set-up wait (first replies at configure and activate, the hand probe).
  Nanos setup_timeout = 200 * kNanosPerMilli;
  // Time source; nullptr means CLOCK_MONOTONIC. Tests pass a simulated clock whose
  // sleep_until() advances the simulated motors and hand.
  Clock* clock = nullptr;

  bool has_hand() const noexcept { return !hand_device.empty(); }
  Status validate() const;
};

}  // namespace ace::h1
