// libFuzzer target: the TFLite reader and the operator shape checks on arbitrary bytes.
// Seeds: small valid models written by test/hand/tiny_model.cpp, plus a few broken variants.

#include <cstddef>
#include <cstdint>
#include <span>

#include "pipeline/hand/op_check.hpp"
#include "pipeline/hand/tflite_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ace::hand::tflite::Model model;
  if (model.parse(std::span<const std::uint8_t>(data, size))) {
    (void)ace::hand::check_model(model);
  }
  return 0;
}
