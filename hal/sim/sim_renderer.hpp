#pragma once
// Offscreen pictures of a simulated (or replayed, or real) robot: builds a MuJoCo scene from an
// arm model file, poses it at a RobotState and renders RGB frames without a display (EGL
// surfaceless on Mesa). write_png() stores a frame.
//
//   SimRenderer r;
//   if (Status s = r.open("robots/franka_panda/panda.yaml", 1); !s) ...
//   RgbImage frame;
//   r.render(state, frame);            // state.arm: the model's joints; state.hand: 0..1
//   write_png("frame_0000.png", frame);
//
// open() takes a few hundred ms (GL context); render() about 25 ms at 640x480 on llvmpipe. Not
// for a real-time loop: render from a lower-rate thread or offline. One renderer per thread
// (it owns a GL context). Host builds only; elsewhere open() fails with a clear message.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "firmware_like/status.hpp"
#include "hal/robot/robot_types.hpp"

namespace ace::sim {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3, rows top to bottom
};

struct RenderOptions {
  int width = 640;
  int height = 480;
  double azimuth = 135.0;    // [deg] camera around the vertical
  double elevation = -20.0;  // [deg] below the horizon
  double distance = 0.0;     // [m] from the arm's centre; 0: fit the arm's reach
  std::string tip;           // chain tip in the model file (empty: its first tip)
  double floor_z = 0.0;      // [m] floor height in the arm's base frame (SimPreset::floor_z)
};

class SimRenderer {
 public:
  SimRenderer();
  ~SimRenderer();
  SimRenderer(const SimRenderer&) = delete;
  SimRenderer& operator=(const SimRenderer&) = delete;

  // hand_joints: 0 none, 1 a two-finger gripper, more: a hand with that many fingers.
  Status open(const std::string& model_path, int hand_joints, const RenderOptions& options = {});
  Status render(const robot::RobotState& state, RgbImage& out);
  // "egl" once open.
  const char* gl_backend() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

Status write_png(const std::string& path, const RgbImage& image);

}  // namespace ace::sim
