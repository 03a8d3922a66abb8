#pragma once
// Turns the palm detector's raw outputs into palm detections (TensorsToDetections and weighted
// non-max suppression with the options of palm_detection_cpu.pbtxt).
//
// Coordinates are normalised to the 192x192 model input; remove_letterbox() maps them to the
// original image. Every buffer is a fixed member: decode() allocates nothing.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "pipeline/hand/palm_anchors.hpp"

namespace ace::hand {

inline constexpr int kPalmKeypoints = 7;
inline constexpr std::size_t kPalmValuesPerAnchor = 18;  // box (x, y, w, h) + 7 x (x, y)

struct PalmDetection {
  float xmin = 0;
  float ymin = 0;
  float width = 0;
  float height = 0;
  float score = 0;
  std::array<float, 2 * kPalmKeypoints> keypoints{};  // x0, y0, x1, y1, ...
};

struct PalmDecoderOptions {
  float min_score = 0.5f;
  float iou_threshold = 0.3f;
};

class PalmDecoder {
 public:
  static constexpr std::size_t kMaxDetections = 16;

  explicit PalmDecoder(PalmDecoderOptions options = {}) : options_(options) {}
  void set_options(PalmDecoderOptions options) { options_ = options; }

  // regressors: 2016 x 18 values, scores: 2016 logits. Returns the number of detections,
  // best first; 0 when the spans have the wrong size.
  std::size_t decode(std::span<const float> regressors, std::span<const float> scores);

  std::span<const PalmDetection> detections() const { return {out_.data(), out_count_}; }

 private:
  PalmDecoderOptions options_;
  std::array<PalmDetection, kPalmAnchorCount> candidates_{};
  std::array<std::uint16_t, kPalmAnchorCount> order_{};
  std::array<std::uint8_t, kPalmAnchorCount> used_{};
  std::array<PalmDetection, kMaxDetections> out_{};
  std::size_t out_count_ = 0;
};

// Intersection over union of two boxes; 0 when either is empty.
float box_iou(const PalmDetection& a, const PalmDetection& b);

// The logistic function with MediaPipe's clipping of the logit to [-100, 100].
float clipped_sigmoid(float logit);

// Letterbox padding as fractions of the model input: left/right and top/bottom bands.
struct Letterbox {
  float pad_x = 0;
  float pad_y = 0;
};

// Padding that fits a width x height image into a square model input, keeping its aspect.
Letterbox square_letterbox(int width, int height);

// Maps a detection from the letterboxed input to coordinates normalised to the image.
void remove_letterbox(const Letterbox& lb, PalmDetection& d);

}  // namespace ace::hand
