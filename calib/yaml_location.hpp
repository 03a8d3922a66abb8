#pragma once
// "file:line: 'key'" for the messages that name a bad value in a calibration file.

#include <yaml-cpp/yaml.h>

#include <string>

namespace ace::calib {

inline std::string key_location(const std::string& path, const YAML::Node& node,
                                const std::string& key) {
  return path + ":" + std::to_string(node.Mark().line + 1) + ": '" + key + "'";
}

}  // namespace ace::calib
