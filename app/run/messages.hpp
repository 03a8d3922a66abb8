#pragma once
// The messages between the pipeline's stages. Each is Stamped: the header's stamp is the
// CLOCK_MONOTONIC time the underlying data was captured (encoder reply, camera frame), so
// every later stage can measure its age and the latency to the robot command.

#include <array>
#include <cstdint>

#include "firmware_like/latest_value.hpp"
#include "firmware_like/message.hpp"
#include "firmware_like/spsc_ring.hpp"
#include "hal/robot/robot_types.hpp"

namespace ace::app {

// One exoskeleton arm's wrist pose (FK of the encoder angles), operator frame.
struct WristSample {
  bool valid = false;  // a fresh, recent encoder sample; false: the arm must hold
  std::array<double, 3> position{};
  std::array<double, 9> rotation{};  // row-major
  std::array<double, 6> joints{};    // exoskeleton joint angles [rad]
};
using WristMsg = Stamped<WristSample>;
using WristRing = SpscRing<WristMsg, 8>;

// One camera's hand: wrist-frame keypoints and the robot hand's retargeted joints.
struct HandFrame {
  bool present = false;
  std::array<std::array<float, 3>, 21> keypoints{};  // MediaPipe order, wrist frame [m]
  std::uint8_t joint_count = 0;                      // retargeted robot-hand joints
  std::array<double, robot::kMaxHandJoints> joints{};
  Nanos processed = 0;  // when the hand stage finished with the frame
};
using HandMsg = Stamped<HandFrame>;
using HandChannel = LatestValue<HandMsg>;

// Each robot arm's mapped target and its safety sphere, in the robot root frame, as the
// control loop last computed them: for observers off the loop (the console's 3D view).
struct TargetSnapshot {
  struct Arm {
    bool active = false;          // enabled and mapped this cycle
    bool outside_sphere = false;  // projected onto the sphere
    std::array<double, 3> position{};
    std::array<double, 9> rotation{};  // column-major
    std::array<double, 3> sphere_center{};
    double sphere_radius = 0.0;
  };
  std::array<Arm, 2> arm{};  // by robot side
  bool started = false;
  Nanos stamp = 0;
};
using TargetChannel = LatestValue<TargetSnapshot>;

// A small copy of a wrist camera's newest tracked frame and its 21 landmarks, for observers
// off the vision loop (the console). The loop fills it at a bounded rate by subsampling.
struct CameraPreview {
  static constexpr int kMaxWidth = 192;
  static constexpr int kMaxHeight = 144;
  int width = 0;  // of the copy
  int height = 0;
  Nanos capture = 0;
  std::uint64_t frame = 0;            // counts previews written
  bool present = false;               // the tracker found a hand
  std::array<float, 42> landmarks{};  // x, y of each landmark as a fraction of the image
  std::array<std::uint8_t, 3 * kMaxWidth * kMaxHeight> rgb{};
};
using PreviewChannel = LatestValue<CameraPreview>;

// Base velocity for a mobile base (B1), robot frame.
struct BaseVelocity {
  double vx = 0.0;  // [m/s] forward
  double vy = 0.0;  // [m/s] left
  double wz = 0.0;  // [rad/s]
};

// One robot arm's command as the motion stage produced it, before the safety chain.
struct ArmCommand {
  robot::RobotCommand command;  // stamp: the encoder capture time it was computed from
  bool arm_valid = false;       // false: nothing usable yet (hold)
  Nanos hand_capture = 0;       // camera capture stamp of the hand targets (0: none yet)
  std::uint64_t hand_seq = 0;   // sequence of the hand message they came from
  bool outside_sphere = false;  // the mapping projected the target onto the safety sphere
  bool ik_unreachable = false;
  BaseVelocity base;
};
using CommandMsg = Stamped<ArmCommand>;
using CommandRing = SpscRing<CommandMsg, 16>;

}  // namespace ace::app
