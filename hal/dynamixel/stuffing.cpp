#include "hal/dynamixel/stuffing.hpp"

#include "hal/dynamixel/protocol.hpp"

namespace ace::dxl {
namespace {

bool ends_header_at(std::span<const std::uint8_t> b, std::size_t i) {
  return i >= 2 && b[i] == kHeader2 && b[i - 1] == kHeader1 && b[i - 2] == kHeader0;
}

}  // namespace

std::size_t stuffing_overhead(std::span<const std::uint8_t> raw) noexcept {
  std::size_t n = 0;
  for (std::size_t i = 2; i < raw.size(); ++i) n += ends_header_at(raw, i) ? 1 : 0;
  return n;
}

std::size_t stuff_in_place(std::span<std::uint8_t> buf, std::size_t length) noexcept {
  if (length > buf.size()) return 0;
  const std::size_t extra = stuffing_overhead(buf.first(length));
  const std::size_t stuffed = length + extra;
  if (stuffed > buf.size()) return 0;
  // Walk backwards so every source byte is read before its slot is overwritten.
  std::size_t dst = stuffed;
  for (std::size_t src = length; src-- > 0;) {
    const bool header_end = ends_header_at(std::span<const std::uint8_t>(buf.data(), length), src);
    buf[--dst] = buf[src];
    if (header_end) buf[--dst] = kStuffByte;
  }
  return stuffed;
}

std::size_t unstuff(std::span<const std::uint8_t> in, std::span<std::uint8_t> out) noexcept {
  std::size_t n = 0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (i >= 3 && in[i] == kStuffByte && in[i - 1] == kHeader2 && in[i - 2] == kHeader1 &&
        in[i - 3] == kHeader0) {
      // The FD right after FF FF FD is the stuffing byte. The look-back sees the stuffed stream,
      // and the byte two before a stuffing FD is FD, so a stuffed run never matches twice.
      continue;
    }
    if (n >= out.size()) return 0;
    out[n++] = in[i];
  }
  return n;
}

}  // namespace ace::dxl
