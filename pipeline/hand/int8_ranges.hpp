#pragma once
// Activation ranges of the stock landmark models for int8 inference (Precision::kInt8).
//
// int8_ranges.cpp is generated, not written: the fp32 tracker plays the reference video and the
// landmark model's every activation is recorded on the even frames' ROIs (min and max over
// them); the odd frames stay unseen for the accuracy figures. Regenerate after a model change:
//   build/bench/bench_hand_pipeline --write-int8-ranges pipeline/hand/int8_ranges.cpp

#include <span>

#include "pipeline/hand/hand_tracker.hpp"
#include "pipeline/hand/precision.hpp"

namespace ace::hand {

std::span<const TensorRange> stock_int8_ranges(ModelVariant variant);

}  // namespace ace::hand
