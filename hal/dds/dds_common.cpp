// The parts of the transport that need no Cyclone: type names and the participant's XML.

#include <cctype>

#include "hal/dds/dds.hpp"

namespace ace::dds {

const char* type_name(TypeId type) noexcept {
  switch (type) {
    case TypeId::GoLowCmd:
      return "unitree_go::msg::dds_::LowCmd_";
    case TypeId::GoLowState:
      return "unitree_go::msg::dds_::LowState_";
    case TypeId::GoMotorCmds:
      return "unitree_go::msg::dds_::MotorCmds_";
    case TypeId::GoMotorStates:
      return "unitree_go::msg::dds_::MotorStates_";
    case TypeId::HgLowCmd:
      return "unitree_hg::msg::dds_::LowCmd_";
    case TypeId::HgLowState:
      return "unitree_hg::msg::dds_::LowState_";
    case TypeId::RosBool:
      return "std_msgs::msg::dds_::Bool_";
    case TypeId::RosJointState:
      return "sensor_msgs::msg::dds_::JointState_";
    case TypeId::RosPoseStamped:
      return "geometry_msgs::msg::dds_::PoseStamped_";
    case TypeId::RosPoseArray:
      return "geometry_msgs::msg::dds_::PoseArray_";
    case TypeId::RosTFMessage:
      return "tf2_msgs::msg::dds_::TFMessage_";
    case TypeId::RosDiagnosticArray:
      return "diagnostic_msgs::msg::dds_::DiagnosticArray_";
  }
  return "?";
}

namespace {
bool looks_like_address(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c)) && c != '.') return false;
  }
  return true;
}
}  // namespace

std::string participant_xml(const ParticipantConfig& c) {
  std::string general, discovery;
  if (c.loopback_only) {
    // lo has no MULTICAST flag: discovery goes unicast to the local address, and every
    // participant on the host takes an index so that its ports are predictable.
    general =
        "<Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
        "<AllowMulticast>false</AllowMulticast>";
    discovery =
        "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
        "<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>"
        "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>";
  } else if (!c.interface.empty()) {
    general = std::string("<Interfaces><NetworkInterface ") +
              (looks_like_address(c.interface) ? "address=\"" : "name=\"") + c.interface +
              "\" priority=\"default\" multicast=\"default\"/></Interfaces>";
  }
  if (general.empty() && discovery.empty() && c.extra_xml.empty()) return "";
  std::string xml = "<CycloneDDS><Domain Id=\"any\">";
  if (!general.empty()) xml += "<General>" + general + "</General>";
  xml += discovery;
  xml += c.extra_xml;
  xml += "</Domain></CycloneDDS>";
  return xml;
}

}  // namespace ace::dds
