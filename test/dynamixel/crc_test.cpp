#include "hal/dynamixel/crc.hpp"

#include "test/dynamixel/bytes.hpp"

// CppUTest last: its leak-detector macros redefine operator new for what follows.
#include <CppUTest/TestHarness.h>

using ace::dxl::crc16;
using ace::dxl::test::Bytes;

TEST_GROUP(DxlCrc){};

// Worked examples of the e-manual (Protocol 2.0): CRC over everything before the last two bytes.
TEST(DxlCrc, PingId1) {
  const Bytes b{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x03, 0x00, 0x01};
  CHECK_EQUAL(0x4E19, crc16(b));
}

TEST(DxlCrc, ReadReplyValue166) {
  const Bytes b{0xFF, 0xFF, 0xFD, 0x00, 0x01, 0x08, 0x00, 0x55, 0x00, 0xA6, 0x00, 0x00, 0x00};
  CHECK_EQUAL(0xC08C, crc16(b));
}

TEST(DxlCrc, SyncWriteExample) {
  const Bytes b{0xFF, 0xFF, 0xFD, 0x00, 0xFE, 0x11, 0x00, 0x83, 0x74, 0x00, 0x04,
                0x00, 0x01, 0x96, 0x00, 0x00, 0x00, 0x02, 0xAA, 0x00, 0x00, 0x00};
  CHECK_EQUAL(0x8782, crc16(b));
}

TEST(DxlCrc, ContinuesAcrossChunks) {
  const Bytes a{0xFF, 0xFF, 0xFD, 0x00};
  const Bytes b{0x01, 0x03, 0x00, 0x01};
  CHECK_EQUAL(0x4E19, crc16(b, crc16(a)));
}

TEST(DxlCrc, EmptyIsInitialValue) {
  CHECK_EQUAL(0, crc16({}));
}
