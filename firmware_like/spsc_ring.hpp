#pragma once
// Lock-free single-producer single-consumer ring with compile-time capacity.
//
// One thread may call try_push, one other thread try_pop. Each index lives on its own cache
// line, and each side keeps a private cached copy of the other side's index (also on its own
// line), so in the common case a push or pop touches no line the other core is writing.
// Only acquire/release ordering is used. A full ring drops the new item and counts it: a
// producer in a fixed-rate loop must never wait for its consumer.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "firmware_like/cache_line.hpp"

namespace ace {

template <class T, std::size_t Capacity>
class SpscRing {
  static_assert(std::is_trivially_copyable_v<T>, "ring elements are copied bytewise");
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0,
                "capacity must be a power of two (indices wrap by masking)");

 public:
  static constexpr std::size_t capacity() noexcept { return Capacity; }

  // Producer side. Returns false (and counts a drop) when the ring is full.
  bool try_push(const T& item) noexcept {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_cache_ == Capacity) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head - tail_cache_ == Capacity) {
        dropped_.store(dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
        return false;
      }
    }
    slots_[head & kMask] = item;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side. Returns false when the ring is empty.
  bool try_pop(T& out) noexcept {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_cache_) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail == head_cache_) return false;
    }
    out = slots_[tail & kMask];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Items a consumer would see now; exact only when called from one of the two sides.
  std::size_t size_approx() const noexcept {
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    const std::size_t head = head_.load(std::memory_order_acquire);
    return head - tail;
  }

  // Items rejected because the ring was full. Written by the producer; readable anywhere.
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  // Items accepted so far.
  std::uint64_t pushed() const noexcept { return head_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::size_t kMask = Capacity - 1;

  // Producer-owned.
  alignas(kCacheLine) std::atomic<std::size_t> head_{0};
  alignas(kCacheLine) std::size_t tail_cache_ = 0;
  std::atomic<std::uint64_t> dropped_{0};
  // Consumer-owned.
  alignas(kCacheLine) std::atomic<std::size_t> tail_{0};
  alignas(kCacheLine) std::size_t head_cache_ = 0;
  // The slots start on their own line and the trailing pad keeps whatever follows the ring in
  // memory off the last slot's line.
  alignas(kCacheLine) std::array<T, Capacity> slots_{};
  [[maybe_unused]] char pad_after_[kCacheLine] = {};
};

}  // namespace ace
