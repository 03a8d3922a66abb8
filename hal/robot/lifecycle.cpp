#include "hal/robot/lifecycle.hpp"

namespace ace::robot {

const char* lifecycle_name(Lifecycle s) noexcept {
  switch (s) {
    case Lifecycle::Unconfigured:
      return "unconfigured";
    case Lifecycle::Inactive:
      return "inactive";
    case Lifecycle::Active:
      return "active";
    case Lifecycle::Error:
      return "error";
    case Lifecycle::Finalized:
      return "finalized";
  }
  return "unknown";
}

}  // namespace ace::robot
