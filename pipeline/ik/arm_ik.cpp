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

// Instantiated here so every arm size compiles with the project's warnings.
template class ArmIk<4>;
template class ArmIk<5>;
template class ArmIk<6>;
template class ArmIk<7>;

}  // namespace ace::ik
