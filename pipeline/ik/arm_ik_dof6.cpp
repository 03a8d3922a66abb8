#include "pipeline/ik/arm_ik_impl.hpp"

namespace ace::ik {

template class ArmIk<6>;

}  // namespace ace::ik
