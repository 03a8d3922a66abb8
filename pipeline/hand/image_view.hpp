#pragma once
// A read-only view of a packed 8-bit RGB image owned by someone else (a camera buffer, a
// decoded video frame). Rows may be padded: stride is the byte distance between rows.

#include <cstddef>
#include <cstdint>

namespace ace::hand {

struct RgbImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::size_t stride = 0;  // bytes per row, >= 3 * width

  bool valid() const {
    return data != nullptr && width > 0 && height > 0 &&
           stride >= 3 * static_cast<std::size_t>(width);
  }
};

}  // namespace ace::hand
