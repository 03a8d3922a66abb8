#include "firmware_like/latest_value.hpp"

#include <CppUTest/TestHarness.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>

namespace {
struct Wide {
  std::array<std::uint64_t, 16> words;  // 128 bytes: spans two cache lines
};
Wide filled(std::uint64_t v) {
  Wide w{};
  w.words.fill(v);
  return w;
}
}  // namespace

TEST_GROUP(LatestValue){};

TEST(LatestValue, NothingToReadBeforeTheFirstWrite) {
  ace::LatestValue<int> channel;
  int out = 7;
  CHECK_FALSE(channel.read_new(out));
  CHECK_EQUAL(7, out);
  CHECK_FALSE(channel.has_read());
}

TEST(LatestValue, ReaderGetsOnlyTheNewestValueOnce) {
  ace::LatestValue<int> channel;
  channel.write(1);
  channel.write(2);
  channel.write(3);
  int out = 0;
  CHECK_TRUE(channel.read_new(out));
  CHECK_EQUAL(3, out);
  CHECK_FALSE(channel.read_new(out));  // nothing newer
  CHECK_EQUAL(3, channel.last_read());
  channel.write(4);
  CHECK_TRUE(channel.read_new(out));
  CHECK_EQUAL(4, out);
  CHECK_EQUAL(4u, channel.writes());
}

TEST(LatestValue, AlternatingWritesAndReadsNeverRepeatOrLose) {
  ace::LatestValue<int> channel;
  for (int i = 0; i < 100; ++i) {
    channel.write(i);
    int out = -1;
    CHECK_TRUE(channel.read_new(out));
    CHECK_EQUAL(i, out);
  }
}

TEST(LatestValue, ConcurrentReadsAreNeverTornAndNeverGoBackwards) {
  ace::LatestValue<Wide> channel;
  constexpr std::uint64_t kWrites = 2'000'000;
  std::atomic<bool> done{false};
  std::atomic<bool> torn{false};
  std::atomic<bool> backwards{false};
  std::uint64_t reads = 0;
  std::thread reader([&] {
    std::uint64_t last = 0;
    Wide w{};
    while (!done.load(std::memory_order_acquire)) {
      if (!channel.read_new(w)) continue;
      ++reads;
      for (auto word : w.words) {
        if (word != w.words[0]) torn = true;
      }
      if (w.words[0] < last) backwards = true;
      last = w.words[0];
    }
  });
  for (std::uint64_t i = 1; i <= kWrites; ++i) channel.write(filled(i));
  done.store(true, std::memory_order_release);
  reader.join();
  CHECK_FALSE(torn.load());
  CHECK_FALSE(backwards.load());
  CHECK_TRUE(reads > 0);
  // The final value is always there to be read.
  Wide w{};
  if (channel.read_new(w)) CHECK_EQUAL(kWrites, w.words[0]);
  CHECK_EQUAL(kWrites, channel.last_read().words[0]);
}
