#pragma once
#include <cstddef>

namespace ace {
// 64 bytes on the x86-64 hosts and the Cortex-A cores of the ARM64 boards we target.
// std::hardware_destructive_interference_size is avoided: GCC warns that its value may differ
// between translation units compiled with different tuning flags.
inline constexpr std::size_t kCacheLine = 64;
}  // namespace ace
