#pragma once
// Dropped-frame accounting from a source's frame counter: a jump from n to n+k means k-1
// frames were lost. The counter is 32-bit and may wrap; a counter that goes backwards (driver
// restart) starts a new run without counting drops.

#include <cstdint>

namespace ace::camera {

class SequenceTracker {
 public:
  void reset() noexcept {
    have_last_ = false;
    total_ = 0;
  }

  // Returns the frames lost just before `sequence`.
  std::uint32_t observe(std::uint32_t sequence) noexcept {
    std::uint32_t lost = 0;
    if (have_last_) {
      const std::uint32_t step = sequence - last_;  // modulo 2^32: wrap-safe
      // Steps beyond half the range are a restart of the counter, not 2^31 lost frames.
      if (step != 0 && step < 0x80000000u) lost = step - 1;
    }
    last_ = sequence;
    have_last_ = true;
    total_ += lost;
    return lost;
  }

  std::uint64_t total() const noexcept { return total_; }

 private:
  std::uint32_t last_ = 0;
  bool have_last_ = false;
  std::uint64_t total_ = 0;
};

}  // namespace ace::camera
