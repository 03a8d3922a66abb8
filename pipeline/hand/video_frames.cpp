#include "pipeline/hand/video_frames.hpp"

#include <array>

namespace ace::hand {
namespace {

// Paths go to a shell: single quotes, with embedded quotes closed and escaped.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

}  // namespace

VideoFrames::~VideoFrames() {
  close();
}

void VideoFrames::close() {
  if (pipe_ != nullptr) pclose(pipe_);
  pipe_ = nullptr;
  index_ = -1;
}

Status VideoFrames::open(const std::string& path) {
  close();
  const std::string probe =
      "ffprobe -v error -select_streams v:0 -show_entries stream=width,height "
      "-of csv=p=0:s=x " +
      shell_quote(path) + " 2>/dev/null";
  std::FILE* p = popen(probe.c_str(), "r");
  if (p == nullptr) return Status::error("video " + path + ": cannot run ffprobe");
  std::array<char, 64> line{};
  const bool got = std::fgets(line.data(), static_cast<int>(line.size()), p) != nullptr;
  const int rc = pclose(p);
  int w = 0, h = 0;
  if (!got || rc != 0 || std::sscanf(line.data(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 ||
      w > 16384 || h > 16384) {
    return Status::error("video " + path +
                         ": ffprobe found no video stream (is ffmpeg installed?)");
  }
  const std::string decode = "ffmpeg -nostdin -v error -i " + shell_quote(path) +
                             " -f rawvideo -pix_fmt rgb24 - 2>/dev/null";
  pipe_ = popen(decode.c_str(), "r");
  if (pipe_ == nullptr) return Status::error("video " + path + ": cannot run ffmpeg");
  width_ = w;
  height_ = h;
  buffer_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0);
  return Status::ok();
}

bool VideoFrames::next() {
  if (pipe_ == nullptr) return false;
  if (std::fread(buffer_.data(), 1, buffer_.size(), pipe_) != buffer_.size()) return false;
  ++index_;
  return true;
}

RgbImageView VideoFrames::frame() const {
  return {buffer_.data(), width_, height_, 3 * static_cast<std::size_t>(width_)};
}

}  // namespace ace::hand
