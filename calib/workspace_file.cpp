#include "calib/workspace_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "calib/calibration_file.hpp"
#include "calib/yaml_checks.hpp"
#include "calib/yaml_location.hpp"

namespace ace::calib {

namespace {

constexpr const char* kWorkspaceFormat = "ace-rt/workspace-calibration/1";

// Plausibility bounds (the message quotes them): a wrist range or robot centre beyond 10 m, or an
// angle beyond 4 pi, is a typo or a unit mix-up, and would make the mapping's scale absurd.
constexpr double kMaxWorkspaceM = 10.0;
constexpr double kMaxWorkspaceRad = 12.5664;

// `bounded`: the plausibility bound applies (measured data); the derived offset is only
// compared with what the data give, and may lie beyond it when the wrist range sits far off.
Status read_vector(const YAML::Node& root, const std::string& path, const char* key,
                   Eigen::Vector3d& out, bool bounded = true) {
  const YAML::Node n = root[key];
  if (!n) return Status::error(path + ": missing key '" + key + "' ([x, y, z])");
  if (!n.IsSequence() || n.size() != 3) {
    return Status::error(key_location(path, n, key) + " must be a list of 3 numbers");
  }
  for (std::size_t i = 0; i < 3; ++i) out[static_cast<int>(i)] = n[i].as<double>();
  if (!out.allFinite())
    return Status::error(key_location(path, n, key) + " must be finite numbers");
  const bool angles = std::string(key).rfind("rotation", 0) == 0;
  const double bound = angles ? kMaxWorkspaceRad : kMaxWorkspaceM;
  if (bounded && out.cwiseAbs().maxCoeff() > bound) {
    return Status::error(key_location(path, n, key) + " must lie within [-" +
                         std::to_string(bound).substr(0, 7) + ", " +
                         std::to_string(bound).substr(0, 7) + (angles ? "] rad" : "] m"));
  }
  return Status::ok();
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(12);
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

}  // namespace

Status compute_mapping(WorkspaceCalibration& c) {
  // The calibrator's extrema are exactly the stored ones after these two samples.
  mapping::WorkspaceCalibrator calibrator;
  mapping::Pose low, high;
  low.position = c.position_min;
  high.position = c.position_max;
  calibrator.add(low);
  calibrator.add(high);
  return calibrator.compute_workspace(c.robot_center, c.robot_radius, c.mapping);
}

Status parse_workspace_calibration(const std::string& text, const std::string& path,
                                   WorkspaceCalibration& out) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    return Status::error(path + ":" + std::to_string(e.mark.line + 1) +
                         ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) return Status::error(path + ": expected a mapping of workspace keys");
  try {
    if (Status s = check_unique_keys(root, path); !s) return s;
    WorkspaceCalibration c;
    if (!root["format"] || root["format"].as<std::string>() != kWorkspaceFormat) {
      return Status::error(path + ": 'format' must be '" + kWorkspaceFormat + "'");
    }
    if (!root["arm"]) return Status::error(path + ": missing key 'arm' (left or right)");
    c.arm = root["arm"].as<std::string>();
    if (c.arm != "left" && c.arm != "right") {
      return Status::error(key_location(path, root["arm"], "arm") + " must be left or right");
    }
    c.robot = root["robot"] ? root["robot"].as<std::string>() : "";
    if (root["robot"]) {
      if (Status s = check_plain_text(c.robot, key_location(path, root["robot"], "robot")); !s)
        return s;
    }
    c.samples = root["samples"] ? root["samples"].as<std::uint64_t>() : 0;
    for (auto [key, v] :
         {std::pair{"position_min", &c.position_min}, std::pair{"position_max", &c.position_max},
          std::pair{"rotation_min", &c.rotation_min}, std::pair{"rotation_max", &c.rotation_max},
          std::pair{"robot_center", &c.robot_center}}) {
      if (Status s = read_vector(root, path, key, *v); !s) return s;
    }
    if (!root["robot_radius"]) return Status::error(path + ": missing key 'robot_radius' [m]");
    c.robot_radius = root["robot_radius"].as<double>();
    if (!(c.robot_radius > 0.0 && c.robot_radius <= kMaxWorkspaceM)) {
      return Status::error(key_location(path, root["robot_radius"], "robot_radius") +
                           " must be in (0, 10] m");
    }
    if (!((c.position_max - c.position_min).array() >= 0.0).all()) {
      return Status::error(key_location(path, root["position_max"], "position_max") +
                           " must not be below position_min on any axis");
    }
    if (Status s = compute_mapping(c); !s) return Status::error(path + ": " + s.message());
    // The written results must be what the data give.
    if (root["control_scale"]) {
      const double scale = root["control_scale"].as<double>();
      if (!(std::abs(scale - c.mapping.control_scale) <= 1e-6 * c.mapping.control_scale)) {
        return Status::error(key_location(path, root["control_scale"], "control_scale") + " is " +
                             std::to_string(scale) + " but the extents and robot sphere give " +
                             std::to_string(c.mapping.control_scale) +
                             "; re-run 'ace calib workspace' or fix the file");
      }
    }
    if (root["offset"]) {
      Eigen::Vector3d offset;
      if (Status s = read_vector(root, path, "offset", offset, false); !s) return s;
      if (!((offset - c.mapping.offset).cwiseAbs().maxCoeff() <= 1e-6)) {
        return Status::error(key_location(path, root["offset"], "offset") +
                             " disagrees with the extents and robot sphere (Algorithm 1 gives " +
                             vec(c.mapping.offset) + ")");
      }
    }
    out = c;
    return Status::ok();
  } catch (const YAML::Exception& e) {
    return Status::error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

Status load_workspace_calibration(const std::string& path, WorkspaceCalibration& out) {
  std::string text;
  if (Status s = read_text_capped(path, kMaxYamlBytes, "workspace calibration", text); !s) {
    return Status::error(s.message() + "; run 'ace calib workspace' to make one");
  }
  return parse_workspace_calibration(text, path, out);
}

std::string format_workspace_calibration(const WorkspaceCalibration& c) {
  std::ostringstream t;
  t.precision(12);
  t << "# ace-rt workspace calibration (ACE Appendix A, Algorithm 1), written by\n"
    << "# 'ace calib workspace'. The operator's wrist range (operator frame) maps onto the\n"
    << "# robot sphere: mapped = control_scale * p + offset.\n"
    << "format: " << kWorkspaceFormat << "\n"
    << "arm: " << c.arm << "\n"
    << "robot: \"" << c.robot << "\"\n"
    << "samples: " << c.samples << "\n"
    << "position_min: " << vec(c.position_min) << "\n"
    << "position_max: " << vec(c.position_max) << "\n"
    << "rotation_min: " << vec(c.rotation_min) << "   # rad, roll pitch yaw\n"
    << "rotation_max: " << vec(c.rotation_max) << "\n"
    << "robot_center: " << vec(c.robot_center) << "\n"
    << "robot_radius: " << c.robot_radius << "\n"
    << "# Results (recomputed and checked on load):\n"
    << "human_center: " << vec(c.mapping.human_center) << "\n"
    << "human_radius: " << c.mapping.human_radius << "\n"
    << "control_scale: " << c.mapping.control_scale << "\n"
    << "offset: " << vec(c.mapping.offset) << "\n";
  return t.str();
}

Status save_workspace_calibration(const std::string& path, const WorkspaceCalibration& c) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << format_workspace_calibration(c);
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      return Status::error("cannot write " + tmp + ": " + std::strerror(errno) +
                           " (disk full or no permission?); the old calibration is unchanged");
    }
  }
  if (std::ifstream old(path); old.good()) {
    old.close();
    std::rename(path.c_str(), (path + ".bak").c_str());
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return Status::error("cannot move " + tmp + " to " + path + ": " + std::strerror(errno));
  }
  return Status::ok();
}

std::string default_workspace_path(const std::string& arm) {
  // The exoskeleton calibration's folder, with its own file name.
  const std::string any = default_calibration_path("x");
  return any.substr(0, any.find_last_of('/')) + "/workspace_" + arm + ".yaml";
}

}  // namespace ace::calib
