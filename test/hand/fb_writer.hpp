#pragma once
// A minimal flatbuffers writer for crafting test models (valid and deliberately broken).
//
// Objects are laid out front to back: each table's vtable directly precedes it, and children
// follow their parent so every uoffset points forward, as the format requires.

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace ace::hand::test {

struct FbValue;
using FbTable = std::vector<std::pair<int, FbValue>>;  // (field index, value)

struct FbValue {
  enum class Kind { kU8, kI32, kU32, kTable, kTables, kInts, kBytes, kString };
  Kind kind = Kind::kU8;
  std::int64_t scalar = 0;
  // Held through pointers: FbTable holds FbValue, which is incomplete here.
  std::shared_ptr<FbTable> table;
  std::shared_ptr<std::vector<FbTable>> tables;
  std::vector<std::int32_t> ints;
  std::vector<std::uint8_t> bytes;
};

FbValue fb_u8(std::uint8_t v);
FbValue fb_i32(std::int32_t v);
FbValue fb_u32(std::uint32_t v);
FbValue fb_table(FbTable t);
FbValue fb_tables(std::vector<FbTable> t);
FbValue fb_ints(std::vector<std::int32_t> v);
FbValue fb_bytes(std::vector<std::uint8_t> v);
FbValue fb_string(const std::string& s);

// Serialises `root` with the 4-byte file identifier.
std::vector<std::uint8_t> fb_finish(const FbTable& root, const char* identifier);

}  // namespace ace::hand::test
