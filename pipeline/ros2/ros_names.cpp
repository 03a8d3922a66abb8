#include "pipeline/ros2/ros_names.hpp"

#include <cctype>

namespace ace::ros2 {
namespace {
// DDS topic names may be 256 characters; "rt" and the longest of ace's own suffixes must fit.
constexpr std::size_t kMaxNamespace = 200;
}  // namespace

Status check_namespace(const std::string& ns) {
  if (ns.empty() || ns[0] != '/') {
    return Status::error("ROS namespace '" + ns + "' must start with '/' (e.g. /ace)");
  }
  if (ns.size() > kMaxNamespace) {
    return Status::error("ROS namespace is " + std::to_string(ns.size()) + " characters; at most " +
                         std::to_string(kMaxNamespace));
  }
  if (ns == "/") return Status::ok();
  if (ns.back() == '/') return Status::error("ROS namespace '" + ns + "' must not end with '/'");
  bool token_start = true;
  for (std::size_t i = 1; i < ns.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(ns[i]);
    if (c == '/') {
      if (token_start) return Status::error("ROS namespace '" + ns + "' has an empty token");
      token_start = true;
      continue;
    }
    if (!(std::isalnum(c) || c == '_') || c >= 0x80) {
      return Status::error("ROS namespace '" + ns + "': '" + std::string(1, ns[i]) +
                           "' is not a letter, digit, '_' or '/'");
    }
    if (token_start && std::isdigit(c)) {
      return Status::error("ROS namespace '" + ns + "': a token must not start with a digit");
    }
    token_start = false;
  }
  return Status::ok();
}

std::string ros_topic(const std::string& ns, const std::string& name) {
  return ns == "/" ? "/" + name : ns + "/" + name;
}

std::string dds_topic(const std::string& ros_name) {
  return "rt" + ros_name;
}

std::string frame_id(const std::string& ns, const std::string& name) {
  return ns == "/" ? name : ns.substr(1) + "/" + name;
}

}  // namespace ace::ros2
