#pragma once
// Generates pipeline/hand/int8_ranges.cpp (what it holds and why: pipeline/hand/int8_ranges.hpp).

#include <string>

namespace ace::bench {

// False with a message on stderr when a model or the video cannot be read.
bool write_int8_ranges(const std::string& video, const std::string& model_dir,
                       const std::string& out_path);

}  // namespace ace::bench
