#pragma once
// The camera of `ace run --video`: a thread of its own decodes the video (OpenCV through
// hal/camera's FileSource, at the video's native rate, looping at the end) into a ring of
// frames preallocated at configure(); the vision loop takes the newest frame without waiting.
//
// Decoding allocates inside OpenCV and FFmpeg on every frame, so it cannot run inside one of
// the executive's loops, whose steps are counted by allocations_after_start and must stay at
// zero. The feeder thread plays the part of a camera driver's capture thread: it is outside
// that count by design, and the only thing it shares with the loop is the ring below, which
// neither side allocates in, locks or blocks on.
//
// The ring is single-producer single-consumer. The consumer keeps the slot it took until its
// next take, so the producer fills at most capacity - 1 other slots; when those are full the
// new frame is dropped (counted), as a camera drops frames nobody reads.
//
// For `ace run --record` the feeder also keeps, beside each slot, a copy of the frame scaled to
// the recording size in the recorder's own record type (frame_scaler.hpp): the scaling costs a
// few milliseconds, which this thread can spend and the vision loop cannot. The loop then only
// copies that record into the recorder's ring. Frames are scaled only while an episode records.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "pipeline/hand/image_view.hpp"
#include "pipeline/recorder/record_sink.hpp"

namespace ace::app {

struct VideoFeederConfig {
  std::string path;      // a video file or a folder of images
  int capacity = 4;      // ring slots, >= 2
  int max_width = 1920;  // the ring's slots hold frames up to this size
  int max_height = 1080;
  double folder_fps = 30.0;  // playback rate of an image folder
  // Recording: a copy of each frame scaled to record_width x record_height (at most
  // recorder::kMaxImageWidth x kMaxImageHeight) while `record_sink` records; 0 x 0: none.
  int record_width = 0;
  int record_height = 0;
  const recorder::RecordSink* record_sink = nullptr;
};

struct VideoFrame {
  hand::RgbImageView rgb;
  Nanos capture = 0;  // CLOCK_MONOTONIC when the frame was decoded (its "capture")
  std::uint32_t sequence = 0;
  // The scaled copy, stamped with the capture time; null when the frame was decoded while no
  // episode recorded. Valid as long as `rgb`.
  const recorder::ImageRecord* record = nullptr;
};

struct VideoFeederCounters {
  std::uint64_t offered = 0;     // frames decoded
  std::uint64_t written = 0;     // of which entered the ring
  std::uint64_t dropped = 0;     // of which found the ring full
  std::uint64_t superseded = 0;  // written but replaced by a newer one before the loop took it
  std::uint64_t loops = 0;       // times the video started again (from its frame count)
  bool failed = false;           // decoding stopped on an error
};

class VideoFeeder {
 public:
  VideoFeeder();
  ~VideoFeeder();
  VideoFeeder(const VideoFeeder&) = delete;
  VideoFeeder& operator=(const VideoFeeder&) = delete;

  // Opens the video, checks its frame size against the ring's, allocates the ring.
  Status configure(const VideoFeederConfig& config);
  // Starts the decoding thread; it plays the video from its first frame once anchor() was
  // called. stop() joins it.
  Status start();
  void stop() noexcept;
  // Vision loop, once: the time the first frame is due, so frames land a little before the
  // vision loop's cycles start instead of beating against them (with equal rates and a phase
  // near zero, jitter would hand the loop two frames in one cycle and none in the next).
  void anchor(Nanos first_frame_due) noexcept {
    anchor_.store(first_frame_due, std::memory_order_relaxed);
    anchored_.store(true, std::memory_order_release);
  }

  // Vision loop: the newest frame not taken yet; older ones are skipped. The view stays valid
  // until the next call. Allocation-free, wait-free.
  bool take_newest(VideoFrame& out) noexcept;

  VideoFeederCounters counters() const noexcept;
  int width() const noexcept { return width_; }
  int height() const noexcept { return height_; }
  double native_period_s() const noexcept { return period_s_; }

 private:
  struct Source;
  void run() noexcept;

  std::unique_ptr<Source> source_;
  std::vector<std::uint8_t> storage_;
  std::vector<VideoFrame> slots_;
  std::vector<std::unique_ptr<recorder::ImageRecord>> records_;  // one per slot, when recording
  int record_width_ = 0, record_height_ = 0;
  const recorder::RecordSink* record_sink_ = nullptr;
  std::size_t slot_bytes_ = 0;
  int width_ = 0, height_ = 0;
  double period_s_ = 0;
  long frame_count_ = 0;
  std::thread thread_;
  std::atomic<bool> running_{false};
  alignas(64) std::atomic<std::uint64_t> head_{0};  // frames written (producer)
  alignas(64) std::atomic<std::uint64_t> tail_{0};  // frames consumed (consumer)
  std::atomic<std::uint64_t> offered_{0}, dropped_{0}, superseded_{0};
  std::atomic<bool> failed_{false};
  std::atomic<Nanos> anchor_{0};
  std::atomic<bool> anchored_{false};
};

}  // namespace ace::app
