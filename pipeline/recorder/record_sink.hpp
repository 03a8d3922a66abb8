#pragma once
// The producer half of the recorder: what the control loop (and camera threads) call every
// cycle. Each stream has its own SPSC ring with exactly one producer thread; an offer copies
// the record into the ring or, when the ring is full, drops it and counts the drop. Nothing
// here allocates, locks or waits.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

#include "firmware_like/spsc_ring.hpp"
#include "pipeline/recorder/records.hpp"
#include "pipeline/recorder/stream_counters.hpp"

namespace ace::recorder {

// Ring depths: 4 s of 1 kHz control, about half a second of 30 Hz frames (15 MB per camera).
constexpr std::size_t kControlRing = 4096;
constexpr std::size_t kExoRing = 1024;
constexpr std::size_t kHandRing = 256;
constexpr std::size_t kImageRing = 16;

enum class Stream : std::uint8_t { Control, Exo, Hand, Camera0 };
constexpr std::size_t kStreamCount = 3 + kMaxCameras;
constexpr std::size_t stream_index(Stream s) noexcept {
  return static_cast<std::size_t>(s);
}
constexpr std::size_t camera_stream(std::size_t camera) noexcept {
  return stream_index(Stream::Camera0) + camera;
}

class RecordSink {
 public:
  RecordSink();
  RecordSink(const RecordSink&) = delete;
  RecordSink& operator=(const RecordSink&) = delete;

  // Producer side. Each returns true when the record was queued; false when not recording
  // (not counted) or when the ring was full (counted as dropped).
  bool offer(const ControlRecord& r) noexcept;
  bool offer(const ExoRecord& r) noexcept;
  bool offer(const HandRecord& r) noexcept;
  bool offer_image(std::size_t camera, const ImageRecord& r) noexcept;

  bool recording() const noexcept { return recording_.load(std::memory_order_acquire); }
  // Set when the writer gave up (write error): recording has stopped, offers are ignored.
  bool failed() const noexcept { return failed_.load(std::memory_order_acquire); }
  StreamCounts counts(std::size_t stream) const noexcept { return counters_[stream].load(); }

  // ---- writer side ----
  using ControlRing = SpscRing<ControlRecord, kControlRing>;
  using ExoRing = SpscRing<ExoRecord, kExoRing>;
  using HandRing = SpscRing<HandRecord, kHandRing>;
  using ImageRing = SpscRing<ImageRecord, kImageRing>;
  ControlRing& control_ring() noexcept { return *control_; }
  ExoRing& exo_ring() noexcept { return *exo_; }
  HandRing& hand_ring() noexcept { return *hand_; }
  // nullptr for a camera that no episode has enabled yet.
  ImageRing* image_ring(std::size_t camera) noexcept { return images_[camera].get(); }
  StreamCounters& counters(std::size_t stream) noexcept { return counters_[stream]; }

  // Opens the gate for the enabled streams (bit i = stream i) after resetting their counters.
  // Allocates the ring of a camera enabled for the first time (about 15 MB each), so it is
  // called with the gate closed, from episode control, never from the control loop.
  void open(std::uint32_t enabled_streams);
  // Closes the gate and waits until no producer is inside an offer, so that after it returns
  // every accepted record is in a ring and no new one can arrive.
  void close() noexcept;
  void mark_failed() noexcept;
  void clear_failed() noexcept { failed_.store(false, std::memory_order_release); }

 private:
  template <class Ring, class Record>
  bool push(std::size_t stream, Ring* ring, const Record& r) noexcept;

  std::unique_ptr<ControlRing> control_;
  std::unique_ptr<ExoRing> exo_;
  std::unique_ptr<HandRing> hand_;
  std::unique_ptr<ImageRing> images_[kMaxCameras];
  StreamCounters counters_[kStreamCount];
  // Dekker-style gate between a producer and close(): both sides use sequentially consistent
  // operations on `recording_` and the stream's `busy_` flag.
  std::atomic<bool> busy_[kStreamCount] = {};
  std::atomic<std::uint32_t> enabled_{0};
  std::atomic<bool> recording_{false};
  std::atomic<bool> failed_{false};
};

}  // namespace ace::recorder
