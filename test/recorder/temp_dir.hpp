#pragma once
// A fresh folder under $TMPDIR (or /tmp) for one test, removed with everything in it.

#include <cstdlib>
#include <filesystem>
#include <string>

#include <unistd.h>

#include "pipeline/recorder/episode_config.hpp"

namespace ace::recorder::test {

class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern =
        std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/ace_recorder_XXXXXX";
    if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

// A small episode: 3 joints, 2 action values, 4 exo joints, hand keypoints, one 8x4 camera.
inline EpisodeConfig small_config(const std::string& path) {
  EpisodeConfig c;
  c.path = path;
  c.qpos_dim = 3;
  c.action_dim = 2;
  c.exo_dim = 4;
  c.record_hand = true;
  c.cameras.push_back({"top", 8, 4});
  c.metadata = {"xarm7_ability", "cfg-1234", "calib-2024-05", "alice", "stack cups", "0.1.0"};
  return c;
}

}  // namespace ace::recorder::test
