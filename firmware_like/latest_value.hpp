#pragma once
// Single-slot latest-value channel (triple buffer) for state where only the newest value
// matters, such as hand keypoints flowing from the vision stage to the control loop.
//
// Wait-free on both sides: the writer and the reader each own one of three slots and swap it
// with the shared middle slot in one atomic exchange, so a read never sees a half-written value,
// never retries and never blocks the writer. One writer thread, one reader thread.

#include <array>
#include <atomic>
#include <cstdint>
#include <type_traits>

#include "firmware_like/cache_line.hpp"

namespace ace {

template <class T>
class LatestValue {
  static_assert(std::is_trivially_copyable_v<T>, "values are copied bytewise");

 public:
  // Writer side: publishes a new value, replacing any the reader has not taken yet.
  void write(const T& value) noexcept {
    slots_[write_index_].value = value;
    const std::uint8_t previous = middle_.exchange(static_cast<std::uint8_t>(write_index_ | kFresh),
                                                   std::memory_order_acq_rel);
    write_index_ = previous & kIndexMask;
    ++writes_;
  }

  // Reader side: when a value newer than the last one read exists, copies it to `out` and
  // returns true; otherwise leaves `out` untouched and returns false.
  bool read_new(T& out) noexcept {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t previous = middle_.exchange(read_index_, std::memory_order_acq_rel);
    read_index_ = previous & kIndexMask;
    out = slots_[read_index_].value;
    has_read_ = true;
    return true;
  }

  // Reader side: the value returned by the last successful read_new (default-constructed T
  // before the first one).
  const T& last_read() const noexcept { return slots_[read_index_].value; }
  bool has_read() const noexcept { return has_read_; }

  // Writer side: how many values were written.
  std::uint64_t writes() const noexcept { return writes_; }

 private:
  static constexpr std::uint8_t kIndexMask = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;

  struct alignas(kCacheLine) Slot {
    T value{};
  };
  std::array<Slot, 3> slots_{};
  alignas(kCacheLine) std::atomic<std::uint8_t> middle_{1};
  // Writer-owned.
  alignas(kCacheLine) std::uint8_t write_index_ = 0;
  std::uint64_t writes_ = 0;
  // Reader-owned.
  alignas(kCacheLine) std::uint8_t read_index_ = 2;
  bool has_read_ = false;
};

}  // namespace ace
