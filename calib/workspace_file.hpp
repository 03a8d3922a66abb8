#pragma once
// The workspace calibration of one exoskeleton arm (ACE paper, Appendix A, Algorithm 1): the
// operator's range of motion recorded by `ace calib workspace`, the robot workspace it was
// mapped onto, and the resulting control scale and offset that the mapper anchors Eq. 1 at
// (mapping::ArmMapper::use_workspace). YAML, written atomically like the exoskeleton
// calibration (temporary file renamed into place, the previous version kept as <file>.bak).
//
// The recorded extents and the robot sphere are the data; the mapping is recomputed from them
// on load, and a file whose written scale or offset disagrees with the recomputation (an
// inconsistent hand edit) is refused.

#include <cstdint>
#include <string>

#include "firmware_like/status.hpp"
#include "pipeline/mapping/workspace_calibration.hpp"

#include <Eigen/Dense>

namespace ace::calib {

struct WorkspaceCalibration {
  std::string arm;    // exoskeleton arm: "left" or "right"
  std::string robot;  // what the robot workspace was taken from (free text, e.g. a preset)
  std::uint64_t samples = 0;
  Eigen::Vector3d position_min = Eigen::Vector3d::Zero();  // wrist [m], operator frame
  Eigen::Vector3d position_max = Eigen::Vector3d::Zero();
  Eigen::Vector3d rotation_min = Eigen::Vector3d::Zero();  // [rad] roll, pitch, yaw (sxyz)
  Eigen::Vector3d rotation_max = Eigen::Vector3d::Zero();
  Eigen::Vector3d robot_center = Eigen::Vector3d::Zero();  // [m] target frame
  double robot_radius = 0.0;                               // [m]
  mapping::WorkspaceMapping mapping;                       // Algorithm 1 on the above
};

// Algorithm 1 on the stored extents and robot sphere into c.mapping.
Status compute_mapping(WorkspaceCalibration& c);

// Errors name the file, the line and the key.
Status load_workspace_calibration(const std::string& path, WorkspaceCalibration& out);
Status parse_workspace_calibration(const std::string& text, const std::string& name,
                                   WorkspaceCalibration& out);
Status save_workspace_calibration(const std::string& path, const WorkspaceCalibration& c);
std::string format_workspace_calibration(const WorkspaceCalibration& c);

// Default file for an arm when `ace calib workspace` gets no --out: workspace_<arm>.yaml in
// the calibration folder ($ACE_CALIB_DIR, else $XDG_CONFIG_HOME/ace-rt/calibration, else
// ~/.config/ace-rt/calibration).
std::string default_workspace_path(const std::string& arm);

}  // namespace ace::calib
