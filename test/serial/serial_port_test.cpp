#include "hal/serial/serial_port.hpp"

#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "firmware_like/alloc_guard.hpp"
#include "hal/serial/pty.hpp"
#include "hal/serial/termios2_rate.hpp"

// CppUTest last: its leak-detector macros redefine operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace ace::serial;
using ace::Status;

namespace {

std::int64_t in_ms(int ms) {
  return monotonic_ns() + static_cast<std::int64_t>(ms) * 1'000'000;
}

struct TempDir {
  std::string path;
  TempDir() {
    char tmpl[] = "/tmp/ace-serial-test-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

bool contains(const std::string& s, const char* part) {
  return s.find(part) != std::string::npos;
}

}  // namespace

TEST_GROUP(SerialPort) {
  PtyMaster pty;
  SerialPort port;
  void setup() override {
    CHECK_TRUE(pty.open().is_ok());
  }
};

TEST(SerialPort, BytesFlowBothWays) {
  Status s = port.open(pty.slave_path(), SerialOptions{115200});
  CHECK_TEXT(s.is_ok(), s.message().c_str());
  const std::uint8_t req[] = {1, 2, 3, 0xFF};
  CHECK_TRUE(port.write_all(req, in_ms(100)).ok());
  std::array<std::uint8_t, 8> got{};
  std::size_t n = 0;
  while (n < 4) {
    const ssize_t r = ::read(pty.fd(), got.data() + n, got.size() - n);
    if (r > 0) n += static_cast<std::size_t>(r);
  }
  MEMCMP_EQUAL(req, got.data(), 4);
  const std::uint8_t reply[] = {9, 8, 7};
  CHECK_EQUAL(3, ::write(pty.fd(), reply, 3));
  std::size_t m = 0;
  while (m < 3) {
    const IoResult r = port.read_some(std::span(got).subspan(m), in_ms(1000));
    CHECK_TRUE(r.ok());
    m += r.bytes;
  }
  MEMCMP_EQUAL(reply, got.data(), 3);
}

TEST(SerialPort, StandardRateIsRawAndReadsBack) {
  CHECK_TRUE(port.open(pty.slave_path(), SerialOptions{115200}).is_ok());
  termios t{};
  CHECK_EQUAL(0, tcgetattr(port.fd(), &t));
  CHECK_EQUAL(B115200, cfgetospeed(&t));
  CHECK_EQUAL(CS8, t.c_cflag & CSIZE);
  CHECK_EQUAL(0u, t.c_cflag & (PARENB | CSTOPB));
  CHECK_EQUAL(0u, t.c_lflag & (ICANON | ECHO | ISIG));
  CHECK_EQUAL(115200u, port.baud());
}

TEST(SerialPort, NonStandardRateThroughBother) {
  const Status s = port.open(pty.slave_path(), SerialOptions{250000});
  std::uint32_t rate = 0;
  if (!s.is_ok()) {
    // Only a system without termios2 (qemu-user) may refuse, and it must say why.
    STRCMP_CONTAINS("no termios2", s.message().c_str());
    return;
  }
  CHECK_EQUAL(0, get_rate_termios2(port.fd(), rate));
  CHECK_EQUAL(250000u, rate);
}

TEST(SerialPort, OpensThroughSymlinkAndReportsBothNames) {
  TempDir dir;
  const std::string link = dir.path + "/usb-FTDI_USB__-__Serial_Converter_TEST-if00-port0";
  CHECK_EQUAL(0, symlink(pty.slave_path().c_str(), link.c_str()));
  CHECK_TRUE(port.open(link, SerialOptions{1000000}).is_ok());
  STRCMP_EQUAL(link.c_str(), port.requested_path().c_str());
  STRCMP_EQUAL(pty.slave_path().c_str(), port.device_path());
  CHECK_FALSE(port.latency_timer().applies);
}

TEST(SerialPort, MissingDeviceSaysSoAndHowToFind) {
  TempDir dir;
  Status s = port.open(dir.path + "/usb-FTDI-gone", SerialOptions{57600});
  CHECK_FALSE(s.is_ok());
  CHECK_TEXT(contains(s.message(), "no such device"), s.message().c_str());
  CHECK_TEXT(contains(s.message(), "/dev/serial/by-id"), s.message().c_str());
  CHECK_TEXT(contains(s.message(), "usb-FTDI-gone"), s.message().c_str());
}

TEST(SerialPort, PermissionAdviceNamesTheGroup) {
  // Tests may run as root, where open() never fails with EACCES; check the advice text itself.
  const std::string advice = open_error_advice(EACCES, "/dev/ttyUSB0");
  CHECK_TRUE(contains(advice, "permission denied"));
  CHECK_TRUE(contains(advice, "dialout"));
  CHECK_TRUE(contains(open_error_advice(EBUSY, "/dev/ttyUSB0"), "busy"));
}

TEST(SerialPort, ReadTimesOutWhenNothingArrives) {
  CHECK_TRUE(port.open(pty.slave_path(), SerialOptions{57600}).is_ok());
  std::array<std::uint8_t, 8> buf{};
  const IoResult r = port.read_some(buf, in_ms(5));
  CHECK_TRUE(r.error == IoError::kTimeout);
  CHECK_EQUAL(0u, r.bytes);
}

TEST(SerialPort, VanishedPeerIsPortLostAndReopenFailsUntilBack) {
  TempDir dir;
  const std::string link = dir.path + "/by-id-arm";
  CHECK_EQUAL(0, symlink(pty.slave_path().c_str(), link.c_str()));
  CHECK_TRUE(port.open(link, SerialOptions{57600}).is_ok());
  pty.close();
  std::array<std::uint8_t, 8> buf{};
  const IoResult r = port.read_some(buf, in_ms(1000));
  CHECK_TRUE(r.error == IoError::kPortLost);
  const std::string why = port.describe(r.error);
  CHECK_TEXT(contains(why, "vanished") && contains(why, "by-id-arm"), why.c_str());
  port.close();
  CHECK_FALSE(port.reopen());
  // "Replug": a new pty under the same by-id name.
  CHECK_TRUE(pty.open().is_ok());
  std::filesystem::remove(link);
  CHECK_EQUAL(0, symlink(pty.slave_path().c_str(), link.c_str()));
  CHECK_TRUE(port.reopen());
  STRCMP_EQUAL(pty.slave_path().c_str(), port.device_path());
}

TEST(SerialPort, HotPathsDoNotAllocate) {
  CHECK_TRUE(port.open(pty.slave_path(), SerialOptions{1000000}).is_ok());
  const std::uint8_t req[] = {1, 2, 3};
  std::array<std::uint8_t, 8> buf{};
  ace::alloc::Scope scope;
  CHECK_TRUE(port.write_all(req, in_ms(100)).ok());
  (void)port.read_some(buf, in_ms(1));
  CHECK_TRUE(port.reopen());
  port.discard_input();
  CHECK_EQUAL(0u, scope.allocations());
}

TEST_GROUP(LatencyTimer) {
  TempDir sys;
  void write_value(const char* tty, const char* value) {
    const std::string d = sys.path + "/bus/usb-serial/devices/" + tty;
    std::filesystem::create_directories(d);
    std::ofstream(d + "/latency_timer") << value;
  }
};

TEST(LatencyTimer, SixteenMsWarnsWithBothFixes) {
  write_value("ttyUSB0", "16\n");
  const LatencyTimerCheck c = check_latency_timer("ttyUSB0", sys.path);
  CHECK_TRUE(c.applies);
  CHECK_EQUAL(16, c.value_ms);
  CHECK_TRUE(contains(c.warning, "16 ms"));
  CHECK_TRUE(contains(c.warning, "echo 1 | sudo tee"));
  CHECK_TRUE(contains(c.warning, "ATTR{latency_timer}=\"1\""));
}

TEST(LatencyTimer, OneMsIsQuiet) {
  write_value("ttyUSB3", "1\n");
  const LatencyTimerCheck c = check_latency_timer("ttyUSB3", sys.path);
  CHECK_EQUAL(1, c.value_ms);
  CHECK_TRUE(c.warning.empty());
}

TEST(LatencyTimer, UnreadableFileWarns) {
  const LatencyTimerCheck c = check_latency_timer("ttyUSB7", sys.path);
  CHECK_TRUE(c.applies);
  CHECK_EQUAL(-1, c.value_ms);
  CHECK_FALSE(c.warning.empty());
}

TEST(LatencyTimer, NotAUsbSerialDevice) {
  CHECK_FALSE(check_latency_timer("ttyACM0", sys.path).applies);
  CHECK_FALSE(check_latency_timer("5", sys.path).applies);
}
