// Bench `hand_landmark`: single-thread XNNPACK inference time of the MediaPipe hand landmark
// models (full: goal <= 7 ms; lite), median over repeated runs after warm-up. The palm
// detection models are timed too and printed for information.
//
// Models come from scripts/fetch-models (ACE_MODEL_DIR or build/models/).

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pipeline/hand/interpreter.hpp"
#include "test/bench/bench_json.hpp"

namespace {

constexpr int kWarmup = 5;
constexpr int kRuns = 50;

std::string model_dir() {
  const char* dir = std::getenv("ACE_MODEL_DIR");
  return dir != nullptr && *dir != '\0' ? dir : "build/models";
}

// Median milliseconds per invoke(), or a negative value when the model cannot be run.
double median_ms(const std::string& file) {
  ace::hand::Interpreter it;
  const ace::Status s = it.load(model_dir() + "/" + file);
  if (!s) {
    std::fprintf(stderr, "bench_hand_landmark: %s (run scripts/fetch-models)\n",
                 s.message().c_str());
    return -1.0;
  }
  const auto in = it.input();
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<float>(i % 251) / 250.0f;
  for (int i = 0; i < kWarmup; ++i) (void)it.invoke();
  std::vector<double> ms;
  for (int i = 0; i < kRuns; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    if (it.invoke() != ace::hand::InvokeStatus::kOk) return -1.0;
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  // The minimum shows the undisturbed cost when other processes share the cores.
  std::printf("(info) %s: min %.2f ms over %d runs\n", file.c_str(),
              *std::min_element(ms.begin(), ms.end()), kRuns);
  return ace::bench::median(ms);
}

}  // namespace

int main() {
  const double full = median_ms("hand_landmark_full.tflite");
  const double lite = median_ms("hand_landmark_lite.tflite");
  if (full < 0 || lite < 0) return 1;
  ace::bench::emit("hand_landmark", "full_ms", full, "ms");
  ace::bench::emit("hand_landmark", "lite_ms", lite, "ms");
  for (const char* palm : {"palm_detection_full.tflite", "palm_detection_lite.tflite"}) {
    const double ms = median_ms(palm);
    if (ms >= 0) std::printf("(info) %s: median %.2f ms\n", palm, ms);
  }
  return 0;
}
