#include "pipeline/ik/arm_ik.hpp"

namespace ace::ik {

const char* ik_status_name(IkStatus status) {
  switch (status) {
    case IkStatus::kConverged:
      return "converged";
    case IkStatus::kBestEffort:
      return "best effort";
    case IkStatus::kUnreachable:
      return "unreachable";
    case IkStatus::kInvalid:
      return "invalid input";
  }
  return "?";
}

}  // namespace ace::ik
