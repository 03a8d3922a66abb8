#include "calib/calibration_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "calib/yaml_location.hpp"

namespace ace::calib {

namespace {
constexpr const char* kExoFormat = "ace-rt/exo-calibration/1";
}  // namespace

Status load_calibration(const std::string& path, ArmCalibration& out) {
  std::ifstream f(path);
  if (!f) {
    return Status::error(path + ": cannot read the calibration file (" + std::strerror(errno) +
                         "); run 'ace calib exo' to make one");
  }
  std::ostringstream text;
  text << f.rdbuf();
  return parse_calibration(text.str(), path, out);
}

Status parse_calibration(const std::string& text, const std::string& path, ArmCalibration& out) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    return Status::error(path + ":" + std::to_string(e.mark.line + 1) +
                         ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) return Status::error(path + ": expected a mapping of calibration keys");
  try {
    ArmCalibration c;
    if (!root["format"] || root["format"].as<std::string>() != kExoFormat) {
      return Status::error(path + ": 'format' must be '" + kExoFormat + "'");
    }
    c.adapter = root["adapter"] ? root["adapter"].as<std::string>() : "";
    if (!root["arm"]) return Status::error(path + ": missing key 'arm' (left or right)");
    c.arm = root["arm"].as<std::string>();
    if (c.arm != "left" && c.arm != "right") {
      return Status::error(key_location(path, root["arm"], "arm") + " must be left or right");
    }
    const YAML::Node pose = root["pose_rad"];
    if (!pose || !pose.IsSequence() || pose.size() != dxl::kExoJoints) {
      return Status::error(path + ": 'pose_rad' must list 6 angles in radians");
    }
    for (std::size_t j = 0; j < dxl::kExoJoints; ++j) c.pose_rad[j] = pose[j].as<double>();
    const YAML::Node joints = root["joints"];
    if (!joints || !joints.IsSequence() || joints.size() != dxl::kExoJoints) {
      return Status::error(path + ": 'joints' must list 6 entries {id, sign, offset_rad}");
    }
    for (std::size_t j = 0; j < dxl::kExoJoints; ++j) {
      const YAML::Node n = joints[j];
      const std::string key = "joints[" + std::to_string(j) + "]";
      if (!n["id"] || !n["sign"] || !n["offset_rad"]) {
        return Status::error(key_location(path, n, key) + " needs id, sign and offset_rad");
      }
      const int id = n["id"].as<int>();
      const int sign = n["sign"].as<int>();
      const double offset = n["offset_rad"].as<double>();
      if (id < 0 || id > 252)
        return Status::error(key_location(path, n["id"], key + ".id") + " is 0..252");
      if (sign != 1 && sign != -1) {
        return Status::error(key_location(path, n["sign"], key + ".sign") + " must be 1 or -1");
      }
      if (!std::isfinite(offset)) {
        return Status::error(key_location(path, n["offset_rad"], key + ".offset_rad") +
                             " must be a finite number");
      }
      c.ids[j] = static_cast<std::uint8_t>(id);
      c.joints[j] = dxl::JointCalibration{sign, offset};
    }
    for (double q : c.pose_rad) {
      if (!std::isfinite(q)) return Status::error(path + ": 'pose_rad' must be finite numbers");
    }
    out = c;
    return Status::ok();
  } catch (const YAML::Exception& e) {
    return Status::error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

std::string format_calibration(const ArmCalibration& c) {
  std::ostringstream text;
  text.precision(10);
  text << "# ace-rt exoskeleton calibration, written by 'ace calib exo'.\n"
       << "# q_joint = sign * raw_servo_angle + offset_rad (radians).\n"
       << "format: " << kExoFormat << "\n"
       << "adapter: \"" << c.adapter << "\"\n"
       << "arm: " << c.arm << "\n"
       << "pose_rad: [";
  for (std::size_t j = 0; j < dxl::kExoJoints; ++j) text << (j ? ", " : "") << c.pose_rad[j];
  text << "]\njoints:\n";
  for (std::size_t j = 0; j < dxl::kExoJoints; ++j) {
    text << "  - {id: " << int{c.ids[j]} << ", sign: " << c.joints[j].sign
         << ", offset_rad: " << c.joints[j].offset_rad << "}\n";
  }
  return text.str();
}

Status save_calibration(const std::string& path, const ArmCalibration& c) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::trunc);
    f << format_calibration(c);
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      return Status::error("cannot write " + tmp + ": " + std::strerror(errno) +
                           " (disk full or no permission?); the old calibration is unchanged");
    }
  }
  std::ifstream old(path);
  if (old.good()) {
    old.close();
    std::rename(path.c_str(), (path + ".bak").c_str());
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    return Status::error("cannot move " + tmp + " to " + path + ": " + std::strerror(errno));
  }
  return Status::ok();
}

std::string default_calibration_path(const std::string& adapter) {
  std::string dir;
  if (const char* d = std::getenv("ACE_CALIB_DIR"); d != nullptr && *d) {
    dir = d;
  } else if (const char* x = std::getenv("XDG_CONFIG_HOME"); x != nullptr && *x) {
    dir = std::string(x) + "/ace-rt/calibration";
  } else {
    const char* home = std::getenv("HOME");
    dir = std::string(home != nullptr ? home : ".") + "/.config/ace-rt/calibration";
  }
  std::string name = adapter.substr(adapter.find_last_of('/') + 1);
  if (name.empty()) name = "exo";
  return dir + "/" + name + ".yaml";
}

}  // namespace ace::calib
