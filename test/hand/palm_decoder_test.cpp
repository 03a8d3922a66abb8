// Palm decoding and weighted NMS on constructed tensors. Each expectation is worked out from
// the decoding rule: value / 192 + anchor centre for x, y and keypoints, value / 192 for w, h;
// score = sigmoid(clamp(logit, -100, 100)); overlapping boxes (IoU > 0.3) merge into their
// score-weighted mean.

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "firmware_like/alloc_guard.hpp"
#include "pipeline/hand/palm_decoder.hpp"

#include <CppUTest/TestHarness.h>

using namespace ace::hand;

namespace {

struct Tensors {
  std::vector<float> regressors = std::vector<float>(kPalmAnchorCount * kPalmValuesPerAnchor, 0);
  std::vector<float> scores = std::vector<float>(kPalmAnchorCount, -10.0f);

  // A box of w x h (in 192-pixel units) offset by (dx, dy) from anchor `row`, keypoint k at
  // (dx + k, dy - k).
  void set(std::size_t row, float logit, float dx, float dy, float w, float h) {
    scores[row] = logit;
    float* r = regressors.data() + row * kPalmValuesPerAnchor;
    r[0] = dx;
    r[1] = dy;
    r[2] = w;
    r[3] = h;
    for (int k = 0; k < kPalmKeypoints; ++k) {
      r[4 + 2 * k] = dx + static_cast<float>(k);
      r[5 + 2 * k] = dy - static_cast<float>(k);
    }
  }
};

double sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

}  // namespace

TEST_GROUP(PalmDecoder) {
  std::unique_ptr<PalmDecoder> decoder;
  void setup() override {
    decoder = std::make_unique<PalmDecoder>();
  }
};

TEST(PalmDecoder, SigmoidIsClipped) {
  DOUBLES_EQUAL(0.5, clipped_sigmoid(0), 1e-7);
  DOUBLES_EQUAL(sigmoid(2), clipped_sigmoid(2), 1e-7);
  DOUBLES_EQUAL(1.0, clipped_sigmoid(1e6f), 1e-7);
  // exp(100) overflows float, so the clipped low end is exactly 0 (as in MediaPipe's float
  // code), never NaN.
  DOUBLES_EQUAL(0.0, clipped_sigmoid(-1e6f), 1e-38);
  DOUBLES_EQUAL(sigmoid(-50), clipped_sigmoid(-50), 1e-25);
}

TEST(PalmDecoder, OneBoxDecodesAgainstItsAnchor) {
  Tensors t;
  // Row 1152 is the first anchor of the 12 map: centre (1/24, 1/24).
  t.set(1152, 2.0f, 9.6f, -19.2f, 38.4f, 57.6f);
  LONGS_EQUAL(1, decoder->decode(t.regressors, t.scores));
  const PalmDetection& d = decoder->detections()[0];
  const double cx = 1.0 / 24 + 0.05, cy = 1.0 / 24 - 0.1;
  DOUBLES_EQUAL(sigmoid(2), d.score, 1e-6);
  DOUBLES_EQUAL(0.2, d.width, 1e-6);
  DOUBLES_EQUAL(0.3, d.height, 1e-6);
  DOUBLES_EQUAL(cx - 0.1, d.xmin, 1e-6);
  DOUBLES_EQUAL(cy - 0.15, d.ymin, 1e-6);
  for (int k = 0; k < kPalmKeypoints; ++k) {
    DOUBLES_EQUAL(cx + k / 192.0, d.keypoints[2 * k], 1e-6);
    DOUBLES_EQUAL(cy - k / 192.0, d.keypoints[2 * k + 1], 1e-6);
  }
}

TEST(PalmDecoder, ScoresBelowTheThresholdAreDropped) {
  Tensors t;
  t.set(100, -0.1f, 0, 0, 20, 20);  // sigmoid 0.475 < 0.5
  LONGS_EQUAL(0, decoder->decode(t.regressors, t.scores));
  decoder->set_options({0.4f, 0.3f});
  LONGS_EQUAL(1, decoder->decode(t.regressors, t.scores));
}

TEST(PalmDecoder, OverlappingBoxesMergeIntoTheirWeightedMean) {
  Tensors t;
  // Rows 0 and 1 share the anchor (1/48, 1/48). Boxes 0.2 x 0.2 at x offsets 0 and 0.02:
  // IoU = 0.18 * 0.2 / (2 * 0.04 - 0.036) = 0.818 > 0.3.
  t.set(0, 3.0f, 0.0f, 0.0f, 38.4f, 38.4f);
  t.set(1, 1.0f, 3.84f, 0.0f, 38.4f, 38.4f);
  // A far-away box (row 2015, anchor (23/24, 23/24)) stays separate.
  t.set(2015, 0.5f, 0.0f, 0.0f, 19.2f, 19.2f);
  LONGS_EQUAL(2, decoder->decode(t.regressors, t.scores));
  const PalmDetection& merged = decoder->detections()[0];
  const double s0 = sigmoid(3), s1 = sigmoid(1);
  const double a = 1.0 / 48;
  DOUBLES_EQUAL(s0, merged.score, 1e-6);  // the best score, not the mean
  const double xmin = (s0 * (a - 0.1) + s1 * (a + 0.02 - 0.1)) / (s0 + s1);
  DOUBLES_EQUAL(xmin, merged.xmin, 1e-6);
  DOUBLES_EQUAL(a - 0.1, merged.ymin, 1e-6);
  DOUBLES_EQUAL(0.2, merged.width, 1e-6);
  DOUBLES_EQUAL(0.2, merged.height, 1e-6);
  const double kx0 = (s0 * a + s1 * (a + 0.02)) / (s0 + s1);
  DOUBLES_EQUAL(kx0, merged.keypoints[0], 1e-6);
  DOUBLES_EQUAL(kx0 + 6 / 192.0, merged.keypoints[12], 1e-6);

  const PalmDetection& other = decoder->detections()[1];
  DOUBLES_EQUAL(sigmoid(0.5), other.score, 1e-6);
  DOUBLES_EQUAL(23.0 / 24 - 0.05, other.xmin, 1e-6);
  DOUBLES_EQUAL(0.1, other.width, 1e-6);
}

TEST(PalmDecoder, BarelyOverlappingBoxesStaySeparate) {
  Tensors t;
  // Same anchor, x offset 0.12 on 0.2 boxes: IoU = 0.08 * 0.2 / (0.08 - 0.016) = 0.25 < 0.3.
  t.set(0, 3.0f, 0.0f, 0.0f, 38.4f, 38.4f);
  t.set(1, 1.0f, 23.04f, 0.0f, 38.4f, 38.4f);
  LONGS_EQUAL(2, decoder->decode(t.regressors, t.scores));
  DOUBLES_EQUAL(0.2, decoder->detections()[0].width, 1e-6);
  DOUBLES_EQUAL(1.0 / 48 - 0.1, decoder->detections()[0].xmin, 1e-6);
  DOUBLES_EQUAL(1.0 / 48 + 0.12 - 0.1, decoder->detections()[1].xmin, 1e-6);
}

TEST(PalmDecoder, IouOfKnownBoxes) {
  PalmDetection a, b;
  a.xmin = 0, a.ymin = 0, a.width = 2, a.height = 2;
  b.xmin = 1, b.ymin = 1, b.width = 2, b.height = 2;
  DOUBLES_EQUAL(1.0 / 7.0, box_iou(a, b), 1e-6);
  DOUBLES_EQUAL(1.0, box_iou(a, a), 1e-6);
  b.xmin = 5;
  DOUBLES_EQUAL(0.0, box_iou(a, b), 1e-9);
  b = a;
  b.width = 0;
  DOUBLES_EQUAL(0.0, box_iou(a, b), 1e-9);
}

TEST(PalmDecoder, BadInputIsRejectedOrSkipped) {
  Tensors t;
  t.set(5, 5.0f, 0, 0, 20, 20);
  LONGS_EQUAL(0, decoder->decode(std::span<const float>(t.regressors).first(100), t.scores));
  LONGS_EQUAL(0, decoder->decode(t.regressors, std::span<const float>(t.scores).first(10)));
  t.regressors[5 * kPalmValuesPerAnchor] = std::numeric_limits<float>::quiet_NaN();
  LONGS_EQUAL(0, decoder->decode(t.regressors, t.scores));
  t.scores[7] = std::numeric_limits<float>::quiet_NaN();
  LONGS_EQUAL(0, decoder->decode(t.regressors, t.scores));
}

TEST(PalmDecoder, EveryAnchorAboveThresholdStillDecodesWithoutAllocating) {
  Tensors t;
  for (std::size_t i = 0; i < kPalmAnchorCount; ++i) t.set(i, 1.0f, 0, 0, 10, 10);
  const ace::alloc::Scope scope;
  const std::size_t n = decoder->decode(t.regressors, t.scores);
  LONGS_EQUAL(0, scope.allocations());
  CHECK(n > 0);
  CHECK(n <= PalmDecoder::kMaxDetections);
}

TEST(PalmDecoder, LetterboxOf1280x720) {
  const Letterbox lb = square_letterbox(1280, 720);
  DOUBLES_EQUAL(0.0, lb.pad_x, 1e-9);
  DOUBLES_EQUAL((1.0 - 720.0 / 1280.0) / 2, lb.pad_y, 1e-7);  // 0.21875
  PalmDetection d;
  d.xmin = 0.25f;
  d.ymin = 0.21875f;
  d.width = 0.5f;
  d.height = 0.28125f;  // half of the image band 0.5625
  d.keypoints[0] = 0.5f;
  d.keypoints[1] = 0.78125f;
  remove_letterbox(lb, d);
  DOUBLES_EQUAL(0.25, d.xmin, 1e-6);
  DOUBLES_EQUAL(0.0, d.ymin, 1e-6);
  DOUBLES_EQUAL(0.5, d.width, 1e-6);
  DOUBLES_EQUAL(0.5, d.height, 1e-6);
  DOUBLES_EQUAL(0.5, d.keypoints[0], 1e-6);
  DOUBLES_EQUAL(1.0, d.keypoints[1], 1e-6);
  const Letterbox tall = square_letterbox(300, 600);
  DOUBLES_EQUAL(0.25, tall.pad_x, 1e-7);
  DOUBLES_EQUAL(0.0, tall.pad_y, 1e-9);
}
