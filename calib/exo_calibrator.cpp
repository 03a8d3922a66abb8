#include "calib/exo_calibrator.hpp"

#include <cmath>
#include <numbers>

#include "hal/dynamixel/control_table.hpp"

namespace ace::calib {

namespace {
constexpr double kRadPerTick = 2.0 * std::numbers::pi / dxl::xl330::kTicksPerTurn;
double raw_angle(const dxl::ExoSample& s, std::size_t j) {
  return static_cast<double>(s.ticks[j]) * kRadPerTick;
}
}  // namespace

Status CalibrationPlan::validate() const {
  for (double q : pose_rad) {
    if (!std::isfinite(q)) return Status::error("calibration pose: every angle must be finite");
  }
  if (!(still_rad > 0) || still_samples < 5 || !(sign_move_rad > 0.05) || sign_move_rad > 1.5) {
    return Status::error(
        "calibration plan: still_rad > 0, still_samples >= 5 and sign_move_rad in (0.05, 1.5] "
        "rad");
  }
  return Status::ok();
}

Status ExoCalibrator::start(const CalibrationPlan& plan) {
  if (Status s = plan.validate(); !s) return s;
  plan_ = plan;
  progress_ = {};
  count_ = 0;
  sum_ = {};
  sign_ = {};
  return Status::ok();
}

CalibrationProgress ExoCalibrator::feed(const dxl::ExoSample& s) noexcept {
  switch (progress_.step) {
    case CalibrationStep::HoldStill: {
      bool still = true;
      for (std::size_t j = 0; j < dxl::kExoJoints && count_ > 0; ++j) {
        still = still && std::fabs(raw_angle(s, j) - first_[j]) <= plan_.still_rad;
      }
      if (count_ == 0 || !still) {  // (re)start the window at this sample
        count_ = 0;
        sum_ = {};
        for (std::size_t j = 0; j < dxl::kExoJoints; ++j) first_[j] = raw_angle(s, j);
      }
      for (std::size_t j = 0; j < dxl::kExoJoints; ++j) sum_[j] += raw_angle(s, j);
      ++count_;
      progress_.fraction = static_cast<double>(count_) / plan_.still_samples;
      if (count_ >= plan_.still_samples) {
        for (std::size_t j = 0; j < dxl::kExoJoints; ++j) raw_pose_[j] = sum_[j] / count_;
        progress_ = {CalibrationStep::MoveJoint, 0, 0.0};
      }
      break;
    }
    case CalibrationStep::MoveJoint: {
      const auto j = static_cast<std::size_t>(progress_.joint);
      const double delta = raw_angle(s, j) - raw_pose_[j];
      progress_.fraction = std::fmin(1.0, std::fabs(delta) / plan_.sign_move_rad);
      if (std::fabs(delta) >= plan_.sign_move_rad) {
        sign_[j] = delta > 0 ? 1 : -1;
        progress_ = {CalibrationStep::ReturnToRest, progress_.joint, 0.0};
      }
      break;
    }
    case CalibrationStep::ReturnToRest: {
      const auto j = static_cast<std::size_t>(progress_.joint);
      const double delta = std::fabs(raw_angle(s, j) - raw_pose_[j]);
      progress_.fraction = std::fmax(0.0, 1.0 - delta / plan_.sign_move_rad);
      if (delta <= plan_.sign_move_rad / 3) {
        if (progress_.joint + 1 == static_cast<int>(dxl::kExoJoints)) {
          finish();
        } else {
          progress_ = {CalibrationStep::MoveJoint, progress_.joint + 1, 0.0};
        }
      }
      break;
    }
    case CalibrationStep::Done:
      break;
  }
  return progress_;
}

void ExoCalibrator::finish() noexcept {
  for (std::size_t j = 0; j < dxl::kExoJoints; ++j) {
    double offset = plan_.pose_rad[j] - sign_[j] * raw_pose_[j];
    if (plan_.snap_quarter_turn) {
      const double quarter = std::numbers::pi / 2;
      offset = std::round(offset / quarter) * quarter;
    }
    result_[j] = dxl::JointCalibration{sign_[j], offset};
  }
  progress_ = {CalibrationStep::Done, 0, 1.0};
}

}  // namespace ace::calib
