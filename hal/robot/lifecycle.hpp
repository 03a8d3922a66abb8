#pragma once
// Lifecycle of a robot backend, after ros2_control's hardware components:
//   Unconfigured --configure--> Inactive --activate--> Active --deactivate--> Inactive
//   any failing per-cycle call --> Error --reset--> Unconfigured;  any --finalize--> Finalized
// Inactive: connected, state readable, commands refused. Active: motors enabled, commands sent.

#include <cstdint>

namespace ace::robot {

enum class Lifecycle : std::uint8_t { Unconfigured, Inactive, Active, Error, Finalized };

const char* lifecycle_name(Lifecycle s) noexcept;

}  // namespace ace::robot
