#pragma once
// One bounded read of the Inspire hand's measured angles, used at configure so that the
// backend's first write to ANGLE_SET holds the hand where it is (the client would otherwise
// start by writing its default targets, which open the hand).

#include <array>
#include <cstdint>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "hal/inspire/inspire_client.hpp"
#include "hal/serial/serial_port.hpp"

namespace ace::h1 {

enum class ProbeResult : std::uint8_t { Ok, Silent, Corrupt, PortError };

// Sends one read of ANGLE_ACT and waits until `deadline` on `clock` for the answer.
ProbeResult probe_hand_angles(serial::SerialPort& port, const inspire::ClientConfig& config,
                              Clock& clock, Nanos deadline,
                              std::array<std::uint16_t, inspire::kActuators>& angles) noexcept;

}  // namespace ace::h1
