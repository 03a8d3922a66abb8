// The committed seed corpus of test/fuzz/tflite_model_fuzz.cpp must be what the test model
// builders produce. ACE_WRITE_FUZZ_SEEDS=1 build/test/hand -g FuzzSeeds rewrites the files.

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "test/hand/op_zoo_model.hpp"
#include "test/hand/test_data.hpp"
#include "test/hand/tiny_model.hpp"

#include <CppUTest/TestHarness.h>

using ace::hand::test::build_op_zoo_model;
using ace::hand::test::build_tiny_model;
using ace::hand::test::TinyModel;

namespace {

std::vector<std::pair<std::string, std::vector<std::uint8_t>>> seeds() {
  TinyModel stride2;
  stride2.conv_stride = 2;
  TinyModel no_activation;
  no_activation.conv_activation = 0;
  TinyModel bad_order;
  bad_order.logistic_before_conv = true;
  TinyModel two;
  two.two_subgraphs = true;
  return {{"tiny_valid.tflite", build_tiny_model(TinyModel{})},
          {"tiny_stride2_bad_shape.tflite", build_tiny_model(stride2)},
          {"tiny_no_activation.tflite", build_tiny_model(no_activation)},
          {"tiny_bad_order.tflite", build_tiny_model(bad_order)},
          {"tiny_two_subgraphs.tflite", build_tiny_model(two)},
          {"op_zoo_valid.tflite", build_op_zoo_model()}};
}

}  // namespace

TEST_GROUP(FuzzSeeds){};

TEST(FuzzSeeds, CorpusMatchesTheBuilders) {
  const std::string dir = "test/fuzz/corpus/tflite_model_fuzz/";
  const char* write = std::getenv("ACE_WRITE_FUZZ_SEEDS");
  for (const auto& [name, bytes] : seeds()) {
    if (write != nullptr && std::string(write) == "1") {
      std::ofstream(dir + name, std::ios::binary)
          .write(reinterpret_cast<const char*>(bytes.data()),
                 static_cast<std::streamsize>(bytes.size()));
    }
    std::ifstream in(dir + name, std::ios::binary);
    if (!in) {
      ace::hand::test::skip_because("CorpusMatchesTheBuilders",
                                    dir + name + " not found (run from the checkout root)");
      continue;
    }
    const std::vector<std::uint8_t> stored((std::istreambuf_iterator<char>(in)),
                                           std::istreambuf_iterator<char>());
    CHECK_TEXT(stored == bytes,
               (name + " differs from its builder; see this file's header").c_str());
  }
}
