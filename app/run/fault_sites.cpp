#include "app/run/fault_sites.hpp"

#include "app/run/pipeline.hpp"
#include "hal/robot/robot_error.hpp"

namespace ace::app {
namespace {

const char* const kSides[2] = {"left", "right"};

void add(std::string& out, const std::string& site) {
  if (!out.empty()) out += "; ";
  out += site;
}

std::string exo_sites(Pipeline& p, AppFault fault) {
  std::string out;
  for (int e = 0; e < 2; ++e) {
    const ExoStage* x = p.exo_stage(e);
    if (x == nullptr) continue;
    const ExoStage::Counts k = x->counts();
    const std::string where = std::string("exo ") + kSides[e] + ": ";
    if (fault == AppFault::ExoStale && k.stale_periods > 0) {
      add(out, where + std::to_string(k.stale_periods) + " stale periods");
    } else if (fault == AppFault::ExoBus && k.crc_errors + k.timeouts + k.missing_servo + k.other) {
      add(out, where + std::to_string(k.crc_errors) + " CRC errors, " + std::to_string(k.timeouts) +
                   " timeouts, " + std::to_string(k.missing_servo) + " with a missing servo, " +
                   std::to_string(k.other) + " other");
    } else if (fault == AppFault::SimLate && k.late_replies > 0) {
      add(out, where + std::to_string(k.late_replies) + " late replies");
    }
  }
  return out;
}

std::string robot_sites(Pipeline& p, AppFault fault) {
  std::string out;
  for (int r = 0; r < 2; ++r) {
    const RobotStage* s = p.robot_stage(r);
    if (s == nullptr) continue;
    const std::string where = std::string("robot ") + kSides[r] + ": ";
    switch (fault) {
      case AppFault::WatchdogHold:
        if (s->holds() > 0) add(out, where + std::to_string(s->holds()) + " hold cycles");
        break;
      case AppFault::EnableRefused:
        if (s->enable_refusal().count > 0) {
          add(out, where + std::to_string(s->enable_refusal().count) + " refusals");
        }
        break;
      case AppFault::RobotLinkLost:
      case AppFault::RobotState:
        if (s->link_lost()) add(out, where + robot::robot_error_name(s->link_error()));
        break;
      case AppFault::EStop:
        if (s->chain().estop_latched()) add(out, where + "stopped");
        break;
      default:
        break;
    }
  }
  return out;
}

std::string camera_sites(Pipeline& p) {
  std::string out;
  for (int e = 0; e < 2; ++e) {
    const HandStage* h = p.hand_stage(e);
    if (h == nullptr || h->feeder() == nullptr) continue;
    const std::uint64_t lost = h->feeder()->losses();
    if (lost == 0) continue;
    add(out, std::string("camera ") + kSides[e] + ": lost " + std::to_string(lost) +
                 (lost == 1 ? " time" : " times") +
                 (h->feeder()->camera_lost() ? ", lost now" : ""));
  }
  return out;
}

}  // namespace

std::string fault_sites(Pipeline& pipeline, AppFault fault) {
  switch (fault) {
    case AppFault::ExoStale:
    case AppFault::ExoBus:
    case AppFault::SimLate:
      return exo_sites(pipeline, fault);
    case AppFault::WatchdogHold:
    case AppFault::EnableRefused:
    case AppFault::RobotLinkLost:
    case AppFault::RobotState:
    case AppFault::EStop:
      return robot_sites(pipeline, fault);
    case AppFault::CameraLost:
      return camera_sites(pipeline);
    case AppFault::SphereClamped:
      return "mapping: " + std::to_string(pipeline.motion().outside_sphere_cycles()) +
             " cycles projected onto the sphere";
    default:
      return {};
  }
}

}  // namespace ace::app
