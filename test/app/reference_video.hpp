#pragma once
// What the whole-pipeline video tests need: the reference hand video (under $ACE_SHARED_DIR,
// or the shared folder beside the checkout, main tree or worktree), the hand models and an
// inference backend. A test without them is skipped with a line that says what is missing.

#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "pipeline/hand/interpreter.hpp"

#include <CppUTest/TestHarness.h>

namespace ace::app_test {

inline bool file_exists(const std::string& path) {
  return std::ifstream(path).good();
}

// "" when absent.
inline std::string reference_video() {
  const char* env = std::getenv("ACE_SHARED_DIR");
  std::vector<std::string> roots;
  if (env != nullptr && *env != '\0') roots.emplace_back(env);
  roots.emplace_back("../shared");
  roots.emplace_back("../../shared");
  for (const std::string& r : roots) {
    const std::string v = r + "/reference/media/human_hand_video.mp4";
    if (file_exists(v)) return v;
  }
  return "";
}

inline std::string model_dir() {
  const char* env = std::getenv("ACE_MODEL_DIR");
  return env != nullptr && *env != '\0' ? env : "build/models";
}

// Skips (with a note) unless the video, the models and the inference backend are all here.
inline bool video_run_possible(const char* test) {
  std::string why;
  if (reference_video().empty()) {
    why = "reference/media/human_hand_video.mp4 not found (set ACE_SHARED_DIR)";
  } else if (!file_exists(model_dir() + "/hand_landmark_full.tflite")) {
    why = "no hand models in " + model_dir() + " (scripts/fetch-models)";
  } else if (!hand::Interpreter::backend_available()) {
    why = "this build has no XNNPACK backend";
  }
  if (why.empty()) return true;
  UT_PRINT((std::string("SKIPPED ") + test + ": " + why).c_str());
  return false;
}

}  // namespace ace::app_test
