#pragma once
// Where the hand tests find their data. Models come from scripts/fetch-models (ACE_MODEL_DIR or
// build/models/); the real hand frame comes from the reference video in test/data/, decoded by
// ffmpeg. Missing data skips a test with a message.

#include <cstdint>
#include <string>
#include <vector>

namespace ace::hand::test {

// Full path of a model file, or "" when it is absent.
std::string model_path(const std::string& file);

// Prints the skip notice for a test that needs `what`.
void skip_because(const std::string& test, const std::string& what);

// True when this build can run inference; otherwise prints the skip notice for `test`.
bool inference_available(const std::string& test);

// Path of the shared reference video (a real right hand, 1280x720, 621 frames), or "" with
// `why` set when it is missing.
std::string reference_video(std::string& why);

// The model folder (ACE_MODEL_DIR, else build/models).
std::string model_dir();

// For a test that runs the tracker on the reference video: its path once inference, the named
// palm model and the video are all here, else "" after printing the skip notice.
std::string tracker_video_or_skip(const std::string& test, const std::string& palm_model);

// A 224x224 RGB crop around the hand in frame 310 of the reference video (right hand, palm
// to the camera, fingers up). False with `why` set when the video or ffmpeg is missing.
bool hand_crop_224(std::vector<std::uint8_t>& rgb, std::string& why);

}  // namespace ace::hand::test
