#include "hal/dynamixel/wire_time.hpp"

// CppUTest last: its leak-detector macros redefine operator new for what follows.
#include <CppUTest/TestHarness.h>

using namespace ace::dxl;

TEST_GROUP(DxlWireTime){};

TEST(DxlWireTime, ByteTimeIsTenBits) {
  CHECK_EQUAL(10'000, byte_time_ns(1'000'000));
  CHECK_EQUAL(173'611, byte_time_ns(57'600));  // 10 / 57600 s = 173.61 us
}

TEST(DxlWireTime, PacketSizes) {
  CHECK_EQUAL(15u, status_packet_size(4));       // 11 + 4
  CHECK_EQUAL(56u, fast_sync_reply_size(6, 4));  // 8 + 6 x (4 + 4)
}

// Hand calculation, FAST SYNC READ of 6 x 4 bytes at 1 Mbps, Return Delay Time 0:
// request 7 + 13 = 20 bytes (FF FF FD 00 FE 0D 00 8A 84 00 04 00 01..06 + CRC), reply 56 bytes
// -> 76 bytes x 10 us = 760 us nominal. The stuffable region of the reply is 56 - 7 (prefix) - 2
// (CRC) = 47 bytes, at most 47 / 3 = 15 extra bytes -> 91 bytes = 910 us bound.
TEST(DxlWireTime, FastSyncSixServosAt1M) {
  const WireTime t = fast_sync_read_wire_time(1'000'000, 20, 6, 4, 0);
  CHECK_EQUAL(760'000, t.nominal_ns);
  CHECK_EQUAL(910'000, t.bound_ns);
}

// Hand calculation, SYNC READ of 6 x 4 bytes at 57600 bps, Return Delay Time 250 (500 us):
// 20 + 6 x 15 = 110 bytes x 10 / 57600 s = 19.097222 ms, plus 6 x 500 us = 3 ms ->
// 22.097222 ms. Bound: each reply's region (0x55, error, 4 data) is 6 bytes -> 2 extra each ->
// 122 bytes = 21.180555 ms, plus 3 ms -> 24.180555 ms (nanoseconds truncated).
TEST(DxlWireTime, SyncReadSixServosAt57600WithDefaultReturnDelay) {
  const WireTime t = sync_read_wire_time(57'600, 20, 6, 4, 250);
  CHECK_EQUAL(22'097'222, t.nominal_ns);
  CHECK_EQUAL(24'180'555, t.bound_ns);
}
