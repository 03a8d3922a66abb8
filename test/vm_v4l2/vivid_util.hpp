#pragma once
// Helpers for the tests against the kernel's vivid driver in the test VM: finding its nodes by
// their kernel names, pressing its controls, and unbinding/rebinding the platform device the
// way a USB camera vanishes and comes back.

#include <cstdint>
#include <string>

#include "firmware_like/clock.hpp"

namespace ace::camera::test {

// The vivid capture node (/dev/videoN named "vivid-000-vid-cap"); fails the test when absent.
std::string vivid_capture_node();
// The vivid video output node, which is not a capture device.
std::string vivid_output_node();
// Sets a control found by its name (e.g. "Disconnect") through a separate handle; returns
// an error message or "".
std::string set_control_by_name(const std::string& node, const char* name, std::int32_t value);
// Unbinds / binds the vivid platform device ("vivid.0"); returns an error message or "".
std::string vivid_unbind();
std::string vivid_bind();
// Waits (bounded) until the vivid capture node exists again; returns its path or "".
std::string wait_for_capture_node(Nanos timeout);
// Seconds per frame of a negotiated interval.
double period_seconds(std::uint32_t num, std::uint32_t den);

}  // namespace ace::camera::test
