#include "hal/camera/jpeg_header.hpp"

namespace ace::camera {
namespace {

constexpr std::uint8_t kSoi = 0xD8, kEoi = 0xD9, kSos = 0xDA, kDht = 0xC4, kTem = 0x01;

bool is_rst(std::uint8_t m) noexcept {
  return m >= 0xD0 && m <= 0xD7;
}
// Start-of-frame markers: C0..CF except DHT (C4), JPG (C8) and DAC (CC).
bool is_sof(std::uint8_t m) noexcept {
  return m >= 0xC0 && m <= 0xCF && m != kDht && m != 0xC8 && m != 0xCC;
}

unsigned be16(const std::uint8_t* p) noexcept {
  return static_cast<unsigned>(p[0]) << 8 | p[1];
}

JpegCheck parse_sof(std::uint8_t marker, const std::uint8_t* seg, std::size_t len,
                    JpegInfo& out) noexcept {
  // seg points past the length field; len counts the bytes after it.
  if (len < 6) return JpegCheck::BadFrameHeader;
  const int components = seg[5];
  if (components != 1 && components != 3) return JpegCheck::BadFrameHeader;
  if (len != 6 + 3 * static_cast<std::size_t>(components)) return JpegCheck::BadFrameHeader;
  if (marker != 0xC0 && marker != 0xC1 && marker != 0xC2) return JpegCheck::Unsupported;
  out.precision = seg[0];
  if (out.precision != 8) return JpegCheck::Unsupported;
  out.height = static_cast<int>(be16(seg + 1));
  out.width = static_cast<int>(be16(seg + 3));
  if (out.height == 0) return JpegCheck::Unsupported;  // height given later by DNL
  if (out.width == 0) return JpegCheck::BadFrameHeader;
  out.components = components;
  out.progressive = marker == 0xC2;
  return JpegCheck::Ok;
}

}  // namespace

const char* to_string(JpegCheck check) noexcept {
  switch (check) {
    case JpegCheck::Ok:
      return "ok";
    case JpegCheck::NoSoi:
      return "not a JPEG image (no start-of-image marker)";
    case JpegCheck::Truncated:
      return "truncated JPEG image";
    case JpegCheck::BadSegment:
      return "malformed JPEG segment";
    case JpegCheck::BadFrameHeader:
      return "malformed JPEG frame header";
    case JpegCheck::NoFrameHeader:
      return "JPEG image without a frame header";
    case JpegCheck::Unsupported:
      return "unsupported JPEG coding (lossless, arithmetic, hierarchical or not 8-bit)";
  }
  return "?";
}

JpegCheck parse_jpeg_header(const std::uint8_t* data, std::size_t bytes, JpegInfo& out) noexcept {
  out = JpegInfo{};
  if (data == nullptr || bytes < 2 || data[0] != 0xFF || data[1] != kSoi) return JpegCheck::NoSoi;
  bool have_frame = false;
  std::size_t i = 2;
  for (;;) {
    // A marker: one or more FF fill bytes, then the code.
    if (i >= bytes) return JpegCheck::Truncated;
    if (data[i] != 0xFF) return JpegCheck::BadSegment;
    while (i < bytes && data[i] == 0xFF) ++i;
    if (i >= bytes) return JpegCheck::Truncated;
    const std::uint8_t marker = data[i++];
    if (marker == 0x00 || marker == kSoi) return JpegCheck::BadSegment;
    if (marker == kEoi) {
      if (!have_frame || out.scans == 0) return JpegCheck::NoFrameHeader;
      out.end = i;
      return JpegCheck::Ok;
    }
    if (is_rst(marker) || marker == kTem) continue;  // no length field
    if (bytes - i < 2) return JpegCheck::Truncated;
    const std::size_t len = be16(data + i);
    if (len < 2) return JpegCheck::BadSegment;
    if (bytes - i < len) return JpegCheck::Truncated;
    const std::uint8_t* seg = data + i + 2;
    const std::size_t seg_len = len - 2;
    i += len;
    if (is_sof(marker)) {
      if (have_frame) return JpegCheck::BadFrameHeader;
      if (const JpegCheck c = parse_sof(marker, seg, seg_len, out); c != JpegCheck::Ok) return c;
      have_frame = true;
    } else if (marker == kDht) {
      out.huffman_tables = true;
    } else if (marker == kSos) {
      if (!have_frame) return JpegCheck::NoFrameHeader;
      if (seg_len < 1 || seg_len != 4 + 2 * static_cast<std::size_t>(seg[0]) || seg[0] == 0 ||
          seg[0] > 4) {
        return JpegCheck::BadSegment;
      }
      ++out.scans;
      // Entropy-coded data: FF is followed by a stuffed 00 or a restart marker; any other
      // code after FF is the next marker.
      for (;;) {
        while (i < bytes && data[i] != 0xFF) ++i;
        if (i + 1 >= bytes) return JpegCheck::Truncated;
        const std::uint8_t next = data[i + 1];
        if (next == 0x00 || is_rst(next)) {
          i += 2;
          continue;
        }
        if (next == 0xFF) {  // fill byte before a marker
          ++i;
          continue;
        }
        break;
      }
    }
  }
}

}  // namespace ace::camera
