#include "hal/sim/mjcf_builder.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>

namespace ace::sim {

namespace {

constexpr double kLinkRadius = 0.03;

// Model names come from files: only letters, digits and "_-." reach the XML.
std::string xml_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                       c == '_' || c == '-' || c == '.';
    out += plain ? c : '_';
  }
  return out.empty() ? "arm" : out;
}

std::string vec3(const Eigen::Vector3d& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.9g %.9g %.9g", v.x(), v.y(), v.z());
  return buf;
}

std::string pose_attributes(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  char buf[96];
  std::snprintf(buf, sizeof buf, " quat=\"%.9g %.9g %.9g %.9g\"", q.w(), q.x(), q.y(), q.z());
  return " pos=\"" + vec3(t.translation()) + "\"" + buf;
}

// A capsule from this body's origin to `to` (a sphere when they coincide).
std::string link_geom(const Eigen::Vector3d& to, const char* material) {
  if (to.norm() < 1e-6) {
    return "<geom type=\"sphere\" size=\"" + std::to_string(kLinkRadius) + "\" material=\"" +
           material + "\"/>";
  }
  return "<geom type=\"capsule\" size=\"" + std::to_string(kLinkRadius * 0.8) +
         "\" fromto=\"0 0 0 " + vec3(to) + "\" material=\"" + material + "\"/>";
}

std::string gripper(int hand_joints, std::string& actuators) {
  std::string x =
      "<geom type=\"box\" size=\"0.02 0.05 0.015\" pos=\"0 0 0.015\" material=\"hand\"/>";
  if (hand_joints == 1) {
    for (const char* side : {"l", "r"}) {
      const double s = side[0] == 'l' ? 1.0 : -1.0;
      char body[512];
      std::snprintf(
          body, sizeof body,
          "<body name=\"finger_%s\" pos=\"0 %.4f 0.03\"><joint name=\"finger_%s\" "
          "type=\"slide\" axis=\"0 %.0f 0\" range=\"0 %.4f\" limited=\"true\" "
          "damping=\"5\"/><geom type=\"box\" size=\"0.008 0.006 0.025\" pos=\"0 0 0.025\" "
          "material=\"finger\"/></body>",
          side, 0.006 * s, side, s, kFingerTravel);
      x += body;
      actuators += std::string("<position joint=\"finger_") + side + "\" kp=\"200\"/>";
    }
    return x;
  }
  for (int k = 0; k < hand_joints; ++k) {
    const double y = -0.04 + 0.08 * (hand_joints == 1 ? 0.5 : k / double(hand_joints - 1));
    char body[512];
    std::snprintf(body, sizeof body,
                  "<body name=\"h%d\" pos=\"0 %.4f 0.03\"><joint name=\"h%d\" type=\"hinge\" "
                  "axis=\"0 1 0\" range=\"0 %.3f\" limited=\"true\" damping=\"0.5\"/>"
                  "<geom type=\"capsule\" size=\"0.007\" fromto=\"0 0 0 0 0 0.05\" "
                  "material=\"finger\"/></body>",
                  k, y, k, kFingerCurl);
    x += body;
    actuators += "<position joint=\"h" + std::to_string(k) + "\" kp=\"5\"/>";
  }
  return x;
}

}  // namespace

Status build_mjcf(const kinematics::Chain& chain, const MjcfOptions& options, std::string& xml) {
  if (chain.joints.empty()) return Status::error("mjcf: chain '" + chain.model_name + "' is empty");
  if (options.hand_joints < 0 || options.hand_joints > 12) {
    return Status::error("mjcf: hand_joints must lie in 0..12");
  }
  const double floor_z = options.floor_z;
  std::string pedestal;
  if (floor_z < -0.1) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "<geom type=\"cylinder\" size=\"0.09 %.4f\" pos=\"0 0 %.4f\" material=\"base\"/>",
                  -floor_z / 2.0, floor_z / 2.0);
    pedestal = buf;
  }

  std::string actuators;
  std::string body = "<body name=\"base\">" +
                     std::string("<geom type=\"cylinder\" size=\"0.06 0.02\" material=\"base\"/>") +
                     pedestal + link_geom(chain.joints.front().before.translation(), "link");
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    const kinematics::ChainJoint& j = chain.joints[i];
    const std::string name = "j" + std::to_string(i);
    const Eigen::Vector3d next = i + 1 < chain.joints.size()
                                     ? chain.joints[i + 1].before.translation()
                                     : chain.tip.translation();
    body += "<body name=\"" + name + "\"" + pose_attributes(j.before) + "><joint name=\"" + name +
            "\" type=\"" + (j.prismatic ? "slide" : "hinge") +
            "\" axis=\"0 0 1\" limited=\"false\" damping=\"20\" armature=\"0.1\"/>" +
            "<geom type=\"cylinder\" size=\"0.038 0.03\" material=\"joint\"/>" +
            link_geom(next, "link");
    actuators += "<position joint=\"" + name + "\" kp=\"400\"/>";
  }
  body += "<body name=\"tool\"" + pose_attributes(chain.tip) + ">";
  if (options.hand_joints > 0) body += gripper(options.hand_joints, actuators);
  body += "</body>";
  for (std::size_t i = 0; i < chain.joints.size(); ++i) body += "</body>";
  body += "</body>";

  char head[1024];
  std::snprintf(
      head, sizeof head,
      "<compiler angle=\"radian\"/>"
      "<option timestep=\"%.6g\" gravity=\"0 0 0\"/>"
      "<default><geom contype=\"0\" conaffinity=\"0\" density=\"500\"/></default>"
      "<visual><global offwidth=\"%d\" offheight=\"%d\"/><quality shadowsize=\"2048\"/></visual>"
      "<asset><texture name=\"grid\" type=\"2d\" builtin=\"checker\" width=\"512\" height=\"512\" "
      "rgb1=\".2 .3 .4\" rgb2=\".1 .15 .2\"/><material name=\"grid\" texture=\"grid\" "
      "texrepeat=\"8 8\" reflectance=\".1\"/>",
      options.timestep, options.offscreen_width, options.offscreen_height);
  xml = "<mujoco model=\"" + xml_name(chain.model_name) + "\">" + head;
  xml +=
      "<material name=\"base\" rgba=\".25 .25 .28 1\"/><material name=\"link\" rgba=\".85 .85 "
      ".88 1\"/><material name=\"joint\" rgba=\".3 .45 .8 1\"/><material name=\"hand\" rgba=\".2 "
      ".2 .2 1\"/><material name=\"finger\" rgba=\".9 .5 .1 1\"/></asset><worldbody>"
      "<light pos=\"0 0 3\" dir=\"0 0 -1\" directional=\"true\"/>"
      "<geom name=\"floor\" type=\"plane\" size=\"3 3 .1\" material=\"grid\" pos=\"0 0 " +
      std::to_string(floor_z) + "\"/>" + body + "</worldbody><actuator>" + actuators +
      "</actuator></mujoco>";
  return Status::ok();
}

}  // namespace ace::sim
