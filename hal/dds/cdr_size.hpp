#pragma once
// The exact XCDR1 payload size (after the 4-byte encapsulation header) of a sample, computed
// from the C struct without serialising it. The writer's pool of preallocated serialized samples
// needs it: a sample is re-serialised into a pooled buffer only when it fits, so an estimate
// that came out short would let Cyclone grow a buffer it does not own. XCDR1 aligns every
// primitive to its own size (8-byte doubles to 8), counted from the start of the payload.

#include <cstddef>

#include "hal/dds/dds.hpp"

namespace ace::dds {

// The payload size; 0 for a type this function does not cover.
std::size_t cdr_size(TypeId type, const void* sample) noexcept;

}  // namespace ace::dds
