#pragma once
// The frame size a JPEG stream declares, read from its start-of-frame marker without decoding
// it, so that `ace episode check` can vouch for every stored frame in any build (also without
// OpenCV) at the cost of reading the headers only.

#include <cstddef>
#include <cstdint>

namespace ace::recorder {

// True when `data` starts like a JPEG (SOI) and has a start-of-frame segment before its scan;
// width and height are then the declared frame size.
bool jpeg_frame_size(const std::uint8_t* data, std::size_t size, int& width, int& height) noexcept;

}  // namespace ace::recorder
