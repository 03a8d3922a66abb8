#pragma once
// The fault word: one named bit per fault condition, each with a one-line message.
// Bits are raised and cleared from any thread without locks; a latched copy remembers every
// bit raised since the last reset so that a short fault still shows in the summary.
//
// To add a fault: append one X(...) line to ACE_FAULTS. Names are stable identifiers used in
// logs and recordings; messages say what happened and what the system did about it.

#include <atomic>
#include <cstddef>
#include <cstdint>

#define ACE_FAULTS(X)                                                                             \
  X(LoopOverrun, "loop_overrun",                                                                  \
    "a cycle ran past its next deadline; the schedule skipped the missed periods")                \
  X(RingOverflow, "ring_overflow", "a ring between stages was full; the newest item was dropped") \
  X(EStop, "estop", "emergency stop requested; robot commands are blocked until reset")

namespace ace {

enum class Fault : std::uint8_t {
#define ACE_FAULT_ENUM(id, name, message) id,
  ACE_FAULTS(ACE_FAULT_ENUM)
#undef ACE_FAULT_ENUM
      Count
};

static_assert(static_cast<int>(Fault::Count) <= 64, "the fault word holds 64 bits");

struct FaultInfo {
  const char* name;
  const char* message;
};

const FaultInfo& fault_info(Fault f) noexcept;
constexpr std::uint64_t fault_bit(Fault f) noexcept {
  return std::uint64_t{1} << static_cast<unsigned>(f);
}

class FaultWord {
 public:
  void raise(Fault f) noexcept {
    active_.fetch_or(fault_bit(f), std::memory_order_relaxed);
    latched_.fetch_or(fault_bit(f), std::memory_order_relaxed);
  }
  void clear(Fault f) noexcept { active_.fetch_and(~fault_bit(f), std::memory_order_relaxed); }
  void set(Fault f, bool on) noexcept { on ? raise(f) : clear(f); }
  bool active(Fault f) const noexcept { return (active_bits() & fault_bit(f)) != 0; }
  bool latched(Fault f) const noexcept { return (latched_bits() & fault_bit(f)) != 0; }
  bool any_active() const noexcept { return active_bits() != 0; }
  std::uint64_t active_bits() const noexcept { return active_.load(std::memory_order_relaxed); }
  std::uint64_t latched_bits() const noexcept { return latched_.load(std::memory_order_relaxed); }
  // Clears the latched record of bits that are no longer active.
  void reset_latched() noexcept { latched_.store(active_bits(), std::memory_order_relaxed); }

 private:
  std::atomic<std::uint64_t> active_{0};
  std::atomic<std::uint64_t> latched_{0};
};

// Writes the names of the set bits, comma-separated ("none" when empty), NUL-terminated and
// truncated to fit. Returns the length written. Allocation-free: usable from a status line.
std::size_t format_fault_names(std::uint64_t bits, char* out, std::size_t size) noexcept;
// Writes one line per set bit: "name: message\n". Returns the length written.
std::size_t format_fault_messages(std::uint64_t bits, char* out, std::size_t size) noexcept;
// Looks a fault up by its name; returns false when there is none.
bool fault_from_name(const char* name, Fault& out) noexcept;

}  // namespace ace
