#include "hal/camera/v4l2_probe.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "hal/camera/v4l2_ioctl.hpp"

namespace ace::camera {
namespace {

namespace fs = std::filesystem;

// A node number from "videoN", or -1 for other names.
int video_number(const std::string& file) {
  if (file.size() <= 5 || file.compare(0, 5, "video") != 0) return -1;
  int n = 0;
  for (std::size_t i = 5; i < file.size(); ++i) {
    if (file[i] < '0' || file[i] > '9' || n > 100000) return -1;
    n = n * 10 + (file[i] - '0');
  }
  return n;
}

std::string text_of(const __u8* bytes, std::size_t size) {
  const auto* c = reinterpret_cast<const char*>(bytes);
  return std::string(c, strnlen(c, size));
}

std::string sysfs_name(const std::string& node_file) {
  std::ifstream in("/sys/class/video4linux/" + node_file + "/name");
  std::string name;
  std::getline(in, name);
  return name;
}

// Symlinks under /dev/v4l/by-id and /dev/v4l/by-path that resolve to `path` (udev makes them;
// a system without udev has none).
std::vector<std::string> stable_names_of(const std::string& path) {
  std::vector<std::string> names;
  std::error_code ec;
  const fs::path target = fs::canonical(path, ec);
  if (ec) return names;
  for (const char* dir : {"/dev/v4l/by-id", "/dev/v4l/by-path"}) {
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      std::error_code ec2;
      if (fs::canonical(entry.path(), ec2) == target && !ec2) names.push_back(entry.path());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

class Fd {
 public:
  explicit Fd(const std::string& path)
      : fd_(::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC)) {}
  ~Fd() {
    if (fd_ >= 0) ::close(fd_);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

void query_intervals(int fd, std::uint32_t fourcc, FrameSizeInfo& size) {
  v4l2_frmivalenum ival{};
  ival.pixel_format = fourcc;
  ival.width = static_cast<std::uint32_t>(size.width);
  ival.height = static_cast<std::uint32_t>(size.height);
  for (ival.index = 0; ival.index < 256 && xioctl(fd, VIDIOC_ENUM_FRAMEINTERVALS, &ival) == 0;
       ++ival.index) {
    if (ival.type == V4L2_FRMIVAL_TYPE_DISCRETE) {
      size.intervals.push_back({ival.discrete.numerator, ival.discrete.denominator});
    } else {
      size.interval_range = true;
      size.intervals.push_back({ival.stepwise.min.numerator, ival.stepwise.min.denominator});
      size.intervals.push_back({ival.stepwise.max.numerator, ival.stepwise.max.denominator});
      break;
    }
  }
}

}  // namespace

std::string fourcc_text(std::uint32_t code) {
  std::string s(4, ' ');
  for (int i = 0; i < 4; ++i) {
    const char c = static_cast<char>((code >> (8 * i)) & 0xFF);
    s[static_cast<std::size_t>(i)] = (c >= 32 && c < 127) ? c : '?';
  }
  return s;
}

Status query_node(const std::string& path, VideoNode& out) {
  out.path = path;
  const Fd fd(path);
  if (fd.get() < 0) {
    const int err = errno;
    return Status::error(path + ": cannot open: " + std::strerror(err));
  }
  v4l2_capability cap{};
  if (xioctl(fd.get(), VIDIOC_QUERYCAP, &cap) < 0) {
    const int err = errno;
    return Status::error(path + ": not a V4L2 device (VIDIOC_QUERYCAP: " + std::strerror(err) +
                         ")");
  }
  out.driver = text_of(cap.driver, sizeof cap.driver);
  out.card = text_of(cap.card, sizeof cap.card);
  out.bus_info = text_of(cap.bus_info, sizeof cap.bus_info);
  out.device_caps =
      (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
  out.capture = (out.device_caps & V4L2_CAP_VIDEO_CAPTURE) != 0 &&
                (out.device_caps & V4L2_CAP_STREAMING) != 0;
  out.stable_names = stable_names_of(path);
  return Status::ok();
}

std::vector<VideoNode> list_video_nodes(const std::string& dev_dir) {
  std::vector<std::pair<int, std::string>> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dev_dir, ec)) {
    const std::string file = entry.path().filename();
    const int n = video_number(file);
    if (n >= 0) files.emplace_back(n, file);
  }
  std::sort(files.begin(), files.end());
  std::vector<VideoNode> nodes;
  for (const auto& [n, file] : files) {
    VideoNode node;
    node.name = sysfs_name(file);
    if (Status s = query_node(dev_dir + "/" + file, node); !s) node.error = s.message();
    nodes.push_back(std::move(node));
  }
  return nodes;
}

Status query_formats(const std::string& path, std::vector<FormatInfo>& out) {
  out.clear();
  const Fd fd(path);
  if (fd.get() < 0) {
    const int err = errno;
    return Status::error(path + ": cannot open: " + std::strerror(err));
  }
  v4l2_fmtdesc desc{};
  desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  for (desc.index = 0; desc.index < 512 && xioctl(fd.get(), VIDIOC_ENUM_FMT, &desc) == 0;
       ++desc.index) {
    FormatInfo f;
    f.fourcc = desc.pixelformat;
    f.description = text_of(desc.description, sizeof desc.description);
    f.compressed = (desc.flags & V4L2_FMT_FLAG_COMPRESSED) != 0;
    v4l2_frmsizeenum size{};
    size.pixel_format = desc.pixelformat;
    for (size.index = 0; size.index < 256 && xioctl(fd.get(), VIDIOC_ENUM_FRAMESIZES, &size) == 0;
         ++size.index) {
      FrameSizeInfo s;
      if (size.type == V4L2_FRMSIZE_TYPE_DISCRETE) {
        s.width = static_cast<int>(size.discrete.width);
        s.height = static_cast<int>(size.discrete.height);
        query_intervals(fd.get(), desc.pixelformat, s);
        f.sizes.push_back(std::move(s));
      } else {
        f.size_range = true;
        s.width = static_cast<int>(size.stepwise.min_width);
        s.height = static_cast<int>(size.stepwise.min_height);
        query_intervals(fd.get(), desc.pixelformat, s);
        f.sizes.push_back(std::move(s));
        FrameSizeInfo largest;
        largest.width = static_cast<int>(size.stepwise.max_width);
        largest.height = static_cast<int>(size.stepwise.max_height);
        query_intervals(fd.get(), desc.pixelformat, largest);
        f.sizes.push_back(std::move(largest));
        break;
      }
    }
    out.push_back(std::move(f));
  }
  if (out.empty()) {
    return Status::error(path +
                         " lists no capture formats (VIDIOC_ENUM_FMT); it is not a "
                         "video capture node");
  }
  return Status::ok();
}

std::string find_node_by_name(const std::string& name) {
  for (const VideoNode& node : list_video_nodes()) {
    if (node.name == name && node.capture) return node.path;
  }
  return "";
}

}  // namespace ace::camera
