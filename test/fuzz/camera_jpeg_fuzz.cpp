// libFuzzer target: MJPEG frames from a camera are external bytes. The marker walk must never
// read outside the input and must report an image only when its invariants hold; a frame it
// accepts at a small size goes on through the decoder (libjpeg inside OpenCV), which must not
// crash either.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "hal/camera/jpeg_header.hpp"
#include "hal/camera/mjpeg_decoder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace ace::camera;
  // A copy of exactly `size` bytes, so the sanitizer sees any read past the end.
  const std::vector<std::uint8_t> frame(data, data + size);
  JpegInfo info;
  const JpegCheck check = parse_jpeg_header(frame.data(), frame.size(), info);
  if (check != JpegCheck::Ok) return 0;
  if (info.width <= 0 || info.height <= 0 || info.end < 4 || info.end > size || info.scans < 1 ||
      (info.components != 1 && info.components != 3) || info.precision != 8) {
    std::abort();
  }
  if (static_cast<long>(info.width) * info.height > 256 * 256 || !MjpegDecoder::available()) {
    return 0;
  }
  MjpegDecoder decoder;
  if (!decoder.open(info.width, info.height)) return 0;
  std::vector<std::uint8_t> out(static_cast<std::size_t>(info.width) * info.height * 3);
  const DecodeResult r =
      decoder.decode(frame.data(), frame.size(), {out.data(), out.size(), info.width * 3}, false);
  if (r == DecodeResult::WrongSize) std::abort();  // the header said this size
  return 0;
}
