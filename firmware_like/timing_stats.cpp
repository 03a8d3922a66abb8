#include "firmware_like/timing_stats.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace ace {

int TimingStats::bucket_of(Nanos value) noexcept {
  if (value < kSub) return value < 0 ? 0 : static_cast<int>(value);
  const auto v = static_cast<std::uint64_t>(value);
  const int exponent = 63 - std::countl_zero(v);  // >= kSubBits
  if (exponent >= kMaxExponent) return kBuckets - 1;
  const int sub = static_cast<int>(v >> (exponent - kSubBits)) - kSub;
  return kSub + (exponent - kSubBits) * kSub + sub;
}

Nanos TimingStats::bucket_lower(int bucket) noexcept {
  if (bucket < kSub) return bucket;
  const int exponent = (bucket - kSub) / kSub + kSubBits;
  const int sub = (bucket - kSub) % kSub;
  return static_cast<Nanos>(kSub + sub) << (exponent - kSubBits);
}

Nanos TimingStats::bucket_width(int bucket) noexcept {
  if (bucket < kSub) return 1;
  const int exponent = (bucket - kSub) / kSub + kSubBits;
  return Nanos{1} << (exponent - kSubBits);
}

void TimingStats::record(Nanos value) noexcept {
  if (value < 0) value = 0;
  if (count_ == 0 || value < min_) min_ = value;
  if (value > max_) max_ = value;
  ++count_;
  sum_ += value;
  ++buckets_[static_cast<std::size_t>(bucket_of(value))];
}

double TimingStats::mean() const noexcept {
  return count_ ? static_cast<double>(sum_) / static_cast<double>(count_) : 0.0;
}

Nanos TimingStats::percentile(double q) const noexcept {
  if (count_ == 0) return 0;
  q = std::clamp(q, 0.0, 1.0);
  const auto rank = std::max<std::uint64_t>(
      1, static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_))));
  std::uint64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += buckets_[static_cast<std::size_t>(b)];
    if (seen >= rank) {
      const Nanos mid = bucket_lower(b) + bucket_width(b) / 2;
      return std::clamp(mid, min_, max_);
    }
  }
  return max_;
}

TimingSummary TimingStats::summary() const noexcept {
  return TimingSummary{count_, min(), mean(), percentile(0.5), percentile(0.99), percentile(0.999),
                       max_};
}

}  // namespace ace
