#pragma once
// The calibration file of one exoskeleton arm: which adapter it belongs to (by its
// /dev/serial/by-id path, which stays the same across reboots and USB ports), the pose it was
// taken in, and each joint's servo id, sign and offset. YAML, written atomically (a temporary
// file renamed into place, the previous version kept as <file>.bak) so a crash or a full disk
// never leaves half a calibration behind.

#include <array>
#include <string>

#include "firmware_like/status.hpp"
#include "hal/dynamixel/exo_bus.hpp"

namespace ace::calib {

struct ArmCalibration {
  std::string adapter;  // /dev/serial/by-id/… of the U2D2
  std::string arm;      // "left" or "right"
  std::array<double, dxl::kExoJoints> pose_rad{};
  std::array<std::uint8_t, dxl::kExoJoints> ids{1, 2, 3, 4, 5, 6};
  std::array<dxl::JointCalibration, dxl::kExoJoints> joints{};
};

// Errors name the file, the line and the key.
Status load_calibration(const std::string& path, ArmCalibration& out);
// The same from text; `name` stands for the file in messages.
Status parse_calibration(const std::string& text, const std::string& name, ArmCalibration& out);
Status save_calibration(const std::string& path, const ArmCalibration& calibration);
// The file's text.
std::string format_calibration(const ArmCalibration& calibration);

// Where `ace calib exo` keeps the file for an adapter when no --out is given:
// $ACE_CALIB_DIR, else $XDG_CONFIG_HOME/ace-rt/calibration, else ~/.config/ace-rt/calibration;
// named after the adapter's by-id name.
std::string default_calibration_path(const std::string& adapter);

}  // namespace ace::calib
