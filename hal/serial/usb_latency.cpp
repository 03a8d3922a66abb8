#include "hal/serial/usb_latency.hpp"

#include <fstream>

namespace ace::serial {

LatencyTimerCheck check_latency_timer(const std::string& tty, const std::string& sysfs_root) {
  LatencyTimerCheck c;
  if (tty.rfind("ttyUSB", 0) != 0) return c;
  c.applies = true;
  const std::string file = sysfs_root + "/bus/usb-serial/devices/" + tty + "/latency_timer";
  std::ifstream in(file);
  int value = -1;
  if (!(in >> value)) {
    c.warning = "cannot read " + file + "; the USB latency timer of /dev/" + tty +
                " is unknown (FTDI default 16 ms adds up to 16 ms to every servo reply)";
    return c;
  }
  c.value_ms = value;
  if (value > 1) {
    c.warning = "USB latency timer of /dev/" + tty + " is " + std::to_string(value) +
                " ms (each servo reply can wait that long); set it to 1 ms now with\n"
                "  echo 1 | sudo tee " +
                file +
                "\nand permanently with a udev rule, e.g. /etc/udev/rules.d/99-dynamixel.rules:\n"
                "  ACTION==\"add\", SUBSYSTEM==\"usb-serial\", DRIVER==\"ftdi_sio\", "
                "ATTR{latency_timer}=\"1\"\n"
                "then: sudo udevadm control --reload-rules && sudo udevadm trigger";
  }
  return c;
}

}  // namespace ace::serial
