#include "pipeline/ik/arm_ik_impl.hpp"

namespace ace::ik {

template class ArmIk<5>;

}  // namespace ace::ik
