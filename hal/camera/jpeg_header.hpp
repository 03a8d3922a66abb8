#pragma once
// A bounds-checked walk over the markers of one JPEG image as a UVC camera sends it in an
// MJPEG stream: SOI, the segments up to the frame header (size, components, coding), the
// entropy-coded scans, and EOI. It runs before the decoder so that a frame of the wrong size,
// a truncated frame (a USB transfer cut short) or bytes that are no JPEG at all are rejected
// cheaply and without handing them to libjpeg. Allocation-free; never reads outside the input.

#include <cstddef>
#include <cstdint>

namespace ace::camera {

enum class JpegCheck : std::uint8_t {
  Ok,
  NoSoi,           // does not start with the FF D8 start-of-image marker
  Truncated,       // a segment or the scan runs past the end, or EOI is missing
  BadSegment,      // a segment length below 2, or a marker byte where none may be
  BadFrameHeader,  // SOF length, precision, size or component count inconsistent
  NoFrameHeader,   // a scan or EOI before any SOF
  Unsupported,     // lossless, arithmetic or hierarchical coding, or a DNL-defined height
};

const char* to_string(JpegCheck check) noexcept;

struct JpegInfo {
  int width = 0;
  int height = 0;
  int components = 0;
  int precision = 0;
  bool progressive = false;
  bool huffman_tables = false;  // DHT present (UVC cameras usually omit it: standard tables)
  int scans = 0;
  std::size_t end = 0;  // offset just past EOI (cameras may pad after it)
};

JpegCheck parse_jpeg_header(const std::uint8_t* data, std::size_t bytes, JpegInfo& out) noexcept;

}  // namespace ace::camera
