#include "pipeline/ik/arm_ik_impl.hpp"

namespace ace::ik {

template class ArmIk<7>;

}  // namespace ace::ik
