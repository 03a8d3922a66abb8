#pragma once
// What the whole-pipeline video tests need: the reference hand video (test/data/), the hand
// models and an inference backend. A test without them is skipped with a line that says what is
// missing.

#include <cstdlib>
#include <fstream>
#include <string>

#include "pipeline/hand/interpreter.hpp"
#include "test/common/emulated.hpp"
#include "test/common/skip.hpp"
#include "test/common/test_data.hpp"

#include <CppUTest/TestHarness.h>

namespace ace::app_test {

inline bool file_exists(const std::string& path) {
  return std::ifstream(path).good();
}

// "" when absent.
inline std::string reference_video() {
  const std::string v = ace::test_support::reference_video_path();
  return file_exists(v) ? v : "";
}

inline std::string model_dir() {
  const char* env = std::getenv("ACE_MODEL_DIR");
  return env != nullptr && *env != '\0' ? env : "build/models";
}

// Skips (with a note) unless the video, the models and the inference backend are all here.
inline bool video_run_possible(const char* test) {
  std::string why;
  if (reference_video().empty()) {
    why = ace::test_support::reference_video_path() + " not found";
  } else if (!file_exists(model_dir() + "/hand_landmark_full.tflite")) {
    why = "no hand models in " + model_dir() + " (scripts/fetch-models)";
  } else if (!hand::Interpreter::backend_available()) {
    why = "this build has no XNNPACK backend";
  } else if (const char* emu = ace::test_support::emulator_name(); emu != nullptr) {
    // The whole pipeline paces the video in real time; under qemu-aarch64 a full-model frame
    // takes about a second, so the tracker sees a frame or two in each test's window. ARM64
    // inference is checked frame by frame instead (test/hand: Arm64Agreement, LandmarkAccuracy,
    // HandTracker), and `ace run --video` by the footprint bench.
    why = std::string("under ") + emu +
          " a full-model frame takes about a second: the real-time video pipeline cannot keep "
          "pace (test/hand checks ARM64 inference frame by frame)";
  }
  if (why.empty()) return true;
  (void)test;
  ace::test_support::report_skip(why);
  return false;
}

}  // namespace ace::app_test
