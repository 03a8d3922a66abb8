// The Inspire hand's two serial framings, byte for byte against worked examples (the protocols
// fact sheet's computed frames, rechecked by hand in the comments) and the canonical Modbus CRC.

#include <CppUTest/TestHarness.h>

#include <vector>

#include "hal/inspire/modbus_rtu.hpp"
#include "hal/inspire/protocol_a.hpp"
#include "hal/inspire/registers.hpp"

using namespace ace::inspire;

namespace {
void check_frame(std::span<const std::uint8_t> got, std::size_t n,
                 std::initializer_list<int> expect) {
  CHECK_EQUAL(expect.size(), n);
  std::size_t i = 0;
  for (int b : expect) {
    CHECK_EQUAL(b, got[i]);
    ++i;
  }
}
}  // namespace

TEST_GROUP(InspireProtocolA){};

TEST(InspireProtocolA, WriteAllAnglesOpen) {
  // len = cmd + 2 address bytes + 12 data bytes = 15 (0x0F); 1486 = 0x05CE; 1000 = 0x03E8.
  // Checksum: 01 + 0F + 12 + CE + 05 + 6 * (E8 + 03) = 0x577 -> 0x77.
  const std::uint16_t open[6] = {1000, 1000, 1000, 1000, 1000, 1000};
  std::uint8_t buf[proto_a::kMaxFrame];
  const std::size_t n = proto_a::encode_write_u16(1, reg::kAngleSet, open, buf);
  check_frame(buf, n, {0xEB, 0x90, 0x01, 0x0F, 0x12, 0xCE, 0x05, 0xE8, 0x03, 0xE8,
                       0x03, 0xE8, 0x03, 0xE8, 0x03, 0xE8, 0x03, 0xE8, 0x03, 0x77});
}

TEST(InspireProtocolA, ReadTwelveBytesOfMeasuredAngles) {
  // 1546 = 0x060A; checksum 01 + 04 + 11 + 0A + 06 + 0C = 0x32.
  std::uint8_t buf[proto_a::kMaxFrame];
  const std::size_t n = proto_a::encode_read(1, reg::kAngleAct, 12, buf);
  check_frame(buf, n, {0xEB, 0x90, 0x01, 0x04, 0x11, 0x0A, 0x06, 0x0C, 0x32});
}

TEST(InspireProtocolA, ParserFindsAReplyAfterGarbageAndRejectsABadChecksum) {
  const std::uint8_t data[4] = {0x10, 0x00, 0x20, 0x00};
  std::uint8_t reply[proto_a::kMaxFrame];
  const std::size_t n = proto_a::encode_reply(1, proto_a::kRead, reg::kAngleAct, data, reply);
  std::vector<std::uint8_t> stream = {0x00, 0x90, 0x13, 0xEB};  // noise, a false start
  stream.insert(stream.end(), reply, reply + n);
  std::vector<std::uint8_t> corrupt(reply, reply + n);
  corrupt[7] ^= 0x01;
  stream.insert(stream.end(), corrupt.begin(), corrupt.end());

  proto_a::Parser parser(true);
  proto_a::Frame f;
  std::size_t used = 0;
  auto r = parser.feed(stream, used, f);
  CHECK_TRUE(r == proto_a::Parser::Result::Frame);
  CHECK_TRUE(f.reply);
  CHECK_EQUAL(reg::kAngleAct, f.address);
  CHECK_EQUAL(4, f.data_len);
  CHECK_EQUAL(0x20, f.data[2]);
  std::size_t used2 = 0;
  r = parser.feed(std::span<const std::uint8_t>(stream).subspan(used), used2, f);
  CHECK_TRUE(r == proto_a::Parser::Result::BadChecksum);
  CHECK_EQUAL(1u, parser.bad_checksums());
}

TEST(InspireProtocolA, ParserAcceptsAFrameSplitAcrossManyFeeds) {
  const std::uint16_t v[2] = {500, 250};
  std::uint8_t req[proto_a::kMaxFrame];
  const std::size_t n = proto_a::encode_write_u16(2, reg::kForceSet, v, req);
  proto_a::Parser parser(false);
  proto_a::Frame f;
  proto_a::Parser::Result r = proto_a::Parser::Result::NeedMore;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t used = 0;
    r = parser.feed(std::span<const std::uint8_t>(&req[i], 1), used, f);
    if (i + 1 < n) CHECK_TRUE(r == proto_a::Parser::Result::NeedMore);
  }
  CHECK_TRUE(r == proto_a::Parser::Result::Frame);
  CHECK_FALSE(f.reply);
  CHECK_EQUAL(2, f.id);
  CHECK_EQUAL(0xF4, f.data[0]);  // 500 = 0x01F4, little-endian
  CHECK_EQUAL(0x01, f.data[1]);
}

TEST(InspireProtocolA, OversizedLengthByteIsRejectedNotRead) {
  const std::uint8_t hostile[] = {0x90, 0xEB, 0x01, 0xFF, 0x11, 0x00, 0x00};
  proto_a::Parser parser(true);
  proto_a::Frame f;
  std::size_t used = 0;
  CHECK_TRUE(parser.feed(hostile, used, f) == proto_a::Parser::Result::BadLength);
}

TEST_GROUP(InspireModbus){};

TEST(InspireModbus, CanonicalCrcExample) {
  // The textbook Modbus example: 01 03 00 00 00 0A has CRC 0xCDC5, sent C5 CD.
  const std::uint8_t frame[] = {0x01, 0x03, 0x00, 0x00, 0x00, 0x0A};
  CHECK_EQUAL(0xCDC5, modbus::crc16(frame));
}

TEST(InspireModbus, ReadMeasuredAngles) {
  std::uint8_t buf[modbus::kMaxFrame];
  const std::size_t n = modbus::encode_read(1, reg::kAngleAct, 6, buf);
  check_frame(buf, n, {0x01, 0x03, 0x06, 0x0A, 0x00, 0x06, 0xE5, 0x42});
}

TEST(InspireModbus, WriteAllAnglesOpen) {
  const std::uint16_t open[6] = {1000, 1000, 1000, 1000, 1000, 1000};
  std::uint8_t buf[modbus::kMaxFrame];
  const std::size_t n = modbus::encode_write_multiple(1, reg::kAngleSet, open, buf);
  check_frame(buf, n, {0x01, 0x10, 0x05, 0xCE, 0x00, 0x06, 0x0C, 0x03, 0xE8, 0x03, 0xE8,
                       0x03, 0xE8, 0x03, 0xE8, 0x03, 0xE8, 0x03, 0xE8, 0x22, 0xEF});
}

TEST(InspireModbus, RequestsAndResponsesRoundTrip) {
  const std::uint16_t v[3] = {1, 2, 0xFFFF};
  std::uint8_t buf[modbus::kMaxFrame];
  std::size_t n = modbus::encode_write_multiple(9, reg::kSpeedSet, v, buf);
  modbus::Pdu p;
  CHECK_TRUE(modbus::decode_request(std::span<const std::uint8_t>(buf, n), p) ==
             modbus::Decode::Ok);
  CHECK_EQUAL(9, p.slave);
  CHECK_EQUAL(reg::kSpeedSet, p.address);
  CHECK_EQUAL(3, p.count);
  CHECK_EQUAL(0xFFFF, p.values[2]);
  n = modbus::encode_read_response(9, v, buf);
  CHECK_TRUE(modbus::decode_response(std::span<const std::uint8_t>(buf, n), p) ==
             modbus::Decode::Ok);
  CHECK_EQUAL(3, p.count);
  CHECK_EQUAL(2, p.values[1]);
  n = modbus::encode_exception(9, modbus::kReadHolding, 2, buf);
  CHECK_TRUE(modbus::decode_response(std::span<const std::uint8_t>(buf, n), p) ==
             modbus::Decode::Ok);
  CHECK_EQUAL(0x83, p.function);
  CHECK_EQUAL(2, p.exception);
}

TEST(InspireModbus, TruncatedCorruptAndUnknownFramesAreTold) {
  std::uint8_t buf[modbus::kMaxFrame];
  const std::size_t n = modbus::encode_read(1, reg::kAngleAct, 6, buf);
  modbus::Pdu p;
  CHECK_TRUE(modbus::decode_request(std::span<const std::uint8_t>(buf, n - 1), p) ==
             modbus::Decode::NeedMore);
  buf[3] ^= 0x40;
  CHECK_TRUE(modbus::decode_request(std::span<const std::uint8_t>(buf, n), p) ==
             modbus::Decode::BadCrc);
  const std::uint8_t unknown[] = {0x01, 0x2B, 0x00};
  CHECK_TRUE(modbus::decode_request(unknown, p) == modbus::Decode::Malformed);
  const std::uint8_t odd_count[] = {0x01, 0x03, 0x05, 0, 0, 0, 0, 0, 0, 0};
  CHECK_TRUE(modbus::decode_response(odd_count, p) == modbus::Decode::Malformed);
}
