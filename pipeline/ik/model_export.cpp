#include "pipeline/ik/model_export.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <vector>

namespace ace::ik {
namespace {

std::string number(double v) {
  if (v == 0.0) return "0";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  return buffer;
}

std::string triple(double a, double b, double c) {
  return "[" + number(a) + ", " + number(b) + ", " + number(c) + "]";
}

std::string length_term(const kinematics::LengthTerm& t) {
  if (t.parameter.empty()) return number(t.value);
  return (t.sign < 0 ? "-" : "") + t.parameter;
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

Status export_chain_yaml(const kinematics::ModelSpec& spec, const ExportOptions& options,
                         std::string& out) {
  using kinematics::JointType;
  if (options.tip.empty()) return Status::error("no tip link given");
  std::map<std::string, const kinematics::JointSpec*> joint_of_child;
  for (const auto& j : spec.joints) joint_of_child[j.child] = &j;
  bool tip_known = joint_of_child.count(options.tip) > 0;
  for (const auto& j : spec.joints) tip_known = tip_known || j.parent == options.tip;
  if (!tip_known) return Status::error("tip link '" + options.tip + "' is not in the model");

  std::vector<const kinematics::JointSpec*> path;
  std::string link = options.tip;
  while (link != options.base) {
    auto it = joint_of_child.find(link);
    if (it == joint_of_child.end()) {
      if (options.base.empty()) break;  // reached the root
      return Status::error("base link '" + options.base +
                           "' is not on the path from the root to '" + options.tip + "'");
    }
    path.push_back(it->second);
    link = it->second->parent;
    if (path.size() > spec.joints.size()) return Status::error("loop in the joint tree");
  }
  std::reverse(path.begin(), path.end());
  if (path.empty()) return Status::error("the chain from base to tip has no joints");

  std::string text;
  if (!options.header.empty()) {
    std::size_t start = 0;
    while (start <= options.header.size()) {
      std::size_t end = options.header.find('\n', start);
      if (end == std::string::npos) end = options.header.size();
      text += "# " + options.header.substr(start, end - start) + "\n";
      start = end + 1;
    }
  }
  text += "format: ace-model/1\n";
  text += "name: " + quoted(options.name.empty() ? spec.name : options.name) + "\n";
  text += "units: {length: m, angle: rad}\n\njoints:\n";
  for (const kinematics::JointSpec* j : path) {
    text += "  - name: " + quoted(j->name) + "\n";
    text += std::string("    type: ") + kinematics::joint_type_name(j->type) + "\n";
    text += "    parent: " + quoted(j->parent) + "\n";
    text += "    child: " + quoted(j->child) + "\n";
    const auto& o = j->origin;
    text += "    origin: {xyz: [" + length_term(o.xyz[0]) + ", " + length_term(o.xyz[1]) + ", " +
            length_term(o.xyz[2]) + "], rpy: " + triple(o.rpy[0], o.rpy[1], o.rpy[2]) + "}\n";
    if (j->type == JointType::kFixed) continue;
    text += "    axis: " + triple(j->axis[0], j->axis[1], j->axis[2]) + "\n";
    if (j->type == JointType::kContinuous) {
      text += "    limits: {velocity: " + number(j->velocity) + "}\n";
    } else {
      text += "    limits: {lower: " + number(j->lower) + ", upper: " + number(j->upper) +
              ", velocity: " + number(j->velocity) + "}\n";
    }
    if (j->has_mimic) {
      text += "    mimic: {joint: " + quoted(j->mimic.joint) +
              ", multiplier: " + number(j->mimic.multiplier) +
              ", offset: " + number(j->mimic.offset) + "}\n";
    }
  }
  text += "\ntips:\n  - name: " + quoted(options.tip) + "\n    link: " + quoted(options.tip) + "\n";
  out = std::move(text);
  return Status::ok();
}

}  // namespace ace::ik
