#pragma once
// Decodes a video file frame by frame into packed RGB through an `ffmpeg` child process: the
// offline source for replaying recordings through the hand pipeline (tests, benchmarks).
// open() allocates the frame buffer; next() only reads into it.

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "firmware_like/status.hpp"
#include "pipeline/hand/image_view.hpp"

namespace ace::hand {

class VideoFrames {
 public:
  VideoFrames() = default;
  ~VideoFrames();
  VideoFrames(const VideoFrames&) = delete;
  VideoFrames& operator=(const VideoFrames&) = delete;

  // Fails when ffprobe/ffmpeg are missing or the file has no decodable video stream.
  Status open(const std::string& path);
  // Reads the next frame; false at the end of the video (or on a decoding error).
  bool next();
  RgbImageView frame() const;
  int index() const { return index_; }  // of the frame last read, from 0
  void close();

 private:
  std::FILE* pipe_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  int index_ = -1;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace ace::hand
