#pragma once
// Fixed-size records the control loop hands to the recorder, one type per stream. Sizes are
// compile-time maxima so that every ring slot is preallocated; the episode's actual widths
// (joints, image size) are set per episode in RecorderConfig.

#include <cstddef>
#include <cstdint>

#include "firmware_like/clock.hpp"

namespace ace::recorder {

constexpr std::size_t kMaxJoints = 32;
constexpr std::size_t kMaxExoJoints = 16;
constexpr std::size_t kHandKeypoints = 21;
constexpr std::size_t kMaxWrists = 2;  // exoskeleton arms, left first
constexpr std::size_t kMaxHands = 2;   // hands (cameras of the hand stream), left first
constexpr std::size_t kMaxCameras = 4;
constexpr std::size_t kMaxImageWidth = 640;
constexpr std::size_t kMaxImageHeight = 480;
constexpr std::size_t kMaxImageBytes = kMaxImageWidth * kMaxImageHeight * 3;

// Robot state and command of one control cycle: /observations/qpos, /observations/qvel,
// /action, /ace/mode, /ace/faults and /timestamps/control.
struct ControlRecord {
  Nanos stamp_ns = 0;
  double qpos[kMaxJoints] = {};
  double qvel[kMaxJoints] = {};  // zeros when the robot reports no velocities
  double action[kMaxJoints] = {};
  std::uint64_t faults = 0;
  std::uint8_t mode = 0;
};

// Exoskeleton reading and the wrist pose computed from it (xyz in metres, quaternion w x y z),
// one 7-value block per exoskeleton arm (EpisodeConfig::wrist_count), left first.
struct ExoRecord {
  Nanos stamp_ns = 0;
  double exo_joints[kMaxExoJoints] = {};
  double wrist_pose[kMaxWrists * 7] = {};
};

// Hand keypoints in the wrist frame (metres), 21 rows per hand (EpisodeConfig::hand_count),
// left first; a hand not seen in its frame is NaN.
struct HandRecord {
  Nanos stamp_ns = 0;
  float keypoints[kMaxHands * kHandKeypoints][3] = {};
};

// One RGB frame, row-major H x W x 3; only the first H*W*3 bytes are meaningful.
struct ImageRecord {
  Nanos stamp_ns = 0;
  std::uint8_t rgb[kMaxImageBytes];
};

}  // namespace ace::recorder
