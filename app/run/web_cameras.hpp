#pragma once
// The console's wrist-camera view: for each exoskeleton arm with a hand stage, the newest tracked
// frame (subsampled by the vision loop, at most kPreviewInterval apart, through a latest-value
// channel) compressed to JPEG with its 21 landmarks, or that the hand is scripted. JPEG
// compression runs here, on the console server's thread (the channels' one reader), at most
// once per interval whatever the number of clients; each state message carries the newest.

#include <array>
#include <memory>
#include <string>

#include "app/run/messages.hpp"
#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"

namespace ace::app {

class Pipeline;

class WebCameras {
 public:
  static constexpr Nanos kPreviewInterval = 200 * kNanosPerMilli;  // at most 5 frames a second
  static constexpr int kJpegQuality = 70;

  // After pipeline.build(), before start().
  void attach(Pipeline& pipeline);
  // Appends `"cameras":[...]` to a JSON object being written.
  void append_json(std::string& out);

 private:
  struct Camera {
    bool present = false;  // this arm has a hand stage
    std::string source;    // "video", "camera" or "scripted"
    PreviewChannel* channel = nullptr;
    std::string json;  // the newest frame's fields, built when it was compressed
  };
  void compress(Camera& camera);

  std::array<Camera, 2> cameras_{};  // by exoskeleton arm
  std::unique_ptr<CameraPreview> preview_;
  Nanos last_compressed_ = 0;
};

}  // namespace ace::app
