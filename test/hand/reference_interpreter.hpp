#pragma once
// A slow, obviously-correct interpreter for the operators of the hand models: plain loops
// written from the TFLite operator definitions, double accumulation, no shared code with the
// XNNPACK path except the parsed model. Tests compare the XNNPACK outputs against it.

#include <string>
#include <vector>

#include "pipeline/hand/tflite_model.hpp"

namespace ace::hand::test {

class ReferenceInterpreter {
 public:
  explicit ReferenceInterpreter(const tflite::Model& model);

  std::vector<float>& input(std::size_t i) { return values_[model_.inputs().at(i)]; }
  const std::vector<float>& value(int tensor) const {
    return values_[static_cast<std::size_t>(tensor)];
  }
  const std::vector<float>& output(std::size_t i) const { return value(model_.outputs().at(i)); }

  // Runs every operator in order; false (with a message) for an operator it does not know.
  bool run(std::string& error);

 private:
  const tflite::Model& model_;
  std::vector<std::vector<float>> values_;
};

}  // namespace ace::hand::test
