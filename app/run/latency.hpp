#pragma once
// Latency telemetry in constant memory: per channel a log-linear histogram (the buckets of
// TimingStats) and a time series that halves its resolution whenever it fills, so a run of
// any length keeps its whole history in a fixed array. One thread records each channel;
// write() runs after the loops stopped.

#include <array>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <string>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "firmware_like/timing_stats.hpp"

namespace ace::app {

class LatencySeries {
 public:
  static constexpr int kPoints = 1024;
  struct Point {
    std::uint64_t count = 0;
    Nanos sum = 0;
    Nanos max = 0;
  };

  void record(Nanos t, Nanos value) noexcept;
  Nanos origin() const noexcept { return origin_; }
  Nanos width() const noexcept { return width_; }
  int size() const noexcept { return used_; }
  const Point& point(int i) const noexcept { return points_[static_cast<std::size_t>(i)]; }

 private:
  void compact() noexcept;

  std::array<Point, kPoints> points_{};
  Nanos origin_ = 0;
  Nanos width_ = 10 * kNanosPerMilli;
  int used_ = 0;
  bool started_ = false;
};

class LatencyChannel {
 public:
  void record(Nanos t, Nanos value) noexcept {
    if (value < 0) value = 0;
    stats_.record(value);
    ++buckets_[static_cast<std::size_t>(TimingStats::bucket_of(value))];
    series_.record(t, value);
    newest_.store(value, std::memory_order_relaxed);
    if (value > peak_.load(std::memory_order_relaxed))
      peak_.store(value, std::memory_order_relaxed);
  }
  // Live figures for one observer thread (the status line's): the newest value, and the
  // largest since the last take_peak(). A sample racing take_peak() may land in either period;
  // both are only shown, never acted on.
  Nanos newest() const noexcept { return newest_.load(std::memory_order_relaxed); }
  Nanos take_peak() noexcept { return peak_.exchange(0, std::memory_order_relaxed); }
  const TimingStats& stats() const noexcept { return stats_; }
  const LatencySeries& series() const noexcept { return series_; }
  std::uint64_t bucket(int i) const noexcept { return buckets_[static_cast<std::size_t>(i)]; }

 private:
  TimingStats stats_;
  std::array<std::uint64_t, TimingStats::kBuckets> buckets_{};
  LatencySeries series_;
  std::atomic<Nanos> newest_{0};
  std::atomic<Nanos> peak_{0};
};

// The pipeline's latency channels. Stage channels time one stage's work; the end-to-end
// ones run from a capture stamp to the moment the command left for the robot.
enum class Latency : std::uint8_t {
  exo_read,                // request sent -> encoder reply complete (both arms)
  exo_fk,                  // FK of one arm
  mapping,                 // mode mapper, both arms
  ik,                      // IK of one arm
  command,                 // safety chain + backend send, one arm
  encoder_to_command,      // encoder reply -> robot command sent
  hand_left,               // left camera frame -> keypoints and retargeted joints
  hand_right,              // the same for the right camera (each camera has its own thread)
  camera_to_hand_command,  // camera capture -> hand or gripper command sent
  Count
};

const char* latency_name(Latency l) noexcept;

class LatencyTelemetry {
 public:
  LatencyChannel& operator[](Latency l) noexcept { return channels_[static_cast<std::size_t>(l)]; }
  const LatencyChannel& operator[](Latency l) const noexcept {
    return channels_[static_cast<std::size_t>(l)];
  }

  // Writes every channel: summary, histogram and time-series lines (docs/run.md, format).
  // `extra` adds summary lines for timing kept elsewhere (loop period error).
  struct Extra {
    const char* name;
    const TimingStats* stats;
  };
  Status write(const std::string& path, const std::string& header, const Extra* extra,
               int extra_count) const;

 private:
  std::array<LatencyChannel, static_cast<std::size_t>(Latency::Count)> channels_{};
};

}  // namespace ace::app
