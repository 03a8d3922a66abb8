#pragma once
// A small TFLite model written by hand that uses every operator type of the hand models once
// (PAD, PRELU, DEPTHWISE_CONV_2D, ADD, MAX_POOL_2D, RESIZE_BILINEAR, CONV_2D with asymmetric
// SAME padding and without bias, MEAN, FULLY_CONNECTED, LOGISTIC, RESHAPE, CONCATENATION):
//
//   input [1,4,4,2] -PAD(C 2->4)-> PRELU -> DEPTHWISE 3x3 SAME -+-> ADD(RELU) -> MAX_POOL 2x2/2
//                                        '--------------------'
//   -> RESIZE_BILINEAR 4x4 (half pixel) -> CONV_2D 3x3/2 SAME -> MEAN(H,W) -> FC -> LOGISTIC
//                                       '-> CONV_2D 1x1 no bias (RELU6)
//   the two convolutions, reshaped to [1,4,3] and [1,16,3], are concatenated to [1,20,3].
//
// Outputs: "prob" [1,5] and "concat" [1,20,3]. Weights are fixed pseudo-random numbers.

#include <cstdint>
#include <vector>

namespace ace::hand::test {

std::vector<std::uint8_t> build_op_zoo_model();

}  // namespace ace::hand::test
