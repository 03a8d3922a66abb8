#pragma once
// Bounds-checked reader for the flatbuffers wire format (tables, vtables, vectors, strings).
//
// Every access validates offsets and lengths against the buffer. The first problem found is
// kept as a sticky error naming what was being read; later reads then return defaults, so the
// caller can walk a structure and check failed() once per logical step.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

namespace ace::hand::fb {

struct Table {
  std::size_t pos = 0;          // start of the table object (its soffset to the vtable)
  std::size_t vtable = 0;       // start of the vtable
  std::size_t vtable_size = 0;  // bytes, including the two u16 header fields
  std::size_t object_size = 0;  // bytes of the table object, including the soffset
  bool present = false;         // false for an absent optional table
};

struct Vector {
  std::size_t data = 0;  // position of element 0
  std::uint32_t size = 0;
  std::size_t element_size = 0;
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}

  bool failed() const { return failed_; }
  const std::string& error() const { return error_; }
  // Records the first error only: the earliest cause is the useful one.
  void fail(const std::string& message);

  // The root table; also checks the 4-byte file identifier when one is given.
  Table root(const char* file_identifier);

  // Scalar field `index` of `table`, or `fallback` when absent.
  std::uint8_t u8(const Table& table, int index, std::uint8_t fallback, const char* what);
  std::int32_t i32(const Table& table, int index, std::int32_t fallback, const char* what);
  std::uint32_t u32(const Table& table, int index, std::uint32_t fallback, const char* what);
  std::uint64_t u64(const Table& table, int index, std::uint64_t fallback, const char* what);

  // Offset fields. An absent field gives an empty vector / absent table / empty string.
  Table table(const Table& table, int index, const char* what);
  Vector vector(const Table& table, int index, std::size_t element_size, const char* what);
  std::string string(const Table& table, int index, const char* what);

  // Elements of a vector made by vector(); `i` is checked against the size.
  Table table_at(const Vector& vector, std::uint32_t i, const char* what);
  std::int32_t i32_at(const Vector& vector, std::uint32_t i, const char* what);
  std::span<const std::uint8_t> bytes_of(const Vector& vector) const;

 private:
  bool in_bounds(std::size_t pos, std::size_t length) const {
    return pos <= bytes_.size() && length <= bytes_.size() - pos;
  }
  template <typename T>
  T load(std::size_t pos) const {
    T value;
    std::memcpy(&value, bytes_.data() + pos, sizeof(T));  // little-endian host assumed
    return value;
  }
  // Position of field `index`'s value inside `table`, or 0 when the field is absent.
  std::size_t field(const Table& table, int index, std::size_t value_size, const char* what);
  // Follows the uoffset stored at `pos`; returns 0 on a bad offset (0 is never a valid target).
  std::size_t follow(std::size_t pos, const char* what);
  Table table_object(std::size_t pos, const char* what);
  Vector vector_object(std::size_t pos, std::size_t element_size, const char* what);

  std::span<const std::uint8_t> bytes_;
  bool failed_ = false;
  std::string error_;
};

}  // namespace ace::hand::fb
