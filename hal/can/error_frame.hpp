#pragma once
// Decoding of SocketCAN error frames (linux/can/error.h) into the bus state and counters. Kept
// apart from the socket so that arbitrary error frames can be fed to it without a kernel.

#include <cstdint>
#include <span>

#include "hal/can/can_transport.hpp"

namespace ace::can {

// `error_class` is the frame's identifier without CAN_ERR_FLAG (the CAN_ERR_* class bits);
// `data` its payload (the controller status sits in byte 1; a shorter payload carries none).
// Counts the frame and updates `state` from the classes it reports.
void decode_error_frame(std::uint32_t error_class, std::span<const std::uint8_t> data,
                        BusState& state, BusCounters& counters) noexcept;

}  // namespace ace::can
