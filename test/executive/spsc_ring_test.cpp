#include "firmware_like/spsc_ring.hpp"

#include <CppUTest/TestHarness.h>

#include <atomic>
#include <cstdint>
#include <thread>

namespace {
struct Item {
  std::uint64_t seq;
  std::uint64_t check;  // seq * a constant: a torn or stale slot would break the relation
};
constexpr std::uint64_t kMul = 0x9E3779B97F4A7C15ull;
}  // namespace

TEST_GROUP(SpscRing){};

TEST(SpscRing, StartsEmpty) {
  ace::SpscRing<int, 4> ring;
  int out = -1;
  CHECK_FALSE(ring.try_pop(out));
  CHECK_EQUAL(-1, out);
  CHECK_EQUAL(0u, ring.size_approx());
}

TEST(SpscRing, KeepsFifoOrder) {
  ace::SpscRing<int, 8> ring;
  for (int i = 0; i < 5; ++i) CHECK_TRUE(ring.try_push(i));
  for (int i = 0; i < 5; ++i) {
    int out = -1;
    CHECK_TRUE(ring.try_pop(out));
    CHECK_EQUAL(i, out);
  }
}

TEST(SpscRing, FullRingDropsTheNewItemAndCountsIt) {
  ace::SpscRing<int, 4> ring;
  for (int i = 0; i < 4; ++i) CHECK_TRUE(ring.try_push(i));
  CHECK_FALSE(ring.try_push(99));
  CHECK_FALSE(ring.try_push(100));
  CHECK_EQUAL(2u, ring.dropped());
  CHECK_EQUAL(4u, ring.size_approx());
  int out = -1;
  CHECK_TRUE(ring.try_pop(out));
  CHECK_EQUAL(0, out);  // the oldest survives, the rejected ones never appear
  CHECK_TRUE(ring.try_push(4));
  for (int expect = 1; expect <= 4; ++expect) {
    CHECK_TRUE(ring.try_pop(out));
    CHECK_EQUAL(expect, out);
  }
  CHECK_FALSE(ring.try_pop(out));
}

TEST(SpscRing, WrapsAroundManyTimes) {
  ace::SpscRing<std::uint32_t, 4> ring;
  std::uint32_t next_in = 0, next_out = 0;
  for (int round = 0; round < 1000; ++round) {
    const int n = 1 + round % 4;
    for (int k = 0; k < n; ++k) CHECK_TRUE(ring.try_push(next_in++));
    for (int k = 0; k < n; ++k) {
      std::uint32_t out = 0;
      CHECK_TRUE(ring.try_pop(out));
      CHECK_EQUAL(next_out, out);
      ++next_out;
    }
  }
  CHECK_EQUAL(0u, ring.dropped());
  CHECK_EQUAL(next_in, ring.pushed());
}

TEST(SpscRing, IndicesLiveOnSeparateCacheLines) {
  // Two indices sharing a line would make every push invalidate the consumer's line.
  CHECK_TRUE(alignof(ace::SpscRing<int, 4>) >= ace::kCacheLine);
  CHECK_TRUE(sizeof(ace::SpscRing<int, 4>) >= 6 * ace::kCacheLine);
}

TEST(SpscRing, TwoThreadsTenMillionItemsNoneLostOrderKept) {
  constexpr std::uint64_t kItems = 10'000'000;
  static ace::SpscRing<Item, 1024> ring;  // static: too large to be comfortable on the stack
  std::atomic<bool> consumer_ok{true};
  std::uint64_t received = 0;
  std::thread consumer([&] {
    std::uint64_t expect = 0;
    Item item{};
    while (expect < kItems) {
      if (!ring.try_pop(item)) {
        std::this_thread::yield();  // a loaded machine may have descheduled the producer
        continue;
      }
      if (item.seq != expect || item.check != item.seq * kMul) {
        consumer_ok = false;
        break;
      }
      ++expect;
    }
    received = expect;
  });
  for (std::uint64_t i = 0; i < kItems;) {
    // Retrying on full keeps every item: the test checks the ring, not the drop policy.
    if (ring.try_push(Item{i, i * kMul})) {
      ++i;
    } else {
      std::this_thread::yield();
    }
    if (!consumer_ok.load(std::memory_order_relaxed)) break;
  }
  consumer.join();
  CHECK_TRUE(consumer_ok.load());
  CHECK_EQUAL(kItems, received);
}
