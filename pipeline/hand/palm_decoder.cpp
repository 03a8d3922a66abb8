#include "pipeline/hand/palm_decoder.hpp"

#include <algorithm>
#include <cmath>

namespace ace::hand {
namespace {

constexpr float kInputScale = 192.0f;  // x/y/w/h_scale of the calculator options

}  // namespace

float clipped_sigmoid(float logit) {
  const float x = std::clamp(logit, -100.0f, 100.0f);
  return 1.0f / (1.0f + std::exp(-x));
}

float box_iou(const PalmDetection& a, const PalmDetection& b) {
  const float ix0 = std::max(a.xmin, b.xmin);
  const float iy0 = std::max(a.ymin, b.ymin);
  const float ix1 = std::min(a.xmin + a.width, b.xmin + b.width);
  const float iy1 = std::min(a.ymin + a.height, b.ymin + b.height);
  if (a.width <= 0 || a.height <= 0 || b.width <= 0 || b.height <= 0) return 0;
  if (ix1 <= ix0 || iy1 <= iy0) return 0;
  const float inter = (ix1 - ix0) * (iy1 - iy0);
  const float uni = a.width * a.height + b.width * b.height - inter;
  return uni > 0 ? inter / uni : 0;
}

std::size_t PalmDecoder::decode(std::span<const float> regressors, std::span<const float> scores) {
  out_count_ = 0;
  if (regressors.size() != kPalmAnchorCount * kPalmValuesPerAnchor ||
      scores.size() != kPalmAnchorCount) {
    return 0;
  }
  const PalmAnchors& anchors = palm_anchors();
  std::size_t n = 0;
  for (std::size_t i = 0; i < kPalmAnchorCount; ++i) {
    const float score = clipped_sigmoid(scores[i]);
    if (!(score >= options_.min_score)) continue;
    const float* r = regressors.data() + i * kPalmValuesPerAnchor;
    const AnchorCentre a = anchors[i];
    PalmDetection& d = candidates_[n];
    // reverse_output_order: x before y; anchors are 1x1 so w/h need no anchor scaling.
    const float x = r[0] / kInputScale + a.x;
    const float y = r[1] / kInputScale + a.y;
    const float w = r[2] / kInputScale;
    const float h = r[3] / kInputScale;
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(w) || !std::isfinite(h)) continue;
    d.xmin = x - w / 2;
    d.ymin = y - h / 2;
    d.width = w;
    d.height = h;
    d.score = score;
    for (int k = 0; k < kPalmKeypoints; ++k) {
      d.keypoints[2 * k] = r[4 + 2 * k] / kInputScale + a.x;
      d.keypoints[2 * k + 1] = r[5 + 2 * k] / kInputScale + a.y;
    }
    order_[n] = static_cast<std::uint16_t>(n);
    used_[n] = 0;
    ++n;
  }
  // std::sort with an index tie-break: stable like MediaPipe's order, and (unlike
  // std::stable_sort) it never allocates a scratch buffer.
  std::sort(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(n),
            [this](std::uint16_t a, std::uint16_t b) {
              const float sa = candidates_[a].score;
              const float sb = candidates_[b].score;
              return sa > sb || (sa == sb && a < b);
            });
  // Weighted NMS: each kept detection is the score-weighted mean of the boxes and keypoints
  // that overlap it by more than the threshold (itself included); its score stays the best one.
  for (std::size_t oi = 0; oi < n && out_count_ < kMaxDetections; ++oi) {
    const std::uint16_t top = order_[oi];
    if (used_[top] != 0) continue;
    const PalmDetection& best = candidates_[top];
    float total = 0;
    float xmin = 0, ymin = 0, xmax = 0, ymax = 0;
    std::array<float, 2 * kPalmKeypoints> kp{};
    for (std::size_t oj = oi; oj < n; ++oj) {
      const std::uint16_t j = order_[oj];
      if (used_[j] != 0) continue;
      const PalmDetection& c = candidates_[j];
      if (j != top && !(box_iou(best, c) > options_.iou_threshold)) continue;
      used_[j] = 1;
      total += c.score;
      xmin += c.score * c.xmin;
      ymin += c.score * c.ymin;
      xmax += c.score * (c.xmin + c.width);
      ymax += c.score * (c.ymin + c.height);
      for (std::size_t k = 0; k < kp.size(); ++k) kp[k] += c.score * c.keypoints[k];
    }
    PalmDetection& o = out_[out_count_++];
    o.score = best.score;
    o.xmin = xmin / total;
    o.ymin = ymin / total;
    o.width = xmax / total - o.xmin;
    o.height = ymax / total - o.ymin;
    for (std::size_t k = 0; k < kp.size(); ++k) o.keypoints[k] = kp[k] / total;
  }
  return out_count_;
}

Letterbox square_letterbox(int width, int height) {
  Letterbox lb;
  if (width <= 0 || height <= 0) return lb;
  const float aspect = static_cast<float>(height) / static_cast<float>(width);
  if (aspect < 1) {
    lb.pad_y = (1 - aspect) / 2;
  } else {
    lb.pad_x = (1 - 1 / aspect) / 2;
  }
  return lb;
}

void remove_letterbox(const Letterbox& lb, PalmDetection& d) {
  const float sx = 1 - 2 * lb.pad_x;
  const float sy = 1 - 2 * lb.pad_y;
  d.xmin = (d.xmin - lb.pad_x) / sx;
  d.ymin = (d.ymin - lb.pad_y) / sy;
  d.width /= sx;
  d.height /= sy;
  for (int k = 0; k < kPalmKeypoints; ++k) {
    d.keypoints[2 * k] = (d.keypoints[2 * k] - lb.pad_x) / sx;
    d.keypoints[2 * k + 1] = (d.keypoints[2 * k + 1] - lb.pad_y) / sy;
  }
}

}  // namespace ace::hand
