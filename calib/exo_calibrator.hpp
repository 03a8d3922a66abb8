#pragma once
// Guided zero-offset calibration of one exoskeleton arm, as a state machine fed with raw
// samples, so the same logic runs behind the interactive `ace calib exo` and in tests:
//
//   1. HoldStill: the operator holds the arm in the calibration pose (laid flat on the table,
//      the paper's zero pose, unless the plan names another); once `still_samples` consecutive
//      samples stay within `still_rad` of their mean on every joint, the raw angles are taken.
//   2. MoveJoint j (j = 0..5): the operator turns joint j some way in its positive direction
//      (docs/exoskeleton.md shows each one); the first move beyond `sign_move_rad` fixes the
//      joint's sign. Then the arm goes back to rest for the next joint.
//   3. Done: offset_j = pose_j − sign_j · raw_j, so that sign · raw + offset reads the pose.
//
// With `snap_quarter_turn` the offset is rounded to the nearest multiple of π/2, as the
// reference software does for horns mounted on quarter turns; the exact value is the default.

#include <array>
#include <cstdint>

#include "firmware_like/status.hpp"
#include "hal/dynamixel/exo_bus.hpp"

namespace ace::calib {

struct CalibrationPlan {
  std::array<double, dxl::kExoJoints> pose_rad{};  // the calibration pose
  double still_rad = 0.003;                        // spread allowed while "still"
  int still_samples = 50;
  double sign_move_rad = 0.3;
  bool snap_quarter_turn = false;
  Status validate() const;
};

enum class CalibrationStep : std::uint8_t { HoldStill, MoveJoint, ReturnToRest, Done };

struct CalibrationProgress {
  CalibrationStep step = CalibrationStep::HoldStill;
  int joint = 0;          // the joint to move, in MoveJoint and ReturnToRest
  double fraction = 0.0;  // 0..1 within the current step (still samples, or move magnitude)
};

class ExoCalibrator {
 public:
  Status start(const CalibrationPlan& plan);
  // One fresh sample (raw ticks are what count); returns where the procedure stands.
  CalibrationProgress feed(const dxl::ExoSample& sample) noexcept;
  const CalibrationProgress& progress() const noexcept { return progress_; }
  bool done() const noexcept { return progress_.step == CalibrationStep::Done; }
  // Valid once done().
  const std::array<dxl::JointCalibration, dxl::kExoJoints>& result() const noexcept {
    return result_;
  }
  const std::array<double, dxl::kExoJoints>& raw_at_pose() const noexcept { return raw_pose_; }

 private:
  void finish() noexcept;

  CalibrationPlan plan_;
  CalibrationProgress progress_;
  std::array<double, dxl::kExoJoints> sum_{};
  std::array<double, dxl::kExoJoints> first_{};
  int count_ = 0;
  std::array<double, dxl::kExoJoints> raw_pose_{};
  std::array<int, dxl::kExoJoints> sign_{};
  std::array<dxl::JointCalibration, dxl::kExoJoints> result_{};
};

}  // namespace ace::calib
