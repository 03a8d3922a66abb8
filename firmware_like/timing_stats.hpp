#pragma once
// Constant-memory timing statistics: count, min, mean, max and a log-scale histogram from which
// p50/p99/p99.9 are read to within about 3%. Recording is O(1), allocation-free and lock-free;
// one thread records, others read only after it stops (or from a published snapshot).

#include <array>
#include <cstdint>

#include "firmware_like/clock.hpp"

namespace ace {

struct TimingSummary {
  std::uint64_t count = 0;
  Nanos min = 0;
  double mean = 0.0;
  Nanos p50 = 0;
  Nanos p99 = 0;
  Nanos p999 = 0;
  Nanos max = 0;
};

class TimingStats {
 public:
  // 16 linear buckets per power of two: bucket width is at most 1/16 of its lower bound, and
  // the midpoint estimate is within 1/32 (~3%) of any value in the bucket.
  static constexpr int kSubBits = 4;
  static constexpr int kSub = 1 << kSubBits;
  static constexpr int kMaxExponent = 40;  // 2^40 ns ≈ 18 minutes; larger values saturate
  static constexpr int kBuckets = kSub + (kMaxExponent - kSubBits) * kSub;

  // Negative samples are recorded as 0.
  void record(Nanos value) noexcept;
  void reset() noexcept { *this = TimingStats(); }

  std::uint64_t count() const noexcept { return count_; }
  Nanos min() const noexcept { return count_ ? min_ : 0; }
  Nanos max() const noexcept { return max_; }
  double mean() const noexcept;
  // q in [0, 1]: the smallest recorded value v with at least q of the samples <= v, estimated
  // at its bucket's midpoint and clamped to [min, max].
  Nanos percentile(double q) const noexcept;
  TimingSummary summary() const noexcept;

  static int bucket_of(Nanos value) noexcept;
  static Nanos bucket_lower(int bucket) noexcept;
  static Nanos bucket_width(int bucket) noexcept;

 private:
  std::uint64_t count_ = 0;
  Nanos sum_ = 0;
  Nanos min_ = 0;
  Nanos max_ = 0;
  std::array<std::uint64_t, kBuckets> buckets_{};
};

}  // namespace ace
