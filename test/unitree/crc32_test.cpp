#include "hal/unitree/crc32.hpp"

#include <algorithm>
#include <vector>

#include <CppUTest/TestHarness.h>

using namespace ace::unitree;

TEST_GROUP(UnitreeCrc32){};

TEST(UnitreeCrc32, Mpeg2CheckValue) {
  // The catalogued check value of CRC-32/MPEG-2 over "123456789".
  const std::uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  CHECK_EQUAL(0x0376E6E7u, crc32_mpeg2(text));
}

TEST(UnitreeCrc32, WordStreamsFromThePublicSdk) {
  const std::uint32_t zero[] = {0x00000000};
  const std::uint32_t one[] = {0x12345678};
  const std::uint32_t two[] = {0x00000001, 0x00000002};
  CHECK_EQUAL(0xC704DD7Bu, crc32_words(zero));
  CHECK_EQUAL(0xDF8A8A2Bu, crc32_words(one));
  CHECK_EQUAL(0x298BE7BAu, crc32_words(two));
}

TEST(UnitreeCrc32, LittleEndianWordsEqualMpeg2OverReversedGroups) {
  const std::uint8_t le[] = {0x78, 0x56, 0x34, 0x12};  // the word 0x12345678 on the wire
  CHECK_EQUAL(0xDF8A8A2Bu, crc32_le_words(le, 1));
  const std::uint8_t be[] = {0x12, 0x34, 0x56, 0x78};
  CHECK_EQUAL(crc32_mpeg2(be), crc32_le_words(le, 1));
}

TEST(UnitreeCrc32, WordsEqualTheBitwiseMpeg2OverReversedGroupsForAnyData) {
  // crc32_le_words is table-driven; crc32_mpeg2 stays bit by bit, the reference here.
  std::uint32_t seed = 12345;
  std::vector<std::uint8_t> le, be;
  for (std::size_t words = 0; words < 300; words += 7) {
    le.resize(4 * words);
    for (auto& b : le) {
      seed = seed * 1664525u + 1013904223u;
      b = static_cast<std::uint8_t>(seed >> 24);
    }
    be = le;
    for (std::size_t w = 0; w < words; ++w)
      std::reverse(be.begin() + 4 * w, be.begin() + 4 * w + 4);
    CHECK_EQUAL(crc32_mpeg2(be), crc32_le_words(le, words));
  }
}
