#include "pipeline/hand/hand_tracker.hpp"

#include <cmath>

#include "firmware_like/data_path.hpp"
#include "pipeline/hand/hand_roi.hpp"
#include "pipeline/hand/int8_ranges.hpp"
#include "pipeline/hand/model_digests.hpp"
#include "pipeline/hand/roi_warp.hpp"

namespace ace::hand {
namespace {

Status check_input(const Interpreter& it, int size, const std::string& file) {
  const auto& t = it.input_tensor(0);
  const std::vector<int> want = {1, size, size, 3};
  if (it.input_count() != 1 || t.shape != want) {
    return Status::error(file + ": expected one input of shape [1," + std::to_string(size) + "," +
                         std::to_string(size) + ",3]");
  }
  return Status::ok();
}

Status find(const Interpreter& it, const char* name, std::size_t size, const std::string& file,
            int& index) {
  index = it.find_output(name);
  if (index < 0) return Status::error(file + ": no output called " + name);
  if (it.output(static_cast<std::size_t>(index)).size() != size) {
    return Status::error(file + ": output " + name + " has " +
                         std::to_string(it.output(static_cast<std::size_t>(index)).size()) +
                         " values, expected " + std::to_string(size));
  }
  return Status::ok();
}

Status check_finite_outputs(const Interpreter& it, const std::string& file) {
  for (std::size_t o = 0; o < it.output_count(); ++o) {
    for (float v : it.output(o)) {
      if (!std::isfinite(v)) {
        return Status::error(file + ": output " + std::to_string(o) +
                             " is not finite on a blank frame; the model file is damaged");
      }
    }
  }
  return Status::ok();
}

}  // namespace

Status HandTracker::configure(const std::string& model_dir, ModelVariant variant, HandSide side,
                              HandTrackerOptions options) {
  configured_ = false;
  tracking_ = false;
  if (!(options.min_detection >= 0 && options.min_detection <= 1) ||
      !(options.min_tracking >= 0 && options.min_tracking <= 1)) {
    return Status::error("hand tracker: confidences must lie in [0, 1]");
  }
  const auto suffix = [](ModelVariant v) {
    return v == ModelVariant::kFull ? "_full.tflite" : "_lite.tflite";
  };
  const std::string dir = resolve_model_dir(model_dir);
  const std::string palm_file =
      dir + "/palm_detection" + suffix(options.detector.value_or(variant));
  const std::string lm_file = dir + "/hand_landmark" + suffix(variant);
  if (options.verify_model_digests) {
    for (const std::string* file : {&palm_file, &lm_file}) {
      if (Status s = check_model_digest(*file); !s) return std::move(s).context("hand tracker");
    }
  }
  InterpreterOptions io;
  io.threads = options.threads;
  if (Status s = palm_.load(palm_file, io); !s) return std::move(s).context("hand tracker");
  io.precision = options.precision;
  if (options.precision == Precision::kInt8) {
    if (!options.verify_model_digests) {
      return Status::error(
          "hand tracker: int8 runs only the verified stock models (its activation ranges are "
          "calibrated for them); use fp32 with custom models");
    }
    io.int8_ranges = stock_int8_ranges(variant);
    if (io.int8_ranges.empty()) {
      return Status::error("hand tracker: " + lm_file + ": no int8 calibration for this model");
    }
  }
  if (Status s = landmark_.load(lm_file, io); !s) return std::move(s).context("hand tracker");
  Status checks[] = {
      check_input(palm_, kPalmInputSize, palm_file),
      check_input(landmark_, kLandmarkInputSize, lm_file),
      find(palm_, "Identity", kPalmAnchorCount * kPalmValuesPerAnchor, palm_file, palm_regressors_),
      find(palm_, "Identity_1", kPalmAnchorCount, palm_file, palm_scores_),
      find(landmark_, "Identity", 3 * kHandLandmarks, lm_file, lm_screen_),
      find(landmark_, "Identity_1", 1, lm_file, lm_presence_),
      find(landmark_, "Identity_2", 1, lm_file, lm_handedness_),
      find(landmark_, "Identity_3", 3 * kHandLandmarks, lm_file, lm_world_),
  };
  for (Status& s : checks) {
    if (!s) return std::move(s).context("hand tracker");
  }
  // XNNPACK's first invoke of a runtime is far slower than the rest (it touches every buffer
  // and packs weights lazily); run both models once here so the first camera frame is not.
  for (Interpreter* it : {&palm_, &landmark_}) {
    for (float& v : it->input()) v = 0.0f;
    if (it->invoke() != InvokeStatus::kOk) {
      return Status::error("hand tracker: inference failed on the warm-up run");
    }
  }
  // A model with damaged weights (NaN in its fp16 tables) still runs, and then reports a hand
  // with full confidence at garbage positions: every output must be finite on the blank frame.
  if (Status s = check_finite_outputs(palm_, palm_file); !s)
    return std::move(s).context("hand tracker");
  if (Status s = check_finite_outputs(landmark_, lm_file); !s) {
    return std::move(s).context("hand tracker");
  }
  // Nor may it see a hand in a blank frame (the other face of damaged weights: a constant hand
  // reported with full confidence).
  const float blank_presence = landmark_.output(static_cast<std::size_t>(lm_presence_))[0];
  if (!(blank_presence < 0.5f)) {
    return Status::error("hand tracker: " + lm_file + ": reports a hand (presence " +
                         std::to_string(blank_presence) +
                         ") in a blank frame; the model file is damaged");
  }
  decoder_.set_options(PalmDecoderOptions{options.min_detection, 0.3f});
  side_ = side;
  options_ = options;
  configured_ = true;
  return Status::ok();
}

bool HandTracker::detect(const RgbImageView& image, HandResult& result) {
  result.ran_detection = true;
  const RotatedRect whole = whole_image_square(image.width, image.height);
  if (!warp_to_tensor(image, whole, kPalmInputSize, Border::kZero, palm_.input())) return false;
  if (palm_.invoke() != InvokeStatus::kOk) return false;
  const auto regressors = palm_.output(static_cast<std::size_t>(palm_regressors_));
  const auto scores = palm_.output(static_cast<std::size_t>(palm_scores_));
  if (decoder_.decode(regressors, scores) == 0) return true;
  PalmDetection best = decoder_.detections()[0];
  remove_letterbox(square_letterbox(image.width, image.height), best);
  result.palm_score = best.score;
  next_roi_ = roi_from_palm(best, image.width, image.height);
  return true;
}

bool HandTracker::process(const RgbImageView& image, Nanos capture_stamp, HandResult& result) {
  result = HandResult{};
  result.capture_stamp = capture_stamp;
  if (!configured_ || !image.valid()) return false;
  if (!tracking_) {
    if (!detect(image, result)) return false;
    if (result.palm_score == 0) return true;
    if (options_.split_detection) {
      tracking_ = true;  // the landmark model confirms the palm on the next frame
      return true;
    }
  }
  const RotatedRect roi = next_roi_;
  if (!warp_to_tensor(image, roi, kLandmarkInputSize, Border::kReplicate, landmark_.input())) {
    return false;
  }
  if (landmark_.invoke() != InvokeStatus::kOk) {
    tracking_ = false;
    return false;
  }
  result.roi = roi;
  result.presence = landmark_.output(static_cast<std::size_t>(lm_presence_))[0];
  result.handedness = landmark_.output(static_cast<std::size_t>(lm_handedness_))[0];
  if (!(result.presence >= options_.min_tracking)) {
    tracking_ = false;
    return true;
  }
  result.hand_present = true;
  project_landmarks(landmark_.output(static_cast<std::size_t>(lm_screen_)), roi, result.image);
  rotate_world_landmarks(landmark_.output(static_cast<std::size_t>(lm_world_)), roi.rotation,
                         result.world);
  for (std::size_t i = 0; i < kHandLandmarks; ++i) {
    xy_[2 * i] = result.image[i].x;
    xy_[2 * i + 1] = result.image[i].y;
  }
  next_roi_ = roi_from_landmarks(xy_);
  tracking_ = true;
  // Without mirroring MediaPipe's label is the opposite of the physical side.
  const HandLabel physical_label = side_ == HandSide::kRight ? HandLabel::kRight : HandLabel::kLeft;
  const HandLabel wanted =
      options_.mirrored_image
          ? physical_label
          : (physical_label == HandLabel::kRight ? HandLabel::kLeft : HandLabel::kRight);
  result.side_matches = label_from_handedness(result.handedness) == wanted;
  result.wrist_valid = wrist_frame_keypoints(result.world, side_, result.wrist);
  return true;
}

}  // namespace ace::hand
