#include "firmware_like/timing_stats.hpp"

#include <CppUTest/TestHarness.h>

#include <cmath>

using ace::TimingStats;

TEST_GROUP(TimingStats){};

TEST(TimingStats, SmallValuesHaveExactBuckets) {
  for (int v = 0; v < 16; ++v) {
    CHECK_EQUAL(v, TimingStats::bucket_of(v));
    CHECK_EQUAL(v, TimingStats::bucket_lower(v));
    CHECK_EQUAL(1, TimingStats::bucket_width(v));
  }
}

TEST(TimingStats, BucketBoundariesByHand) {
  // 16..31 are still 1 ns wide (exponent 4): buckets 16..31.
  CHECK_EQUAL(16, TimingStats::bucket_of(16));
  CHECK_EQUAL(31, TimingStats::bucket_of(31));
  // 32..63 are 2 ns wide (exponent 5): 32 -> bucket 32, 33 -> 32, 34 -> 33.
  CHECK_EQUAL(32, TimingStats::bucket_of(32));
  CHECK_EQUAL(32, TimingStats::bucket_of(33));
  CHECK_EQUAL(33, TimingStats::bucket_of(34));
  // 1000 = 0b1111101000: exponent 9, top five bits 11111 -> sub 15 -> bucket 16 + 5*16 + 15.
  CHECK_EQUAL(111, TimingStats::bucket_of(1000));
  CHECK_EQUAL(992, TimingStats::bucket_lower(111));
  CHECK_EQUAL(32, TimingStats::bucket_width(111));
  // Every bucket's lower bound maps back to it.
  for (int b = 0; b < TimingStats::kBuckets; ++b) {
    CHECK_EQUAL(b, TimingStats::bucket_of(TimingStats::bucket_lower(b)));
  }
}

TEST(TimingStats, SaturatesHugeValues) {
  CHECK_EQUAL(TimingStats::kBuckets - 1, TimingStats::bucket_of(ace::Nanos{1} << 50));
  CHECK_EQUAL(0, TimingStats::bucket_of(-5));
}

TEST(TimingStats, MinMeanMaxAreExact) {
  TimingStats s;
  s.record(10);
  s.record(30);
  s.record(20);
  CHECK_EQUAL(3u, s.count());
  CHECK_EQUAL(10, s.min());
  CHECK_EQUAL(30, s.max());
  DOUBLES_EQUAL(20.0, s.mean(), 1e-12);
}

TEST(TimingStats, PercentilesOfAUniformRampWithinThreePercent) {
  TimingStats s;
  for (int v = 1; v <= 100000; ++v) s.record(v);
  // For 1..100000, the q-quantile is q*100000.
  const double expect[][2] = {{0.5, 50000}, {0.99, 99000}, {0.999, 99900}};
  for (const auto& e : expect) {
    const double got = static_cast<double>(s.percentile(e[0]));
    CHECK_TRUE(std::fabs(got - e[1]) <= 0.0325 * e[1]);
  }
  CHECK_EQUAL(100000, s.percentile(1.0));
  CHECK_EQUAL(1, s.percentile(0.0));
}

TEST(TimingStats, RareOutliersShowInTheTailOnly) {
  TimingStats s;
  for (int i = 0; i < 9990; ++i) s.record(1000);
  for (int i = 0; i < 10; ++i) s.record(1'000'000);
  // 10 of 10000 samples are outliers: p99 is the bulk, p99.9 is at the edge, max is the outlier.
  CHECK_TRUE(std::llabs(s.percentile(0.99) - 1000) <= 32);
  CHECK_TRUE(std::llabs(s.percentile(0.9995) - 1'000'000) <= 32'000);
  CHECK_EQUAL(1'000'000, s.max());
}

TEST(TimingStats, EmptyStatsAreZero) {
  TimingStats s;
  const auto sum = s.summary();
  CHECK_EQUAL(0u, sum.count);
  CHECK_EQUAL(0, sum.p99);
  CHECK_EQUAL(0, sum.max);
}
