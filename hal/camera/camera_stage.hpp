#pragma once
// A camera as a pipeline stage: configure() opens and negotiates (and sets up the conversion),
// activate() starts streaming, and each step() polls without blocking, keeps only the newest
// frame (older ready ones are skipped, so latency never builds up), converts it when asked, and
// updates the named fault bits. Consumers in the same loop read frame() after step(); other
// threads read the CameraStatus it publishes to a latest-value channel.
//
// step() is allocation-free with the V4L2 backend and YUYV (or no) conversion. MJPEG decoding
// and the file source allocate inside their decoders: run them on a vision thread, never the
// control loop.

#include <cstdint>

#include "firmware_like/latest_value.hpp"
#include "firmware_like/stage.hpp"
#include "hal/camera/camera_faults.hpp"
#include "hal/camera/camera_source.hpp"
#include "hal/camera/frame_converter.hpp"

namespace ace::camera {

struct CameraStageOptions {
  PixelFormat output = PixelFormat::Unknown;  // Rgb24 or Bgr24 to convert; Unknown: raw frames
  Nanos stale_after = 200 * kNanosPerMilli;   // no frame for this long raises camera_stale
  // Take every ready frame and keep the newest (live cameras: latency never builds up). Off:
  // one frame per step (a file played as fast as possible, where every frame counts).
  bool drain = true;
};

// A summary small enough to copy across threads every step.
struct CameraStatus {
  Nanos last_stamp = 0;  // capture time of the newest frame (CLOCK_MONOTONIC)
  std::uint32_t last_sequence = 0;
  std::uint64_t frames = 0;         // frames handed out
  std::uint64_t skipped = 0;        // ready frames replaced by a newer one in the same step
  std::uint64_t dropped_total = 0;  // frames the source lost (sequence gaps), since activate
  std::uint64_t lost_events = 0;    // times the device vanished
  std::uint32_t faults = 0;         // active CameraFault bits
  std::uint32_t latched = 0;        // every bit raised since activate
  bool end_of_stream = false;       // a file source has played to its end
};

class CameraStage final : public Stage {
 public:
  CameraStage(CameraSource& source, CameraConfig config, CameraStageOptions options = {});

  const char* name() const noexcept override { return "camera"; }
  Status configure() override;
  Status activate() override;
  void step(const CycleInfo& cycle) noexcept override;
  void deactivate() noexcept override;
  void shutdown() noexcept override;

  // True when the last step() produced a new frame; frame() views it until the next step().
  bool fresh() const noexcept { return fresh_; }
  const Frame& frame() const noexcept { return frame_; }
  const CameraStatus& status() const noexcept { return status_; }
  bool fault(CameraFault f) const noexcept { return (status_.faults & camera_fault_bit(f)) != 0; }
  // Optional: receives status() at the end of every step.
  void publish_to(LatestValue<CameraStatus>* channel) noexcept { channel_ = channel; }

 private:
  void set_fault(CameraFault f, bool on) noexcept;

  CameraSource& source_;
  CameraConfig config_;
  CameraStageOptions options_;
  FrameConverter converter_;
  bool convert_ = false;
  Frame raw_;
  Frame frame_;
  bool fresh_ = false;
  bool was_lost_ = false;
  Nanos last_frame_time_ = 0;  // when the newest frame was taken (step time)
  CameraStatus status_;
  LatestValue<CameraStatus>* channel_ = nullptr;
};

}  // namespace ace::camera
