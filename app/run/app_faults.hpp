#pragma once
// The teleoperation pipeline's fault bits: each a stable name and a one-line message saying
// what happened and what the pipeline did. Raised and cleared lock-free from any loop; a
// latched copy keeps short faults for the summary (the same scheme as the executive's word).

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

#define ACE_APP_FAULTS(X)                                                                          \
  X(ExoStale, "exo_stale", "exoskeleton data is stale; the arm holds its last target")             \
  X(ExoBus, "exo_bus", "an exoskeleton bus cycle failed; the last good sample is kept")            \
  X(HandLost, "hand_lost", "no hand in view; the hand or gripper holds its last target")           \
  X(SphereClamped, "sphere_clamped",                                                               \
    "a mapped target left the safety sphere; it was projected onto the sphere")                    \
  X(IkUnreachable, "ik_unreachable", "IK missed the target; the closest reachable pose is sent")   \
  X(WatchdogHold, "watchdog_hold", "robot commands went stale; the arm decelerated and holds")     \
  X(EnableRefused, "enable_refused",                                                               \
    "safe enable refused: the first target is too far from the measured position")                 \
  X(RobotLinkLost, "robot_link_lost", "the robot link failed; the robot was stopped")              \
  X(EStop, "estop", "emergency stop: the robot was stopped and commands are blocked")              \
  X(RingDrop, "ring_drop", "a ring between stages was full; the newest message was dropped")       \
  X(CameraLost, "camera_lost",                                                                     \
    "a wrist camera vanished or went silent; its hand holds, the camera is reopened every second") \
  X(RobotState, "robot_state",                                                                     \
    "the robot's measured state failed a sanity check (non-finite, out of range or not "           \
    "following its command); the robot was stopped")                                               \
  X(SimLate, "sim_late",                                                                           \
    "a simulated device answered late (this machine ran it late; not a hardware fault); its "      \
    "last sample is kept")

namespace ace::app {

enum class AppFault : std::uint8_t {
#define ACE_APP_FAULT_ENUM(id, name, message) id,
  ACE_APP_FAULTS(ACE_APP_FAULT_ENUM)
#undef ACE_APP_FAULT_ENUM
      Count
};

const char* app_fault_name(AppFault f) noexcept;
const char* app_fault_message(AppFault f) noexcept;

class AppFaults {
 public:
  static constexpr std::uint32_t bit(AppFault f) noexcept {
    return std::uint32_t{1} << static_cast<unsigned>(f);
  }
  void raise(AppFault f) noexcept {
    const std::uint32_t before = active_.fetch_or(bit(f), std::memory_order_relaxed);
    latched_.fetch_or(bit(f), std::memory_order_relaxed);
    // One more occurrence when the bit goes from clear to set (raised each cycle while it lasts).
    if ((before & bit(f)) == 0) {
      counts_[static_cast<std::size_t>(f)].fetch_add(1, std::memory_order_relaxed);
    }
  }
  void clear(AppFault f) noexcept { active_.fetch_and(~bit(f), std::memory_order_relaxed); }
  void set(AppFault f, bool on) noexcept { on ? raise(f) : clear(f); }
  bool active(AppFault f) const noexcept { return (active_bits() & bit(f)) != 0; }
  bool latched(AppFault f) const noexcept { return (latched_bits() & bit(f)) != 0; }
  std::uint32_t active_bits() const noexcept { return active_.load(std::memory_order_relaxed); }
  std::uint32_t latched_bits() const noexcept { return latched_.load(std::memory_order_relaxed); }
  // How many times the fault began (clear to set) since the start.
  std::uint32_t count(AppFault f) const noexcept {
    return counts_[static_cast<std::size_t>(f)].load(std::memory_order_relaxed);
  }

 private:
  std::atomic<std::uint32_t> active_{0};
  std::atomic<std::uint32_t> latched_{0};
  std::array<std::atomic<std::uint32_t>, static_cast<std::size_t>(AppFault::Count)> counts_{};
};

// A fault that several sites report, each from its own thread (the wrist cameras): active while
// any site has it, so one camera's recovery never clears the other's loss. A site sets only its
// own bit; the fault bit follows the mask.
class FaultSiteMask {
 public:
  void set(AppFaults& faults, AppFault f, unsigned site, bool on) noexcept {
    const std::uint32_t b = std::uint32_t{1} << site;
    if (on) {
      sites_.fetch_or(b, std::memory_order_relaxed);
      faults.raise(f);
      return;
    }
    if ((sites_.fetch_and(~b, std::memory_order_relaxed) & ~b) != 0) return;  // another has it
    faults.clear(f);
    // Another site may have raised it between the two steps: it must stay on.
    if (sites_.load(std::memory_order_relaxed) != 0) faults.raise(f);
  }
  bool has(unsigned site) const noexcept {
    return (sites_.load(std::memory_order_relaxed) >> site & 1u) != 0;
  }

 private:
  std::atomic<std::uint32_t> sites_{0};
};

// Comma-separated names of the set bits ("none"), truncated to fit; allocation-free.
std::size_t format_app_faults(std::uint32_t bits, char* out, std::size_t size) noexcept;

}  // namespace ace::app
