#pragma once
// Test helpers: byte vectors and comparisons with a readable hex dump on failure.

#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

// CppUTest last: its leak-detector macros redefine operator new for what follows.
#include <CppUTest/TestHarness.h>

namespace ace::dxl::test {

using Bytes = std::vector<std::uint8_t>;

inline std::string hex(std::span<const std::uint8_t> b) {
  std::string s;
  char tmp[4];
  for (std::uint8_t x : b) {
    std::snprintf(tmp, sizeof tmp, "%02X ", x);
    s += tmp;
  }
  return s;
}

}  // namespace ace::dxl::test

// Compares as hex strings, so a failure prints both packets in full.
#define CHECK_BYTES(expected, actual)                                              \
  CHECK_EQUAL_TEXT(::ace::dxl::test::hex(expected), ::ace::dxl::test::hex(actual), \
                   "packet bytes differ")
