#pragma once
// One hand per camera, tracked as MediaPipe Hands does it with max_num_hands = 1:
// - no hand being tracked: palm detection on the whole (letterboxed) frame, the best palm's
//   rotated ROI, then the landmark model;
// - a hand tracked: the ROI comes from the previous frame's landmarks and only the landmark
//   model runs; when its presence score drops below min_tracking, tracking is lost and the
//   next frame runs palm detection again.
// - with split_detection, a frame that finds a palm stops there: its ROI is tracked from the
//   next frame on.
//
// configure() loads both models and allocates everything; process() allocates nothing.

#include <optional>
#include <string>

#include "firmware_like/clock.hpp"
#include "firmware_like/status.hpp"
#include "pipeline/hand/hand_landmarks.hpp"
#include "pipeline/hand/image_view.hpp"
#include "pipeline/hand/interpreter.hpp"
#include "pipeline/hand/palm_decoder.hpp"
#include "pipeline/hand/precision.hpp"
#include "pipeline/hand/wrist_frame.hpp"

namespace ace::hand {

enum class ModelVariant : std::uint8_t { kFull, kLite };

struct HandTrackerOptions {
  // ACE's detector settings (min_detection_confidence / min_tracking_confidence 0.8).
  float min_detection = 0.8f;
  float min_tracking = 0.8f;
  // False: an ordinary camera image, in which MediaPipe (assuming a selfie view) labels a
  // right hand "Left". True: the image is mirrored, and labels equal the physical side.
  bool mirrored_image = false;
  int threads = 1;
  // The stock model files are checked against their verified SHA-256 at load; false admits a
  // model of one's own (the finite-output check on a blank frame still applies).
  bool verify_model_digests = true;
  // The landmark model's arithmetic (palm detection stays fp32). kInt8 needs the stock models
  // (its activation ranges are calibrated for them); kFp16 fails configure where this XNNPACK
  // and CPU cannot run it. Measured trade-offs: docs/hand-tracking.md, "Precision".
  Precision precision = Precision::kFp32;
  // The palm detector's model; unset: the landmark model's variant. The lite detector with the
  // full landmark model shortens the frames that run detection (docs/hand-tracking.md).
  std::optional<ModelVariant> detector;
  // True: no frame runs both models. A frame that finds a palm returns without landmarks and
  // the next frame runs the landmark model in that palm's ROI, as a tracked frame does in the
  // previous frame's ROI. It bounds every frame by the slower model alone (under contention the
  // detection frame is what overruns the camera's period) at the cost of one frame's delay when
  // the hand is found again (docs/hand-tracking.md, "Detection frames").
  bool split_detection = false;
};

struct HandResult {
  Nanos capture_stamp = 0;
  bool hand_present = false;  // the landmark model's presence passed min_tracking
  bool side_matches = false;  // present and labelled as the configured side
  bool ran_detection = false;
  float palm_score = 0;  // best palm this frame (0 when detection did not run or found none)
  float presence = 0;    // landmark model's hand flag
  float handedness = 0;  // model output: probability of MediaPipe's "Left" label
  RotatedRect roi;       // the ROI the landmarks were computed in
  HandPoints image{};    // pixels of the input image; z in the same scale
  HandPoints world{};    // metres, hand-centred, camera-aligned axes
  HandPoints wrist{};    // wrist frame and operator-to-MANO rotation (metres)
  bool wrist_valid = false;
};

class HandTracker {
 public:
  Status configure(const std::string& model_dir, ModelVariant variant, HandSide side,
                   HandTrackerOptions options = {});

  // Allocation-free. Returns false only when the image is invalid or inference failed
  // (the result then says no hand).
  bool process(const RgbImageView& image, Nanos capture_stamp, HandResult& result);

  // Forgets the tracked hand: the next frame runs palm detection.
  void reset() { tracking_ = false; }
  bool tracking() const { return tracking_; }

 private:
  bool detect(const RgbImageView& image, HandResult& result);

  Interpreter palm_;
  Interpreter landmark_;
  PalmDecoder decoder_;
  HandSide side_ = HandSide::kRight;
  HandTrackerOptions options_;
  int palm_regressors_ = -1, palm_scores_ = -1;
  int lm_screen_ = -1, lm_presence_ = -1, lm_handedness_ = -1, lm_world_ = -1;
  bool configured_ = false;
  bool tracking_ = false;
  RotatedRect next_roi_;
  std::array<float, 2 * kHandLandmarks> xy_{};
};

}  // namespace ace::hand
