#include "pipeline/recorder/record_sink.hpp"

#include <thread>

namespace ace::recorder {

RecordSink::RecordSink()
    : control_(std::make_unique<ControlRing>()),
      exo_(std::make_unique<ExoRing>()),
      hand_(std::make_unique<HandRing>()) {}

template <class Ring, class Record>
bool RecordSink::push(std::size_t stream, Ring* ring, const Record& r) noexcept {
  busy_[stream].store(true, std::memory_order_seq_cst);
  const bool open = recording_.load(std::memory_order_seq_cst) &&
                    (enabled_.load(std::memory_order_relaxed) & (1u << stream)) != 0;
  bool queued = false;
  if (open) {
    StreamCounters& c = counters_[stream];
    c.offered.store(c.offered.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    queued = ring->try_push(r);
    if (!queued) {
      c.dropped.store(c.dropped.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
    }
  }
  busy_[stream].store(false, std::memory_order_release);
  return queued;
}

bool RecordSink::offer(const ControlRecord& r) noexcept {
  return push(stream_index(Stream::Control), control_.get(), r);
}
bool RecordSink::offer(const ExoRecord& r) noexcept {
  return push(stream_index(Stream::Exo), exo_.get(), r);
}
bool RecordSink::offer(const HandRecord& r) noexcept {
  return push(stream_index(Stream::Hand), hand_.get(), r);
}
bool RecordSink::offer_image(std::size_t camera, const ImageRecord& r) noexcept {
  if (camera >= kMaxCameras) return false;
  // The ring exists whenever the camera's stream is enabled; push() looks only then.
  return push(camera_stream(camera), images_[camera].get(), r);
}

void RecordSink::open(std::uint32_t enabled_streams) {
  for (std::size_t cam = 0; cam < kMaxCameras; ++cam) {
    if ((enabled_streams & (1u << camera_stream(cam))) != 0 && !images_[cam])
      images_[cam] = std::make_unique<ImageRing>();
  }
  for (auto& c : counters_) c.reset();
  enabled_.store(enabled_streams, std::memory_order_relaxed);
  recording_.store(true, std::memory_order_seq_cst);
}

void RecordSink::close() noexcept {
  recording_.store(false, std::memory_order_seq_cst);
  for (auto& busy : busy_) {
    while (busy.load(std::memory_order_seq_cst)) std::this_thread::yield();
  }
}

void RecordSink::mark_failed() noexcept {
  failed_.store(true, std::memory_order_release);
  recording_.store(false, std::memory_order_seq_cst);
}

}  // namespace ace::recorder
