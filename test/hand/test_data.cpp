#include "test/hand/test_data.hpp"

#include "pipeline/hand/interpreter.hpp"
#include "test/common/skip.hpp"
#include "test/common/test_data.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>

#include <CppUTest/TestHarness.h>

namespace ace::hand::test {
namespace {

bool exists(const std::string& path) {
  return std::ifstream(path).good();
}

std::string env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : fallback;
}

}  // namespace

std::string model_path(const std::string& file) {
  const std::string path = model_dir() + "/" + file;
  return exists(path) ? path : "";
}

void skip_because(const std::string& /*test: the current test names itself*/,
                  const std::string& what) {
  ace::test_support::report_skip(what);
}

bool inference_available(const std::string& test) {
  if (Interpreter::backend_available()) return true;
  skip_because(test, "this build has no XNNPACK backend");
  return false;
}

std::string reference_video(std::string& why) {
  const std::string video = ace::test_support::reference_video_path();
  if (!exists(video)) {
    why = video + " not found";
    return "";
  }
  return video;
}

std::string model_dir() {
  return env_or("ACE_MODEL_DIR", "build/models");
}

std::string tracker_video_or_skip(const std::string& test, const std::string& palm_model) {
  if (!inference_available(test)) return "";
  if (model_path(palm_model).empty()) {
    skip_because(test, "models absent: run scripts/fetch-models");
    return "";
  }
  std::string why;
  const std::string video = reference_video(why);
  if (video.empty()) skip_because(test, why);
  return video;
}

bool hand_crop_224(std::vector<std::uint8_t>& rgb, std::string& why) {
  const std::string video = reference_video(why);
  if (video.empty()) return false;
  // Frame 310 at 30 fps; the 440x440 square at (515,60) of the 1280x720 frame holds the hand.
  const std::string command = "ffmpeg -nostdin -v error -ss 10.333 -i '" + video +
                              "' -frames:v 1 -vf crop=440:440:515:60,scale=224:224 "
                              "-f rawvideo -pix_fmt rgb24 - 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    why = "cannot run ffmpeg";
    return false;
  }
  rgb.assign(224 * 224 * 3, 0);
  const std::size_t got = std::fread(rgb.data(), 1, rgb.size(), pipe);
  const int rc = pclose(pipe);
  if (got != rgb.size() || rc != 0) {
    why = "ffmpeg could not decode the frame (is ffmpeg installed?)";
    return false;
  }
  return true;
}

}  // namespace ace::hand::test
