// Report decoding against hand-built bytes (length BE, floats LE).

#include "hal/xarm/report.hpp"

#include <array>
#include <cstring>
#include <vector>

#include <CppUTest/TestHarness.h>

using namespace ace::xarm;

namespace {
void put(std::vector<std::uint8_t>& b, std::size_t at, std::initializer_list<std::uint8_t> v) {
  std::copy(v.begin(), v.end(), b.begin() + static_cast<std::ptrdiff_t>(at));
}

// 87 bytes: mode 1 / state 2, cmdnum 5, J1 = 1.0, J2 = -0.5, J3 = 0.25 rad, x = 100 mm,
// torque J1 = 2.0.
std::vector<std::uint8_t> real_report() {
  std::vector<std::uint8_t> b(87, 0);
  put(b, 0, {0x00, 0x00, 0x00, 0x57});
  put(b, 4, {0x12});
  put(b, 5, {0x00, 0x05});
  put(b, 7, {0x00, 0x00, 0x80, 0x3F});
  put(b, 11, {0x00, 0x00, 0x00, 0xBF});
  put(b, 15, {0x00, 0x00, 0x80, 0x3E});
  put(b, 35, {0x00, 0x00, 0xC8, 0x42});
  put(b, 59, {0x00, 0x00, 0x00, 0x40});
  return b;
}
}  // namespace

TEST_GROUP(XarmReport){};

TEST(XarmReport, DecodesTheRealTimeLayout) {
  const auto b = real_report();
  Report r;
  CHECK(decode_report(b, ReportKind::RealTime, r) == ReportError::None);
  CHECK_EQUAL(87u, r.length);
  CHECK_EQUAL(2, r.state);
  CHECK_EQUAL(1, r.mode);
  CHECK_EQUAL(5, r.command_count);
  DOUBLES_EQUAL(1.0, r.joints[0], 0.0);
  DOUBLES_EQUAL(-0.5, r.joints[1], 0.0);
  DOUBLES_EQUAL(0.25, r.joints[2], 0.0);
  DOUBLES_EQUAL(0.0, r.joints[6], 0.0);
  DOUBLES_EQUAL(100.0, r.tcp_pose[0], 0.0);
  DOUBLES_EQUAL(2.0, r.torques[0], 0.0);
  CHECK_FALSE(r.has_codes);
}

TEST(XarmReport, ForceTorqueVariantDecodesTheSameHead) {
  auto b = real_report();
  b.resize(135, 0xEE);
  b[3] = 135;
  Report r;
  CHECK(decode_report(b, ReportKind::RealTime, r) == ReportError::None);
  DOUBLES_EQUAL(-0.5, r.joints[1], 0.0);
  CHECK_EQUAL(0, r.error_code);  // bytes 87.. are forces here, not codes
}

TEST(XarmReport, NormalReportCarriesErrorAndWarningCodes) {
  auto b = real_report();
  b.resize(133, 0);
  b[3] = 133;
  put(b, 87, {0x7F, 0x7F, 23, 5});
  Report r;
  CHECK(decode_report(b, ReportKind::Normal, r) == ReportError::None);
  CHECK_TRUE(r.has_codes);
  CHECK_EQUAL(0x7F, r.brake_bits);
  CHECK_EQUAL(0x7F, r.enable_bits);
  CHECK_EQUAL(23, r.error_code);
  CHECK_EQUAL(5, r.warning_code);
}

TEST(XarmReport, RejectsShortAndInconsistentFrames) {
  auto b = real_report();
  Report r;
  CHECK(decode_report(std::span(b).first(86), ReportKind::RealTime, r) == ReportError::TooShort);
  b[3] = 88;
  CHECK(decode_report(b, ReportKind::RealTime, r) == ReportError::LengthMismatch);
  b[3] = 87;
  CHECK(decode_report(b, ReportKind::Normal, r) == ReportError::TooShort);
}

TEST(XarmReport, EncoderWritesTheSameBytes) {
  Report r;
  r.state = 2;
  r.mode = 1;
  r.command_count = 5;
  r.joints = {1.0, -0.5, 0.25, 0, 0, 0, 0};
  r.tcp_pose[0] = 100.0;
  r.torques[0] = 2.0;
  std::array<std::uint8_t, 87> out{};
  CHECK_EQUAL(87u, encode_real_report(r, out));
  const auto expected = real_report();
  CHECK(std::vector<std::uint8_t>(out.begin(), out.end()) == expected);
  std::array<std::uint8_t, 86> small{};
  CHECK_EQUAL(0u, encode_real_report(r, small));
}
