#include "pipeline/ik/arm_ik_impl.hpp"

namespace ace::ik {

template class ArmIk<4>;

}  // namespace ace::ik
