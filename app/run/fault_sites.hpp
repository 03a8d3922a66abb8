#pragma once
// Where a fault of the run happened, for the operator console: each arm or device it concerns
// with that site's own count, from the stages' counters ("exo right: 3 CRC errors, 1 timeout";
// "robot left: 120 hold cycles"). Empty for faults the pipeline counts as a whole. Any thread
// but the loops' (allocates); reads only atomics and counters the stages publish.

#include <string>

#include "app/run/app_faults.hpp"

namespace ace::app {

class Pipeline;

std::string fault_sites(Pipeline& pipeline, AppFault fault);

}  // namespace ace::app
