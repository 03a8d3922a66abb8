#include "app/run/web_cameras.hpp"

#include <utility>
#include <vector>

#include "app/run/json_out.hpp"
#include "app/run/pipeline.hpp"
#include "pipeline/recorder/jpeg_codec.hpp"

namespace ace::app {

namespace {

void append_base64(std::string& out, const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += kAlphabet[v & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = bytes[i] << 16;
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (bytes[i] << 16) | (bytes[i + 1] << 8);
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += kAlphabet[(v >> 6) & 63];
    out += '=';
  }
}

}  // namespace

void WebCameras::attach(Pipeline& pipeline) {
  for (int e = 0; e < 2; ++e) {
    HandStage* stage = pipeline.hand_stage(e);
    if (stage == nullptr) continue;
    Camera& c = cameras_[static_cast<std::size_t>(e)];
    c.present = true;
    const HandSource source = stage->settings().source;
    c.source = source == HandSource::video    ? "video"
               : source == HandSource::camera ? "camera"
                                              : "scripted";
    c.channel = pipeline.enable_camera_preview(e, kPreviewInterval);
    if (c.channel != nullptr && !preview_) preview_ = std::make_unique<CameraPreview>();
  }
}

void WebCameras::compress(Camera& camera) {
  if (camera.channel == nullptr || !camera.channel->read_new(*preview_)) return;
  CameraPreview& p = *preview_;
  // encode_jpeg hands its bytes to OpenCV as they are (the recorder's files keep RGB for
  // cv2.imdecode); a browser decodes a JPEG as a true-colour image, so swap to OpenCV's BGR.
  for (std::size_t i = 0; i < static_cast<std::size_t>(3 * p.width * p.height); i += 3) {
    std::swap(p.rgb[i], p.rgb[i + 2]);
  }
  std::string json;
  json_out::field(json += '{', "frame", static_cast<std::uint64_t>(p.frame));
  json_out::field(json, "width", static_cast<double>(p.width));
  json_out::field(json, "height", static_cast<double>(p.height));
  json_out::field(json, "present", p.present);
  json_out::key(json, "landmarks");
  double landmarks[42];
  for (std::size_t i = 0; i < 42; ++i) landmarks[i] = p.landmarks[i];
  json_out::numbers(json, landmarks, p.present ? 42 : 0);
  std::vector<std::uint8_t> jpeg;
  const Status s = recorder::encode_jpeg(p.rgb.data(), static_cast<std::size_t>(p.width),
                                         static_cast<std::size_t>(p.height), kJpegQuality, jpeg);
  if (s) {
    json_out::key(json, "jpeg");
    json += '"';
    append_base64(json, jpeg);
    json += '"';
  } else {
    json_out::field(json, "note", s.message());
  }
  camera.json = json.substr(1);  // the fields, without the brace opened for the first comma
}

void WebCameras::append_json(std::string& out) {
  const Nanos now = monotonic_now();
  if (now - last_compressed_ >= kPreviewInterval) {
    last_compressed_ = now;
    for (Camera& c : cameras_) compress(c);
  }
  json_out::key(out, "cameras");
  out += '[';
  for (int e = 0; e < 2; ++e) {
    const Camera& c = cameras_[static_cast<std::size_t>(e)];
    if (!c.present) continue;
    if (out.back() != '[') out += ',';
    out += '{';
    json_out::field(out, "arm", std::string(e == 0 ? "left" : "right"));
    json_out::field(out, "source", c.source);
    if (!c.json.empty()) {
      out += ',';
      out += c.json;
    }
    out += '}';
  }
  out += ']';
}

}  // namespace ace::app
