#pragma once
// Discovery of V4L2 capture devices: the video nodes present, what each one is (QUERYCAP), and
// what a capture node offers (ENUM_FMT, ENUM_FRAMESIZES, ENUM_FRAMEINTERVALS). Set-up code:
// it allocates and is never called from a capture loop.

#include <cstdint>
#include <string>
#include <vector>

#include "firmware_like/status.hpp"

namespace ace::camera {

struct VideoNode {
  std::string path;      // /dev/videoN
  std::string name;      // the kernel's node name (sysfs), e.g. "vivid-000-vid-cap"
  std::string driver;    // QUERYCAP driver, e.g. "uvcvideo"
  std::string card;      // QUERYCAP card, e.g. "HD Pro Webcam C920"
  std::string bus_info;  // e.g. "usb-0000:00:14.0-1"
  std::uint32_t device_caps = 0;
  bool capture = false;                   // video capture with streaming I/O: usable by V4l2Camera
  std::vector<std::string> stable_names;  // /dev/v4l/by-id and by-path links to this node
  std::string error;                      // why the node could not be queried (empty when it could)
};

struct FrameInterval {
  std::uint32_t num = 0;  // seconds per frame = num / den
  std::uint32_t den = 0;
};

struct FrameSizeInfo {
  int width = 0;
  int height = 0;
  // Discrete intervals; for stepwise/continuous ranges the minimum and maximum interval.
  std::vector<FrameInterval> intervals;
  bool interval_range = false;
};

struct FormatInfo {
  std::uint32_t fourcc = 0;
  std::string description;
  bool compressed = false;
  // Discrete sizes; for a stepwise range its minimum and maximum.
  std::vector<FrameSizeInfo> sizes;
  bool size_range = false;
};

// Every /dev/video* node, sorted by number, each with its QUERYCAP answer (or error).
std::vector<VideoNode> list_video_nodes(const std::string& dev_dir = "/dev");
// QUERYCAP of one node.
Status query_node(const std::string& path, VideoNode& out);
// The formats, sizes and intervals a capture node offers.
Status query_formats(const std::string& path, std::vector<FormatInfo>& out);
// "YUYV" for a fourcc, '?' for unprintable bytes.
std::string fourcc_text(std::uint32_t code);
// The first capture node whose kernel name is `name` (sysfs), or "" when there is none.
std::string find_node_by_name(const std::string& name);

}  // namespace ace::camera
