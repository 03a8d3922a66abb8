#include "test/vm_v4l2/vivid_util.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "hal/camera/v4l2_probe.hpp"

#include <CppUTest/TestHarness.h>

namespace ace::camera::test {
namespace {

constexpr const char* kDriverDir = "/sys/bus/platform/drivers/vivid/";

std::string write_sysfs(const std::string& path, const std::string& value) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return path + ": " + std::strerror(errno);
  const ssize_t n = ::write(fd, value.data(), value.size());
  const int err = errno;
  ::close(fd);
  if (n != static_cast<ssize_t>(value.size())) return path + ": " + std::strerror(err);
  return "";
}

}  // namespace

std::string vivid_capture_node() {
  const std::string node = find_node_by_name("vivid-000-vid-cap");
  if (node.empty()) FAIL("no vivid capture node (is the vivid module loaded in the test VM?)");
  return node;
}

std::string vivid_output_node() {
  for (const VideoNode& n : list_video_nodes()) {
    if (n.name == "vivid-000-vid-out") return n.path;
  }
  FAIL("no vivid output node");
  return "";
}

std::string set_control_by_name(const std::string& node, const char* name, std::int32_t value) {
  const int fd = ::open(node.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return node + ": " + std::strerror(errno);
  std::string error = std::string("no control named ") + name;
  v4l2_queryctrl q{};
  q.id = V4L2_CTRL_FLAG_NEXT_CTRL;
  while (::ioctl(fd, VIDIOC_QUERYCTRL, &q) == 0) {
    if (std::strncmp(reinterpret_cast<const char*>(q.name), name, sizeof q.name) == 0) {
      v4l2_control c{};
      c.id = q.id;
      c.value = value;
      error = ::ioctl(fd, VIDIOC_S_CTRL, &c) == 0
                  ? ""
                  : std::string("VIDIOC_S_CTRL: ") + std::strerror(errno);
      break;
    }
    q.id |= V4L2_CTRL_FLAG_NEXT_CTRL;
  }
  ::close(fd);
  return error;
}

std::string vivid_unbind() {
  return write_sysfs(std::string(kDriverDir) + "unbind", "vivid.0");
}
std::string vivid_bind() {
  return write_sysfs(std::string(kDriverDir) + "bind", "vivid.0");
}

std::string wait_for_capture_node(Nanos timeout) {
  const Nanos end = monotonic_now() + timeout;
  while (monotonic_now() < end) {
    const std::string node = find_node_by_name("vivid-000-vid-cap");
    if (!node.empty()) return node;
    usleep(20000);
  }
  return "";
}

double period_seconds(std::uint32_t num, std::uint32_t den) {
  return den == 0 ? 0.0 : static_cast<double>(num) / static_cast<double>(den);
}

}  // namespace ace::camera::test
