#pragma once
// Episode metadata that people type or clients send (the task, the operator): plain text, so
// that what was accepted is what every episode and export says. Valid UTF-8 (the HDF5
// attributes are UTF-8 strings), no control characters (a NUL would end the stored string
// early, a newline would split a LeRobot tasks record), at most kMaxMetadataText bytes.

#include <cstddef>
#include <string>

#include "firmware_like/status.hpp"

namespace ace::recorder {

inline constexpr std::size_t kMaxMetadataText = 256;

// `what` names the field in the message ("task", "operator name").
Status check_metadata_text(const std::string& text, const char* what);

}  // namespace ace::recorder
