#pragma once
// Why the command chain changed, held or blocked a command. Each cycle reports a bit set of
// reasons; each reason has a stable name and a one-line message (for logs and the fault word).

#include <cstddef>
#include <cstdint>

#define ACE_CHAIN_REASONS(X)                                                                      \
  X(NonFinite, "non_finite", "a target was NaN or infinite; the command was rejected and held")   \
  X(BadCount, "bad_count", "the command's joint counts differ from the chain's; rejected, held")  \
  X(PositionClamped, "position_clamped", "a target was outside its joint limits; clamped")        \
  X(VelocityLimited, "velocity_limited", "a target moved faster than the velocity limit; slowed") \
  X(AccelerationLimited, "acceleration_limited",                                                  \
    "a target changed speed faster than the acceleration limit; smoothed")                        \
  X(WatchdogHold, "watchdog_hold", "no fresh command within the watchdog time; holding position") \
  X(WatchdogStop, "watchdog_stop", "no fresh command within the watchdog time; robot stopped")    \
  X(EnableTooFar, "enable_too_far",                                                               \
    "the first command is too far from the measured position; enable refused")                    \
  X(NotEnabled, "not_enabled", "commands are blocked until the chain is enabled")                 \
  X(EStop, "estop", "emergency stop latched; commands are blocked until reset")

namespace ace::robot {

enum class ChainReason : std::uint8_t {
#define ACE_CHAIN_REASON_ENUM(id, name, message) id,
  ACE_CHAIN_REASONS(ACE_CHAIN_REASON_ENUM)
#undef ACE_CHAIN_REASON_ENUM
      Count
};

using ChainReasons = std::uint32_t;

constexpr ChainReasons reason_bit(ChainReason r) noexcept {
  return ChainReasons{1} << static_cast<unsigned>(r);
}
constexpr bool has_reason(ChainReasons bits, ChainReason r) noexcept {
  return (bits & reason_bit(r)) != 0;
}

const char* chain_reason_name(ChainReason r) noexcept;
const char* chain_reason_message(ChainReason r) noexcept;
// Comma-separated names of the set bits ("none" when empty), NUL-terminated and truncated to
// fit. Returns the length written. Allocation-free.
std::size_t format_chain_reasons(ChainReasons bits, char* out, std::size_t size) noexcept;

}  // namespace ace::robot
