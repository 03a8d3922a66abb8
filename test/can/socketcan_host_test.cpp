// SocketCAN on the host: the build machines' kernel has no AF_CAN, and a desktop may have it
// without the named interface. Either way opening must fail with a message that names the
// interface and the fix, never crash. The real-kernel tests are in test/vm_socketcan/.

#include "hal/can/socketcan.hpp"

#include <CppUTest/TestHarness.h>

#include <string>

TEST_GROUP(SocketCanHost){};

TEST(SocketCanHost, MissingInterfaceOrMissingKernelSupportIsExplained) {
  ace::can::SocketCan can;
  ace::Status s = can.open({"acenosuch0", false});
  CHECK_FALSE(s.is_ok());
  const std::string& m = s.message();
  CHECK_TRUE(m.find("'acenosuch0'") != std::string::npos);
  const bool explained =
      m.find("no SocketCAN") != std::string::npos || m.find("does not exist") != std::string::npos;
  CHECK_TRUE(explained);
  CHECK_FALSE(can.is_open());
}

TEST(SocketCanHost, OverlongInterfaceNameIsRefused) {
  ace::can::SocketCan can;
  ace::Status s = can.open({"a-name-longer-than-ifnamsiz", false});
  CHECK_FALSE(s.is_ok());
  CHECK_TRUE(s.message().find("1 to 15 characters") != std::string::npos);
}

TEST(SocketCanHost, ClosedSocketRefusesWork) {
  ace::can::SocketCan can;
  ace::can::Frame f;
  CHECK_TRUE(can.send(f) == ace::can::SendResult::Error);
  CHECK_TRUE(can.receive(f) == ace::can::ReceiveResult::Error);
  CHECK_FALSE(can.set_filters({}).is_ok());
}
