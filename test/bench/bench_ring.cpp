// Bench `ring`: throughput and round-trip latency of ace::SpscRing across two threads, with
// boost::lockfree::spsc_queue measured in the same run on the same element type.

#include <boost/lockfree/spsc_queue.hpp>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

#include "firmware_like/clock.hpp"
#include "firmware_like/message.hpp"
#include "firmware_like/rt_setup.hpp"
#include "firmware_like/spsc_ring.hpp"
#include "test/bench/bench_json.hpp"

namespace {

using Item = ace::MessageHeader;  // 16 bytes: what every stage message starts with
constexpr std::size_t kCapacity = 1024;

struct AceQueue {
  ace::SpscRing<Item, kCapacity> ring;
  bool push(const Item& v) { return ring.try_push(v); }
  bool pop(Item& v) { return ring.try_pop(v); }
};
struct BoostQueue {
  boost::lockfree::spsc_queue<Item, boost::lockfree::capacity<kCapacity>> q;
  bool push(const Item& v) { return q.push(v); }
  bool pop(Item& v) { return q.pop(v); }
};

void pin(int cpu) {
  (void)ace::rt::set_cpu_affinity(cpu % static_cast<int>(std::thread::hardware_concurrency()));
}

template <class Queue>
double throughput_items_per_s(std::uint64_t items) {
  auto* q = new Queue();  // set-up, outside the measured part
  std::atomic<bool> go{false};
  std::uint64_t checksum = 0;
  std::thread consumer([&] {
    pin(0);
    while (!go.load(std::memory_order_acquire)) {
    }
    Item v{};
    for (std::uint64_t n = 0; n < items;) {
      if (q->pop(v)) {
        checksum += v.seq;
        ++n;
      }
    }
  });
  pin(1);
  const ace::Nanos t0 = ace::monotonic_now();
  go.store(true, std::memory_order_release);
  for (std::uint64_t i = 0; i < items;) {
    if (q->push(Item{static_cast<ace::Nanos>(i), i})) ++i;
  }
  consumer.join();
  const ace::Nanos t1 = ace::monotonic_now();
  delete q;
  if (checksum != items * (items - 1) / 2) {
    std::fprintf(stderr, "ring bench: lost or corrupted items\n");
    std::exit(1);
  }
  return static_cast<double>(items) / (static_cast<double>(t1 - t0) * 1e-9);
}

template <class Queue>
double round_trip_ns(std::uint64_t trips) {
  auto* ping = new Queue();
  auto* pong = new Queue();
  std::thread echo([&] {
    pin(0);
    Item v{};
    for (std::uint64_t n = 0; n < trips;) {
      if (ping->pop(v)) {
        while (!pong->push(v)) {
        }
        ++n;
      }
    }
  });
  pin(1);
  const ace::Nanos t0 = ace::monotonic_now();
  Item back{};
  for (std::uint64_t i = 0; i < trips; ++i) {
    while (!ping->push(Item{0, i})) {
    }
    while (!pong->pop(back)) {
    }
  }
  const ace::Nanos t1 = ace::monotonic_now();
  echo.join();
  delete ping;
  delete pong;
  return static_cast<double>(t1 - t0) / static_cast<double>(trips);
}

}  // namespace

int main() {
  const bool quick = std::getenv("ACE_BENCH_QUICK") != nullptr;
  const std::uint64_t items = quick ? 2'000'000 : 20'000'000;
  const std::uint64_t trips = quick ? 100'000 : 1'000'000;
  const int rounds = quick ? 3 : 7;
  std::vector<double> ace_tp, boost_tp, ace_rtt, boost_rtt;
  // Alternate the two implementations so that machine noise hits both alike, and swap which
  // goes first every round: the second of a pair runs on warm caches and settled clocks.
  for (int r = 0; r < rounds; ++r) {
    const bool ace_first = r % 2 == 0;
    if (ace_first) ace_tp.push_back(throughput_items_per_s<AceQueue>(items));
    boost_tp.push_back(throughput_items_per_s<BoostQueue>(items));
    if (!ace_first) ace_tp.push_back(throughput_items_per_s<AceQueue>(items));
    if (ace_first) ace_rtt.push_back(round_trip_ns<AceQueue>(trips));
    boost_rtt.push_back(round_trip_ns<BoostQueue>(trips));
    if (!ace_first) ace_rtt.push_back(round_trip_ns<AceQueue>(trips));
  }
  const double tp = ace::bench::median(ace_tp), tp_b = ace::bench::median(boost_tp);
  const double rtt = ace::bench::median(ace_rtt), rtt_b = ace::bench::median(boost_rtt);
  ace::bench::emit("ring", "throughput_items_per_s", tp, "items/s", tp_b, tp / tp_b);
  ace::bench::emit("ring", "rtt_ns", rtt, "ns", rtt_b, rtt / rtt_b);
  ace::bench::emit("ring", "throughput_ratio_vs_boost", tp / tp_b, "ratio");
  ace::bench::emit("ring", "rtt_ratio_vs_boost", rtt / rtt_b, "ratio");
  return 0;
}
